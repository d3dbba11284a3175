/*
 * workers: items made by forked processes are settled in the order of the
 * items, and after a failure the items before it are settled, the failure
 * is the run's status, and no item after it is. Each worker "settles" an
 * item by writing its index into a pipe the test reads at the end: the
 * order of the indices read is the order of the turns.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

#include <cmocka.h>

#include "../../generator/base/workers.h"

enum { ITEMS = 40 };

/* Runs ITEMS items on `count` workers, item `failing` (or none: -1) failing
 * with status 3; the settled indices into settled[], their count returned,
 * the run's status into *status. */
static int run(int count, long failing, long settled[ITEMS], int *status)
{
	int pipe_ends[2];
	assert_int_equal(pipe(pipe_ends), 0);
	assert_true(workers_start(count, ITEMS));
	int mine = 0;
	for (long i = 0; i < ITEMS && mine == 0; i++) {
		if (!workers_mine(i))
			continue;
		mine = workers_turn(i);
		if (mine)
			break;
		mine = i == failing ? 3 : 0;
		if (mine == 0)
			assert_int_equal(write(pipe_ends[1], &i, sizeof(i)), sizeof(i));
		workers_done(i, mine);
	}
	int end = workers_end(mine);
	if (workers_forked())
		_exit(end); /* the test's worker: nothing of cmocka's to run */
	*status = end;
	close(pipe_ends[1]);
	int n = 0;
	while (n < ITEMS && read(pipe_ends[0], &settled[n], sizeof(long)) == sizeof(long))
		n++;
	close(pipe_ends[0]);
	return n;
}

static void items_settle_in_order(void **state)
{
	(void)state;
	for (int count = 1; count <= 5; count++) {
		long settled[ITEMS];
		int status = -1;
		assert_int_equal(run(count, -1, settled, &status), ITEMS);
		assert_int_equal(status, 0);
		for (long i = 0; i < ITEMS; i++)
			assert_int_equal(settled[i], i);
	}
}

static void a_failure_stops_the_items_after_it(void **state)
{
	(void)state;
	const long failing[] = {0, 1, 2, 17, 38, 39};
	for (int count = 1; count <= 4; count++)
		for (size_t f = 0; f < sizeof(failing) / sizeof(*failing); f++) {
			long settled[ITEMS];
			int status = -1;
			int n = run(count, failing[f], settled, &status);
			assert_int_equal(status, 3);
			assert_int_equal(n, failing[f]);
			for (long i = 0; i < n; i++)
				assert_int_equal(settled[i], i);
		}
}

static void a_default_is_one_worker_a_16_items(void **state)
{
	(void)state;
	assert_int_equal(workers_default(1), 1);
	assert_int_equal(workers_default(31), 1);
	int many = workers_default(100000);
	assert_true(many >= 1 && many <= 8);
	assert_true(workers_default(32) <= 2);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(items_settle_in_order),
		cmocka_unit_test(a_failure_stops_the_items_after_it),
		cmocka_unit_test(a_default_is_one_worker_a_16_items),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
