/*
 * The frame list of -f (choreo(1) "OPTIONS"): 12 | 0-95 | 0-95/4 | 0,12,37, combined.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "../../generator/base/frames.h"

static frame_list list;

static void parses(const char *text)
{
	const char *why = frame_list_parse(&list, text);
	if (why)
		fail_msg("'%s' refused: %s", text, why);
}

static void assert_range(size_t i, long first, long last, long step)
{
	assert_true(i < list.count);
	assert_int_equal(list.ranges[i].first, first);
	assert_int_equal(list.ranges[i].last, last);
	assert_int_equal(list.ranges[i].step, step);
}

static void refused_with(const char *text, const char *why)
{
	const char *got = frame_list_parse(&list, text);
	assert_non_null(got);
	assert_string_equal(got, why);
}

static const char forms[] = "write 12, 0-95, 0-95/4 or 0,12,37";

static void one_frame(void **state)
{
	(void)state;
	parses("12");
	assert_int_equal(list.count, 1);
	assert_range(0, 12, 12, 1);
	assert_int_equal(frame_list_count(&list), 1);
	parses("0");
	assert_range(0, 0, 0, 1);
}

static void a_range_counts_both_ends(void **state)
{
	(void)state;
	parses("0-95");
	assert_range(0, 0, 95, 1);
	assert_int_equal(frame_list_count(&list), 96);
}

static void a_step_counts_the_frames_it_lands_on(void **state)
{
	(void)state;
	parses("0-95/4");
	assert_range(0, 0, 95, 4);
	assert_int_equal(frame_list_count(&list), 24); /* 0, 4, ... 92 */
	parses("3-10/7");
	assert_int_equal(frame_list_count(&list), 2); /* 3, 10 */
	parses("5/3");				      /* one frame, its step moot */
	assert_range(0, 5, 5, 3);
	assert_int_equal(frame_list_count(&list), 1);
}

static void items_in_the_order_written(void **state)
{
	(void)state;
	parses("37,0,12");
	assert_int_equal(list.count, 3);
	assert_range(0, 37, 37, 1);
	assert_range(1, 0, 0, 1);
	assert_range(2, 12, 12, 1);
	parses("0-9/3,20,4-5");
	assert_int_equal(list.count, 3);
	assert_range(0, 0, 9, 3);
	assert_range(1, 20, 20, 1);
	assert_range(2, 4, 5, 1);
	assert_int_equal(frame_list_count(&list), 4 + 1 + 2);
	/* a frame named twice is counted twice */
	parses("3,3");
	assert_int_equal(frame_list_count(&list), 2);
}

static void not_a_list(void **state)
{
	(void)state;
	const char *junk[] = {"",     "x",  "-1", "1-", "1-x", "1/",	  ",1",	  "1,",
			      "1,,2", "1 ", " 1", "+1", "1.5", "0-95/4x", "1-2-3"};
	for (size_t i = 0; i < sizeof(junk) / sizeof(junk[0]); i++)
		refused_with(junk[i], forms);
}

static void steps_and_directions(void **state)
{
	(void)state;
	refused_with("0-10/0", "a step must be at least 1");
	refused_with("5-2", "a range must not run backward");
	refused_with("1,5-2", "a range must not run backward");
}

static void numbers_past_long_are_refused(void **state)
{
	(void)state;
	refused_with("99999999999999999999999", forms);
	refused_with("0-99999999999999999999999", forms);
}

/* A step or a range near LONG_MAX never overflows: 23/LONG_MAX is frame 23
 * alone, and the k-th frame of a range is never past its last. */
static void steps_near_long_max(void **state)
{
	(void)state;
	parses("23/9223372036854775807");
	assert_int_equal(frame_list_count(&list), 1);
	assert_int_equal(frame_range_count(&list.ranges[0]), 1);
	assert_int_equal(frame_range_at(&list.ranges[0], 0), 23);
	parses("5-9223372036854775806/4611686018427387903");
	assert_int_equal(frame_range_count(&list.ranges[0]), 2);
	assert_int_equal(frame_range_at(&list.ranges[0], 1), 4611686018427387908L);
	parses("0-9223372036854775806");
	assert_int_equal(frame_range_count(&list.ranges[0]), 9223372036854775807L);
	assert_int_equal(frame_range_at(&list.ranges[0], 9223372036854775806L),
			 9223372036854775806L);
	parses("0-9223372036854775806,0-9223372036854775806");
	assert_int_equal(frame_list_count(&list), 9223372036854775807L); /* saturated */
}

static void at_most_4096_items(void **state)
{
	(void)state;
	static char text[4097 * 2 + 1];
	size_t n = 0;
	for (int i = 0; i < FRAMES_MAX_RANGES; i++) {
		text[n++] = '7';
		text[n++] = ',';
	}
	text[n - 1] = '\0';
	parses(text);
	assert_int_equal(list.count, FRAMES_MAX_RANGES);
	text[n - 1] = ',';
	text[n++] = '7';
	text[n] = '\0';
	refused_with(text, "more than 4096 items");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(one_frame),
		cmocka_unit_test(a_range_counts_both_ends),
		cmocka_unit_test(a_step_counts_the_frames_it_lands_on),
		cmocka_unit_test(items_in_the_order_written),
		cmocka_unit_test(not_a_list),
		cmocka_unit_test(steps_and_directions),
		cmocka_unit_test(numbers_past_long_are_refused),
		cmocka_unit_test(steps_near_long_max),
		cmocka_unit_test(at_most_4096_items),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
