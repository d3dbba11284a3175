/*
 * search: the one binary search of eval/, over keys sorted in time.
 *
 * CONVENTION: search_at_or_before() returns how many leading elements have a
 * key at or before x (C++'s upper_bound). 0: x is before the first element;
 * count: x is at or after the last. The element in force at x is the last of
 * those, index n - 1 when n > 0.
 *
 * The keys are doubles in nondecreasing order, the first at `first`, each next
 * `stride` bytes on: a plain array (stride sizeof(double)) or one field of an
 * array of structs (&items[0].field, stride sizeof(items[0])). Pure, O(log
 * count), reads only the keys; count 0 reads nothing.
 */
#ifndef CHOREO_EVAL_SEARCH_H
#define CHOREO_EVAL_SEARCH_H

#include <assert.h>
#include <stddef.h>

static inline size_t search_at_or_before(const double *first, size_t count, size_t stride,
					 double x)
{
	const char *base = (const char *)first;
#define SEARCH_KEY(i) (*(const double *)(base + (i)*stride))
	assert(count == 0 || (first && stride >= sizeof(double)));
	assert(count < 2 || SEARCH_KEY(0) <= SEARCH_KEY(count - 1));
	size_t lo = 0, hi = count; /* keys before lo are <= x, from hi on > x */
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (*(const double *)(base + mid * stride) <= x)
			lo = mid + 1;
		else
			hi = mid;
	}
	/* sorted: every key before lo is at least the first, every key from lo
	 * on at most the last */
	assert(lo == 0 || SEARCH_KEY(0) <= x);
	assert(lo == count || SEARCH_KEY(count - 1) > x);
#undef SEARCH_KEY
	return lo;
}

#endif
