/*
 * search.h's one convention: how many leading keys are at or before x.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "../../generator/eval/search.h"

static const double keys[] = {0, 2, 2, 5, 9};

static size_t count_at_or_before(double x)
{
	return search_at_or_before(keys, 5, sizeof(keys[0]), x);
}

static void before_the_first_is_zero(void **state)
{
	(void)state;
	assert_int_equal(count_at_or_before(-1), 0);
	assert_int_equal(count_at_or_before(-0.000001), 0);
}

static void exactly_at_a_key_counts_it(void **state)
{
	(void)state;
	assert_int_equal(count_at_or_before(0), 1);
	assert_int_equal(count_at_or_before(5), 4);
	/* equal keys: both are at or before */
	assert_int_equal(count_at_or_before(2), 3);
}

static void between_keys(void **state)
{
	(void)state;
	assert_int_equal(count_at_or_before(1.5), 1);
	assert_int_equal(count_at_or_before(4.999), 3);
	assert_int_equal(count_at_or_before(8), 4);
}

static void at_or_after_the_last_is_count(void **state)
{
	(void)state;
	assert_int_equal(count_at_or_before(9), 5);
	assert_int_equal(count_at_or_before(1e9), 5);
}

static void no_keys_reads_nothing(void **state)
{
	(void)state;
	assert_int_equal(search_at_or_before(NULL, 0, sizeof(double), 3), 0);
}

/* One field of an array of structs, the stride the struct's size. */
static void a_field_of_structs(void **state)
{
	(void)state;
	struct item {
		char tag;
		double at;
		int payload[3];
	} items[100];
	for (int i = 0; i < 100; i++)
		items[i] = (struct item){'x', 10.0 * i, {i, i, i}};
	for (int i = 0; i < 100; i++) {
		size_t n = search_at_or_before(&items[0].at, 100, sizeof(items[0]),
					       10.0 * i + 3);
		assert_int_equal(n, i + 1);
		assert_int_equal(items[n - 1].payload[0], i);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(before_the_first_is_zero),
		cmocka_unit_test(exactly_at_a_key_counts_it),
		cmocka_unit_test(between_keys),
		cmocka_unit_test(at_or_after_the_last_is_count),
		cmocka_unit_test(no_keys_reads_nothing),
		cmocka_unit_test(a_field_of_structs),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
