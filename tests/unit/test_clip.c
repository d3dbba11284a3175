/*
 * clip: [A, B] (choreo(5) "A script entry"): the entry plays action time
 * A + a (B - A) / L, a the time the other options give over the whole action
 * (phase, reverse), and F defaults to B - A. On a script written by hand
 * (eval/script.h), and through choreo_load() and the pose on
 * tests/unit/fixtures/clips.yaml.
 * Every expected value is worked out by hand in the comments.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "near.h"

#include "../../generator/base/diag.h"
#include "../../generator/eval/action.h"
#include "../../generator/eval/pose.h"
#include "../../generator/eval/script.h"
#include "../../generator/eval/skeleton.h"
#include "../../generator/load/choreo.h"
#include "../../generator/model.h"

#include "fixture.h"

#define TOL 1e-12

/* ---- timing on a script written by hand: L = 10, F = 8, H = 0 ---- */

static action cycle = {.name = "cycle", .length = 10, .cyclic = true};
static const action *const one_action[] = {&cycle};
static const double f8[] = {8}, once[] = {1}, start0[] = {0}, k1[] = {1};

static double time_at(const play_options *o, double frame)
{
	script s = {1, one_action, f8, f8, once, start0, k1, 8, o};
	return script_at(&s, frame).time;
}

/* clip [2, 6] alone: a = u 10 / 8, then 2 + a 4 / 10 = 2 + u / 2. */
static void clip_alone(void **state)
{
	(void)state;
	play_options o = {.clipped = true, .clip_from = 2, .clip_to = 6};
	assert_near(time_at(&o, 0), 2, TOL);
	assert_near(time_at(&o, 4), 4, TOL);
	assert_near(time_at(&o, 7), 5.5, TOL);
	assert_near(time_at(&o, 8), 6, TOL);  /* u = F: B */
	assert_near(time_at(&o, 20), 6, TOL); /* past the end: stays */
}

/*
 * clip [2, 6] of a reversed entry phased 0.25: a0 = u 10 / 8, phased
 * (a0 + 2.5) mod 10, reversed 10 minus that, then clipped 2 + 0.4 a.
 * u 0: 2.5, 7.5 -> 5; u 2: 5, 5 -> 4; u 6: 10 mod 10 = 0, 10 -> 6;
 * u 7: 11.25 mod 10 = 1.25, 8.75 -> 5.5; u 8 (a0 = L): 2.5, 7.5 -> 5.
 */
static void clip_of_a_reversed_phased_entry(void **state)
{
	(void)state;
	play_options o = {.reverse = true,
			  .phase = 0.25,
			  .clipped = true,
			  .clip_from = 2,
			  .clip_to = 6};
	assert_near(time_at(&o, 0), 5, TOL);
	assert_near(time_at(&o, 2), 4, TOL);
	assert_near(time_at(&o, 6), 6, TOL);
	assert_near(time_at(&o, 7), 5.5, TOL);
	assert_near(time_at(&o, 8), 5, TOL);
}

/* ---- through the loader and the pose ---- */

FIXTURE_GROUP("tests/unit/fixtures/clips.yaml")

enum { L_ARM = 1 };

static const character *named(const char *name)
{
	return fixture_character(m, name);
}

static double tilt_at(const char *name, double frame)
{
	script_point parts[1];
	skeleton_time t;
	skeleton_at(&t, named(name), frame, parts, NULL);
	motion mo;
	skeleton_motion(&t, L_ARM, &mo);
	return mo.ch[CH_TILT];
}

/* F defaults to B - A; a given F and H are kept. */
static void frames_default_to_the_clip(void **state)
{
	(void)state;
	const script *s = &named("clipped")->parts[0].script;
	assert_near(s->frames[0], 4, 0);
	assert_near(s->span[0], 4, 0);
	assert_near(named("reversed_phased")->parts[0].script.frames[0], 6, 0);
	const script *t = &named("timed")->parts[0].script;
	assert_near(t->frames[0], 8, 0);
	assert_near(t->span[0], 10, 0);
}

/* sweep: tilt 9 a. clip [2, 6] in F = 4: a = 2 + u, tilt 18 .. 54; with F 8,
 * a = 2 + u / 2. */
static void clipped_sweep(void **state)
{
	(void)state;
	assert_near(tilt_at("clipped", 0), 18, TOL);
	assert_near(tilt_at("clipped", 2), 36, TOL);
	assert_near(tilt_at("clipped", 4), 54, TOL);
	assert_near(tilt_at("clipped", 9), 54, TOL);
	assert_near(tilt_at("timed", 4), 36, TOL);
	assert_near(tilt_at("timed", 9), 54, TOL); /* the hold: B */
}

/*
 * swing (cyclic, L 10): tilt 18 a up to a = 5, 18 (10 - a) after. clip
 * [2, 8], F 6, reverse, phase 0.25: a0 = u 10 / 6, phased, reversed, then
 * 2 + 0.6 a. u 0: 2.5, 7.5 -> 6.5, tilt 63; u 1: 4.1667, 5.8333 -> 5.5,
 * tilt 81; u 3: 7.5, 2.5 -> 3.5, tilt 63; u 4.5: 10 mod 10 = 0, 10 -> 8,
 * tilt 36; u 5: 0.8333, 9.1667 -> 7.5, tilt 45; u 6: 2.5, 7.5 -> 6.5, 63.
 */
static void clipped_reversed_phased_swing(void **state)
{
	(void)state;
	assert_near(tilt_at("reversed_phased", 0), 63, 1e-9);
	assert_near(tilt_at("reversed_phased", 1), 81, 1e-9);
	assert_near(tilt_at("reversed_phased", 3), 63, 1e-9);
	assert_near(tilt_at("reversed_phased", 4.5), 36, 1e-9);
	assert_near(tilt_at("reversed_phased", 5), 45, 1e-9);
	assert_near(tilt_at("reversed_phased", 6), 63, 1e-9);
}

/*
 * sweep clipped [0, 5] (F 5), twice, blend 2: each play tilts 0 to 45; the
 * second starts from the first's clipped end, 45: at u 1, w = 1/2, now
 * a = 1 (tilt 9): (45 + 9) / 2 = 27. The first play blends from rest:
 * u 1, tilt 9 / 2.
 */
static void clip_across_repeats(void **state)
{
	(void)state;
	assert_near(tilt_at("repeated", 1), 4.5, TOL);
	assert_near(tilt_at("repeated", 4), 36, TOL);
	assert_near(tilt_at("repeated", 5), 45, TOL); /* w = 0: the end before */
	assert_near(tilt_at("repeated", 6), 27, TOL);
	assert_near(tilt_at("repeated", 10), 45, TOL);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(clip_alone),
		cmocka_unit_test(clip_of_a_reversed_phased_entry),
		cmocka_unit_test(frames_default_to_the_clip),
		cmocka_unit_test(clipped_sweep),
		cmocka_unit_test(clipped_reversed_phased_swing),
		cmocka_unit_test(clip_across_repeats),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
