/*
 * action evaluation (choreo(5) "ACTION FILES", "TIMING"): channel values at an action
 * time, at every boundary: before the first entry, a role without entries, exactly at a
 * key, inside linear and eased segments, holds, jumps, after the end.
 *
 * The subactions are written by hand the way choreo(5) "TIMING" defines them: entry i
 * starts at the sum of frames + hold before it, moves from the values at the
 * end of entry i-1 (rest before the first) to its targets; a channel it leaves
 * out keeps its value.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "near.h"

#include "../../generator/eval/action.h"
#include "../../generator/eval/ease.h"

#define TOL 1e-12

typedef struct {
	double frames, hold, ease;
	int count;	/* channels given */
	int channel[3]; /* enum channel */
	double value[3];
} entry_spec;

static const double rest[CH_COUNT] = {0, 0, 0, 0, 0, 0, 1, 1, 1};

static void build(subaction *out, const entry_spec *in, size_t n)
{
	double from[CH_COUNT];
	double start = 0;
	for (int c = 0; c < CH_COUNT; c++)
		from[c] = rest[c];
	for (size_t i = 0; i < n; i++) {
		subaction *e = &out[i];
		e->start = start;
		e->frames = in[i].frames;
		e->hold = in[i].hold;
		e->ease = (easing){in[i].ease, in[i].ease};
		for (int c = 0; c < CH_COUNT; c++)
			e->from[c] = e->to[c] = from[c];
		for (int k = 0; k < in[i].count; k++)
			e->to[in[i].channel[k]] = in[i].value[k];
		for (int c = 0; c < CH_COUNT; c++)
			from[c] = e->to[c];
		start += in[i].frames + in[i].hold;
	}
}

/* Roles: 0 forearm (the thesis), 1 idle (no entries), 2 busy, 3 lifted. */
static const char *const role_names[] = {"forearm", "idle", "busy", "lifted"};
static const int role_parents[] = {-1, 0, 0, 0};

/* The thesis's forearm: hold 6, tilt 35 in 6, tilt 0 in 6, hold 6. */
static const entry_spec forearm[] = {
	{0, 6, 0, 0, {0}, {0}},
	{6, 0, 0, 1, {CH_TILT}, {35}},
	{6, 0, 0, 1, {CH_TILT}, {0}},
	{0, 6, 0, 0, {0}, {0}},
};

/*
 * busy: a jump at 0 to tilt -30, roll 10, scale x 2; tilt 30 in 12 fully
 * eased; tilt -30 and translate x 0.5 in 12 with ease 0.5, then hold 4; at 28
 * a jump to swivel 45, held 2. Length 30.
 */
static const entry_spec busy[] = {
	{0, 0, 0, 3, {CH_TILT, CH_ROLL, CH_SX}, {-30, 10, 2}},
	{12, 0, 1, 1, {CH_TILT}, {30}},
	{12, 4, 0.5, 2, {CH_TILT, CH_TX}, {-30, 0.5}},
	{0, 2, 0, 1, {CH_SWIVEL}, {45}},
};

/* lifted: choreos/arm.yaml's forearm, tilt 90 in 10 with ease 1, then a scale in 4. */
static const entry_spec lifted[] = {
	{10, 0, 1, 1, {CH_TILT}, {90}},
	{4, 0, 0, 3, {CH_SX, CH_SY, CH_SZ}, {3, 0.5, 1}},
};

static subaction forearm_entries[4], busy_entries[4], lifted_entries[2];
static subaction_list lists[4];
static klass test_class = {"test", 4, role_names, role_parents, NULL};
static action test_action;

static int setup(void **state)
{
	(void)state;
	build(forearm_entries, forearm, 4);
	build(busy_entries, busy, 4);
	build(lifted_entries, lifted, 2);
	lists[0].entries = forearm_entries;
	lists[0].count = 4;
	lists[1].entries = NULL;
	lists[1].count = 0;
	lists[2].entries = busy_entries;
	lists[2].count = 4;
	lists[3].entries = lifted_entries;
	lists[3].count = 2;
	test_action.name = "test";
	test_action.klass = &test_class;
	test_action.reference = 0;
	test_action.length = 30;
	test_action.by_role = lists;
	return 0;
}

/* All channels at a time, expected values given for every channel. */
static void expect(int role, double time, const double want[CH_COUNT])
{
	double out[CH_COUNT];
	for (int c = 0; c < CH_COUNT; c++)
		out[c] = -999;
	action_channels(&test_action, role, time, out);
	for (int c = 0; c < CH_COUNT; c++) {
		if (!(fabs(out[c] - want[c]) <= TOL)) {
			print_error("role %d at time %g: channel %d = %.17g, expected "
				    "%.17g\n",
				    role, time, c, out[c], want[c]);
			fail();
		}
	}
}

/* Only the tilt; the other channels must be at rest. */
static void expect_tilt(int role, double time, double tilt)
{
	double want[CH_COUNT] = {0, tilt, 0, 0, 0, 0, 1, 1, 1};
	expect(role, time, want);
}

static easing even(double e)
{
	return (easing){e, e};
}

static void ease_values(void **state)
{
	(void)state;
	const double es[] = {0, 0.5, 1};
	for (int i = 0; i < 3; i++) {
		assert_near(ease_apply(even(es[i]), 0), 0, TOL);
		assert_near(ease_apply(even(es[i]), 0.5), 0.5, TOL);
		assert_near(ease_apply(even(es[i]), 1), 1, TOL);
	}
	/* u = 1/4: 3u^2 - 2u^3 = 3/16 - 2/64 = 0.15625 */
	assert_near(ease_apply(even(0), 0.25), 0.25, TOL);
	assert_near(ease_apply(even(1), 0.25), 0.15625, TOL);
	assert_near(ease_apply(even(0.5), 0.25), 0.203125, TOL);
	/* u = 3/4: 27/16 - 54/64 = 0.84375 */
	assert_near(ease_apply(even(1), 0.75), 0.84375, TOL);
	assert_near(ease_apply(even(0.5), 0.75), 0.796875, TOL);
	/* u = 0.1, e = 1: 0.03 - 0.002 */
	assert_near(ease_apply(even(1), 0.1), 0.028, TOL);
}

/* A walk's forearm (hold 6, tilt 35 in 6, 0 in 6, hold 6): tilt 0 until 6, 35 at
 * 12, 0 at 18, then held. */
static void thesis_forearm(void **state)
{
	(void)state;
	expect_tilt(0, 0, 0);
	expect_tilt(0, 3, 0); /* in the first hold */
	expect_tilt(0, 6, 0); /* the swing starts */
	expect_tilt(0, 7.5, 8.75);
	expect_tilt(0, 9, 17.5);
	expect_tilt(0, 12, 35); /* exactly at the key */
	expect_tilt(0, 15, 17.5);
	expect_tilt(0, 18, 0);
	expect_tilt(0, 24, 0); /* the end of the last hold */
	expect_tilt(0, 30, 0); /* after the end */
	expect_tilt(0, 11.999, 35 * 5.999 / 6);
}

static void role_without_entries_is_at_rest(void **state)
{
	(void)state;
	const double times[] = {-1, 0, 0.5, 12, 29.5, 30, 1e6};
	for (size_t i = 0; i < sizeof(times) / sizeof(times[0]); i++)
		expect(1, times[i], rest);
}

static void before_the_first_entry_is_rest(void **state)
{
	(void)state;
	expect(2, -0.5, rest);
	expect(2, -1e-9, rest);
	expect(0, -3, rest);
	expect(3, -1, rest);
}

/* A first entry with frames moves from rest: at its start it is still rest. */
static void first_segment_starts_at_rest(void **state)
{
	(void)state;
	expect_tilt(3, 0, 0);
	/* u = 0.25 fully eased: 90 * 0.15625 */
	expect_tilt(3, 2.5, 14.0625);
	expect_tilt(3, 5, 45);
	/* u = 0.75: 90 * 0.84375 */
	expect_tilt(3, 7.5, 75.9375);
	expect_tilt(3, 10, 90);
}

/* A jump (frames 0) at time 0: its targets hold from 0 itself. */
static void jump_at_start(void **state)
{
	(void)state;
	double at0[CH_COUNT] = {10, -30, 0, 0, 0, 0, 2, 1, 1};
	expect(2, 0, at0);
}

/* tilt -30 -> 30 over 0..12, ease 1: u' = 3u^2 - 2u^3. */
static void fully_eased_segment(void **state)
{
	(void)state;
	double w[CH_COUNT] = {10, 0, 0, 0, 0, 0, 2, 1, 1};
	w[CH_TILT] = -30 + 60 * 0.15625; /* u = 0.25 */
	expect(2, 3, w);
	w[CH_TILT] = 0; /* u = 0.5 */
	expect(2, 6, w);
	w[CH_TILT] = -30 + 60 * 0.84375; /* u = 0.75 */
	expect(2, 9, w);
	w[CH_TILT] = 30; /* exactly at the key */
	expect(2, 12, w);
}

/* tilt 30 -> -30 and translate x 0 -> 0.5 over 12..24 with ease 0.5. */
static void half_eased_segment_and_hold(void **state)
{
	(void)state;
	double w[CH_COUNT] = {10, 0, 0, 0, 0, 0, 2, 1, 1};
	w[CH_TILT] = 30 - 60 * 0.203125; /* u = 0.25 */
	w[CH_TX] = 0.5 * 0.203125;
	expect(2, 15, w);
	w[CH_TILT] = 30 - 60 * 0.796875; /* u = 0.75 */
	w[CH_TX] = 0.5 * 0.796875;
	expect(2, 21, w);
	w[CH_TILT] = -30;
	w[CH_TX] = 0.5;
	expect(2, 24, w); /* the key */
	expect(2, 26, w); /* the hold 24..28 */
	expect(2, 27.999, w);
}

/* A jump later on: at 28 swivel 45, the other channels keep their values. */
static void jump_later_and_after_the_end(void **state)
{
	(void)state;
	double w[CH_COUNT] = {10, -30, 45, 0.5, 0, 0, 2, 1, 1};
	expect(2, 28, w);
	expect(2, 29, w);
	expect(2, 30, w);
	expect(2, 31, w);
	expect(2, 1e7, w);
}

/* Scale channels move like the others, from 1. */
static void scale_segment(void **state)
{
	(void)state;
	double w[CH_COUNT] = {0, 90, 0, 0, 0, 0, 1, 1, 1};
	w[CH_SX] = 1 + 2 * 0.5; /* 12 is halfway through 10..14, linear */
	w[CH_SY] = 1 - 0.5 * 0.5;
	expect(3, 12, w);
	w[CH_SX] = 3;
	w[CH_SY] = 0.5;
	expect(3, 14, w);
	expect(3, 100, w);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(ease_values),
		cmocka_unit_test(thesis_forearm),
		cmocka_unit_test(role_without_entries_is_at_rest),
		cmocka_unit_test(before_the_first_entry_is_rest),
		cmocka_unit_test(first_segment_starts_at_rest),
		cmocka_unit_test(jump_at_start),
		cmocka_unit_test(fully_eased_segment),
		cmocka_unit_test(half_eased_segment_and_hold),
		cmocka_unit_test(jump_later_and_after_the_end),
		cmocka_unit_test(scale_segment),
	};
	return cmocka_run_group_tests(tests, setup, NULL);
}
