#include "frames.h"

#include <assert.h>
#include <errno.h>
#include <limits.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "arena.h"

/* A whole number in [0, LONG_MAX); end gets the first character after it. */
static bool read_long(const char *s, const char **end, long *out)
{
	if (*s < '0' || *s > '9')
		return false;
	errno = 0;
	char *e;
	long v = strtol(s, &e, 10);
	if (errno)
		return false;
	*end = e;
	*out = v;
	return true;
}

static const char frame_forms[] = "write 12, 0-95, 0-95/4 or 0,12,37";

/* NULL, or what is wrong with the item at s. */
static const char *parse_range(const char *s, const char **end, frame_range *r)
{
	if (!read_long(s, &s, &r->first))
		return frame_forms;
	r->last = r->first;
	r->step = 1;
	if (*s == '-' && !read_long(s + 1, &s, &r->last))
		return frame_forms;
	if (*s == '/' && !read_long(s + 1, &s, &r->step))
		return frame_forms;
	*end = s;
	if (r->step < 1)
		return "a step must be at least 1";
	if (r->last < r->first)
		return "a range must not run backward";
	return NULL;
}

const char *frame_list_parse(frame_list *out, const char *text)
{
	const char *s = text;
	out->count = 0;
	for (;;) {
		if (out->count == FRAMES_MAX_RANGES)
			return "more than 4096 items";
		const char *why = parse_range(s, &s, &out->ranges[out->count++]);
		if (why)
			return why;
		if (*s == '\0')
			return NULL;
		if (*s++ != ',')
			return frame_forms;
	}
}

long frame_range_count(const frame_range *r)
{
	assert(r->step > 0 && r->first >= 0 && r->first <= r->last); /* parsed so */
	long spans = (r->last - r->first) / r->step; /* first <= last: no overflow */
	return spans == LONG_MAX ? LONG_MAX : spans + 1;
}

long frame_range_at(const frame_range *r, long k)
{
	assert(k >= 0 && k < frame_range_count(r));
	return r->first + k * r->step; /* at most last */
}

long frame_list_count(const frame_list *l)
{
	long n = 0;
	for (size_t i = 0; i < l->count; i++) {
		long more = frame_range_count(&l->ranges[i]);
		if (more > LONG_MAX - n)
			return LONG_MAX;
		n += more;
	}
	return n;
}

bool frame_set_make(frame_set *s, const frame_list *asked, long total)
{
	memset(s, 0, sizeof(*s));
	s->total = total;
	s->bits = xcalloc((size_t)total / 8 + 1, 1);
	if (!s->bits)
		return false;
	if (!asked || asked->count == 0) {
		memset(s->bits, 0xff, (size_t)total / 8 + 1);
	} else {
		for (size_t i = 0; i < asked->count; i++) {
			const frame_range *r = &asked->ranges[i];
			/* by count: a step near LONG_MAX must not overflow */
			for (long k = 0, n = frame_range_count(r); k < n; k++) {
				long f = frame_range_at(r, k);
				if (f >= total)
					break;
				s->bits[f / 8] |= (unsigned char)(1u << (f % 8));
			}
		}
	}
	long gap = 0, previous = -1;
	for (long f = 0; f < total; f++) {
		if (!frame_set_has(s, f))
			continue;
		if (previous < 0) {
			s->first = f;
		} else {
			long d = f - previous;
			while (d) { /* gap = gcd(gap, d) */
				long t = gap % d;
				gap = d;
				d = t;
			}
		}
		previous = f;
		s->count++;
	}
	s->last = previous;
	s->step = gap ? gap : 1;
	s->even = s->count > 0 && (s->last - s->first) / s->step + 1 == s->count;
	return true;
}

bool frame_set_has(const frame_set *s, long frame)
{
	return frame >= 0 && frame < s->total && (s->bits[frame / 8] >> (frame % 8) & 1);
}

void frame_set_free(frame_set *s)
{
	free(s->bits);
	s->bits = NULL;
}
