/*
 * choreo(5) "A script entry", more ways to play an entry: phase, reverse and blend timing
 * on scripts written by hand (eval/script.h); mirror of every channel, blends
 * of every channel with each side's own k, blends across repeats, slerped
 * and mirrored slerped rotations through choreo_load() and the pose; ease
 * pairs against the scalar formula.
 *
 * Fixture: tests/unit/fixtures/plays.yaml (figure duo of class pair: body,
 * l_arm, r_arm, head; l_arm and r_arm are a mirror pair). Every expected
 * value is worked out by hand in the comments.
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
#include "../../generator/eval/ease.h"
#include "../../generator/eval/pose.h"
#include "../../generator/eval/script.h"
#include "../../generator/eval/skeleton.h"
#include "../../generator/load/choreo.h"
#include "../../generator/model.h"

#include "fixture.h"

#define TOL 1e-12

static const double pi = 3.14159265358979323846;

/* ---- timing on scripts written by hand: L = 10 ---- */

static action cycle = {.name = "cycle", .length = 10, .cyclic = true};
static const action *const one_action[] = {&cycle, &cycle};
static const double f20[] = {20, 20}, span25[] = {25, 25}, twice[] = {2, 1};
static const double start0[] = {0, 50}, k1[] = {1, 1};

static script one_entry(const play_options *o)
{
	script s = {1, one_action, f20, span25, twice, start0, k1, 50, o};
	return s;
}

static double time_at(const script *s, double frame)
{
	return script_at(s, frame).time;
}

/* F 20, H 5, two plays, phase 0.25: a = (u 10 / 20 + 2.5) mod 10, and
 * (10 + 2.5) mod 10 = 2.5 in the hold. */
static void phase_quarter_with_repeat(void **state)
{
	(void)state;
	play_options o = {.phase = 0.25};
	script s = one_entry(&o);
	assert_near(time_at(&s, 0), 2.5, TOL);
	assert_near(time_at(&s, 10), 7.5, TOL);
	assert_near(time_at(&s, 15), 0, TOL);	/* 7.5 + 2.5 wraps to 0 */
	assert_near(time_at(&s, 19), 2, TOL);	/* 9.5 + 2.5 = 12 */
	assert_near(time_at(&s, 20), 2.5, TOL); /* u = F: the hold */
	assert_near(time_at(&s, 24), 2.5, TOL);
	assert_near(time_at(&s, 25), 2.5, TOL); /* the second play's start */
	assert_near(time_at(&s, 40), 0, TOL);
	assert_near(time_at(&s, 49), 2.5, TOL);
	assert_near(time_at(&s, 80), 2.5, TOL); /* past the end: the hold's */
}

static void phase_near_one(void **state)
{
	(void)state;
	play_options o = {.phase = 0.99};
	script s = one_entry(&o);
	assert_near(time_at(&s, 0), 9.9, TOL);
	assert_near(time_at(&s, 1), 0.4, 1e-12); /* 0.5 + 9.9 = 10.4 */
	assert_near(time_at(&s, 20), 9.9, TOL);
}

static void phase_zero_is_the_plain_play(void **state)
{
	(void)state;
	play_options o = {.phase = 0};
	script s = one_entry(&o);
	assert_near(time_at(&s, 0), 0, 0);
	assert_near(time_at(&s, 5), 2.5, 0);
	assert_near(time_at(&s, 20), 10, 0); /* L in the hold, not 0 */
	assert_near(time_at(&s, 22), 10, 0);
}

/* reverse: a = L - (time without reverse): L at u = 0, 0 at u = F and in
 * the hold; with phase 0.25, L minus the phased time. */
static void reverse_at_0_F_and_hold(void **state)
{
	(void)state;
	play_options o = {.reverse = true};
	script s = one_entry(&o);
	assert_near(time_at(&s, 0), 10, 0);
	assert_near(time_at(&s, 10), 5, 0);
	assert_near(time_at(&s, 20), 0, 0);
	assert_near(time_at(&s, 23), 0, 0);
	assert_near(time_at(&s, 25), 10, 0); /* the second play */
	play_options p = {.reverse = true, .phase = 0.25};
	script t = one_entry(&p);
	assert_near(time_at(&t, 0), 7.5, TOL);
	assert_near(time_at(&t, 15), 10, TOL);
	assert_near(time_at(&t, 20), 7.5, TOL);
}

/* Two entries, the second blending over 4: w = 3t^2 - 2t^3, t = u / 4, from
 * the first's end (u = F + H = 25: a = L = 10). */
static void blend_weights_and_before(void **state)
{
	(void)state;
	static const double span[] = {25, 20}, once[] = {1, 1}, start[] = {0, 25},
			    k[] = {2, 3};
	const play_options o[] = {{.reverse = false}, {.blend = 4}};
	script s = {2, one_action, f20, span, once, start, k, 45, o};
	script_point p = script_at(&s, 25);
	assert_int_equal(p.entry, 1);
	assert_near(p.weight, 0, 0);
	assert_ptr_equal(p.before.action, &cycle);
	assert_near(p.before.time, 10, 0);
	assert_near(p.before.k, 2, 0); /* the entry before's own k */
	assert_near(p.k, 3, 0);
	assert_near(script_at(&s, 26).weight, 0.15625, TOL); /* t = 1/4 */
	assert_near(script_at(&s, 27).weight, 0.5, TOL);     /* t = 1/2 */
	assert_near(script_at(&s, 28).weight, 0.84375, TOL); /* t = 3/4 */
	assert_near(script_at(&s, 29).weight, 1, 0);	     /* u = B: done */
	assert_near(script_at(&s, 10).weight, 1, 0);	     /* no blend */
}

/* The first entry blends from rest; a repeated entry from its own play
 * before, with its options (phase 0.5: that play ends at a = 5). */
static void blend_from_rest_and_across_repeats(void **state)
{
	(void)state;
	play_options o = {.blend = 4, .phase = 0.5};
	script s = one_entry(&o);
	script_point first = script_at(&s, 2);
	assert_near(first.weight, 0.5, TOL);
	assert_null(first.before.action);
	script_point second = script_at(&s, 25);
	assert_near(second.weight, 0, 0);
	assert_ptr_equal(second.before.action, &cycle);
	assert_near(second.before.time, 5, TOL);
	assert_near(second.time, 5, TOL);
}

/* ---- ease pairs ---- */

static double scalar(double e, double u)
{
	return (1 - e) * u + e * (3 * u * u - 2 * u * u * u);
}

/*
 * [0, 0] is linear and [1, 1] the full ease, as the scalar formula; [0, 1]:
 * (1-u)^2 u + 3 (1-u) u^2 + u^3, at u = 1/2: 1/8 + 3/8 + 1/8 = 0.625, at 1/4:
 * 9/64 + 9/64 + 1/64 = 0.296875; [1, 0]: 2 (1-u) u^2 + u^3, at 1/2: 0.375, at
 * 3/4: 9/32 + 27/64 = 0.703125.
 */
static void ease_pairs(void **state)
{
	(void)state;
	const double us[] = {0, 0.1, 0.25, 0.5, 0.75, 0.9, 1};
	for (size_t i = 0; i < sizeof(us) / sizeof(us[0]); i++) {
		double u = us[i];
		assert_near(ease_apply((easing){0, 0}, u), u, TOL);
		assert_near(ease_apply((easing){1, 1}, u), 3 * u * u - 2 * u * u * u,
			    TOL);
		assert_true(ease_apply((easing){0.3, 0.3}, u) == scalar(0.3, u));
		/* the Bezier with in = out is the scalar formula too */
		double v = 1 - u, e = 0.3;
		assert_near(v * v * u * (1 - e) + v * u * u * (2 + e) + u * u * u,
			    scalar(e, u), TOL);
	}
	assert_near(ease_apply((easing){0, 1}, 0.5), 0.625, TOL);
	assert_near(ease_apply((easing){0, 1}, 0.25), 0.296875, TOL);
	assert_near(ease_apply((easing){1, 0}, 0.5), 0.375, TOL);
	assert_near(ease_apply((easing){1, 0}, 0.75), 0.703125, TOL);
	assert_near(ease_apply((easing){0, 1}, 0), 0, 0);
	assert_near(ease_apply((easing){0, 1}, 1), 1, 0);
	assert_near(ease_apply((easing){1, 0}, 1), 1, 0);
}

/* ---- through the loader and the pose ---- */

FIXTURE_GROUP("tests/unit/fixtures/plays.yaml")

enum { BODY, L_ARM, R_ARM, HEAD };

static const character *named(const char *name)
{
	return fixture_character(m, name);
}

/* The motion that poses bone i of ch at `frame` (skeleton_motion). */
static void bone_motion(const character *ch, size_t i, double frame, motion *out)
{
	script_point parts[8];
	assert_true(ch->part_count <= 8);
	skeleton_time t;
	skeleton_at(&t, ch, frame, parts, NULL);
	skeleton_motion(&t, i, out);
}

/* Every channel of a bone at a frame against 15 values (enum channel). */
static void expect_channels(const char *name, int index, double frame,
			    const double want[CH_COUNT])
{
	motion mo;
	bone_motion(named(name), (size_t)index, frame, &mo);
	assert_false(mo.slerped);
	for (int c = 0; c < CH_COUNT; c++) {
		if (!(fabs(mo.ch[c] - want[c]) <= TOL)) {
			print_error("%s bone %d frame %g: channel %d = %.17g, expected "
				    "%.17g\n",
				    name, index, frame, c, mo.ch[c], want[c]);
			fail();
		}
	}
}

static double tilt_at(const char *name, int index, double frame)
{
	motion mo;
	bone_motion(named(name), (size_t)index, frame, &mo);
	return mo.ch[CH_TILT];
}

/* Channel order: roll tilt swivel, tx ty tz, sx sy sz, then the second and
 * third triples. pose_l gives l_arm every channel, translations times k = 2. */
static const double l_arm_pose[CH_COUNT] = {10, 20, 30, 0.2, 0.4, 0.6, 2, 3,
					    4,	5,  6,	7,   8,	  9,   1};
static const double head_pose[CH_COUNT] = {11, 12, 13, 0.8, 1.0, 1.2, 1, 1,
					   1,  0,  0,  0,   0,	 0,   0};

static void plain_play(void **state)
{
	(void)state;
	expect_channels("plain", L_ARM, 5, l_arm_pose);
	expect_channels("plain", HEAD, 5, head_pose);
	const double r_arm[CH_COUNT] = {0, -40, 0, 0, 0, 0, 1, 1, 1};
	expect_channels("plain", R_ARM, 5, r_arm);
}

/* Mirrored: r_arm takes l_arm's values with every roll and swivel and the
 * translation's x negated; l_arm takes r_arm's; head, unpaired, its own. */
static void mirror_of_every_channel(void **state)
{
	(void)state;
	const double r_arm[CH_COUNT] = {-10, 20, -30, -0.2, 0.4, 0.6, 2, 3,
					4,   -5, 6,   -7,   -8,	 9,   -1};
	expect_channels("mirrored", R_ARM, 5, r_arm);
	const double l_arm[CH_COUNT] = {0, -40, 0, 0, 0, 0, 1, 1, 1};
	expect_channels("mirrored", L_ARM, 5, l_arm);
	const double head[CH_COUNT] = {-11, 12, -13, -0.8, 1.0, 1.2, 1, 1, 1};
	expect_channels("mirrored", HEAD, 5, head);
	const double rest[CH_COUNT] = {0, 0, 0, 0, 0, 0, 1, 1, 1};
	expect_channels("mirrored", BODY, 5, rest);
}

/*
 * duo is symmetric about x = 0, so the mirrored play's world frames are the
 * plain play's reflected: with D = diag(-1, 1, 1), p -> ((p D) W + t) D, so
 * W'[r][c] = D[r] W[r][c] D[c] and t' = t D, for the partner's bone.
 */
static void mirror_reflects_the_pose(void **state)
{
	(void)state;
	static const int partner[] = {BODY, R_ARM, L_ARM, HEAD};
	static const double d[3] = {-1, 1, 1};
	pose_frame(p, 5);
	size_t plain = fixture_first_bone(m, "plain"),
	       mirrored = fixture_first_bone(m, "mirrored");
	for (int b = 0; b < 4; b++) {
		affine w = p->world[plain + (size_t)partner[b]];
		affine r = p->world[mirrored + (size_t)b];
		for (int i = 0; i < 3; i++) {
			for (int j = 0; j < 3; j++)
				assert_near(r.m[i][j], d[i] * w.m[i][j] * d[j], 1e-12);
			assert_near(r.m[3][i], w.m[3][i] * d[i], 1e-12);
		}
	}
}

/*
 * blended: pose_l (k 2) for 10 frames, then lift_r (k 0.5) blended over 4.
 * The pose before is pose_l's end: l_arm_pose, head_pose, r_arm tilt -40.
 * lift_r at u: r_arm tilt 6u, translate y 0.01 u times k 0.5.
 */
static void blend_at_0_half_and_end(void **state)
{
	(void)state;
	expect_channels("blended", L_ARM, 10, l_arm_pose);
	expect_channels("blended", HEAD, 10, head_pose);
	assert_near(tilt_at("blended", R_ARM, 10), -40, TOL);
	/* u = 2, w = 1/2: halfway from pose_l's end to rest */
	const double l_half[CH_COUNT] = {5,   10,  15, 0.1, 0.2, 0.3, 1.5, 2,
					 2.5, 2.5, 3,  3.5, 4,	 4.5, 0.5};
	expect_channels("blended", L_ARM, 12, l_half);
	/* r_arm: tilt (-40 + 12) / 2, y (0 + 0.02 k) / 2 with lift_r's k 0.5 */
	const double r_half[CH_COUNT] = {0, -14, 0, 0, 0.005, 0, 1, 1, 1};
	expect_channels("blended", R_ARM, 12, r_half);
	/* u = 1, w = 0.15625: 0.84375 (-40) + 0.15625 (6) */
	assert_near(tilt_at("blended", R_ARM, 11), -32.8125, TOL);
	/* u = 4 = B: lift_r alone */
	const double r_end[CH_COUNT] = {0, 24, 0, 0, 0.02, 0, 1, 1, 1};
	expect_channels("blended", R_ARM, 14, r_end);
	const double rest[CH_COUNT] = {0, 0, 0, 0, 0, 0, 1, 1, 1};
	expect_channels("blended", L_ARM, 14, rest);
}

/* The first entry blends from rest: at u = 2 halfway to pose_l. */
static void blend_of_the_first_entry_from_rest(void **state)
{
	(void)state;
	const double rest[CH_COUNT] = {0, 0, 0, 0, 0, 0, 1, 1, 1};
	expect_channels("first", L_ARM, 0, rest);
	const double half[CH_COUNT] = {5,   10,	 15, 0.1, 0.2, 0.3, 1.5, 2,
				       2.5, 2.5, 3,  3.5, 4,   4.5, 0.5};
	expect_channels("first", L_ARM, 2, half);
	expect_channels("first", L_ARM, 4, l_arm_pose);
}

/*
 * sweep (tilt 9 per frame) played twice with blend 4: the second play starts
 * from the first's end, tilt 90, not from its own tilt 0; reversed, each
 * play runs 90 to 0 and the second starts from 0, not 90.
 */
static void blend_across_repeats(void **state)
{
	(void)state;
	assert_near(tilt_at("again", L_ARM, 2), 9, TOL);   /* (0 + 18) / 2 */
	assert_near(tilt_at("again", L_ARM, 10), 90, TOL); /* w = 0 */
	assert_near(tilt_at("again", L_ARM, 12), 54, TOL); /* (90 + 18) / 2 */
	assert_near(tilt_at("again", L_ARM, 14), 36, TOL);
	assert_near(tilt_at("again_reversed", L_ARM, 0), 0, TOL);  /* rest */
	assert_near(tilt_at("again_reversed", L_ARM, 2), 36, TOL); /* 72 / 2 */
	assert_near(tilt_at("again_reversed", L_ARM, 9), 9, TOL);
	assert_near(tilt_at("again_reversed", L_ARM, 10), 0, TOL); /* w = 0 */
	assert_near(tilt_at("again_reversed", L_ARM, 12), 36, TOL);
	assert_near(tilt_at("again_reversed", L_ARM, 14), 54, TOL);
}

/* swing: tilt 18 a frame up to 90 at a = 5 and back to 0 at 10; F 20, H 5,
 * phase 0.25: a = u / 2 + 2.5 mod 10. */
static void phase_through_the_pose(void **state)
{
	(void)state;
	assert_near(tilt_at("phased", L_ARM, 0), 45, TOL);
	assert_near(tilt_at("phased", L_ARM, 15), 0, TOL);
	assert_near(tilt_at("phased", L_ARM, 19), 36, TOL);
	assert_near(tilt_at("phased", L_ARM, 22), 45, TOL);
	assert_near(tilt_at("phased", L_ARM, 30), 90, TOL); /* second play, u 5 */
}

static void assert_rows(affine a, const double want[4][3])
{
	for (int r = 0; r < 4; r++)
		for (int c = 0; c < 3; c++)
			assert_near(a.m[r][c], want[r][c], 1e-12);
}

/* l_arm of `name` at `frame` at roll 180, then swivel 30, with its pivot at
 * <-0.2, 1.4, 0> (worked out below). */
static void expect_l_arm_at_roll_180(const char *name, double frame)
{
	double c = cos(pi / 6), s = 0.5;
	pose_frame(p, frame);
	const double left[4][3] = {{-c, -s, 0}, {-s, c, 0}, {0, 0, -1}, {-0.2, 1.4, 0}};
	assert_rows(p->world[fixture_first_bone(m, name) + L_ARM], left);
}

/*
 * turn_slerp: roll 170 to -170 with swivel 30 kept, 4 frames. At frame 2 the
 * shorter arc is at roll 180, then swivel 30: x -> -x -> <-c, -s, 0>,
 * y -> <-s, c, 0>, z -> -z (c = cos 30, s = sin 30); the pivot at
 * <0,1,0> + <-0.2,0.4,0>. Mirrored, r_arm's rows are these reflected
 * (row r, column j times D[r] D[j]), its pivot at x = +0.2.
 */
static void slerped_and_mirrored_slerp(void **state)
{
	(void)state;
	double c = cos(pi / 6), s = 0.5;
	expect_l_arm_at_roll_180("slerped", 2);
	const double right[4][3] = {{-c, s, 0}, {s, c, 0}, {0, 0, -1}, {0.2, 1.4, 0}};
	assert_rows(p->world[fixture_first_bone(m, "slerped_mirror") + R_ARM], right);
	/* frame 1, roll 175: x -> <cos 175, 0, -sin 175> -> swivel 30 */
	double c175 = cos(175 * pi / 180), s175 = sin(175 * pi / 180);
	pose_frame(p, 1);
	affine l1 = p->world[fixture_first_bone(m, "slerped") + L_ARM];
	assert_near(l1.m[0][0], c175 * c, 1e-12);
	assert_near(l1.m[0][1], c175 * s, 1e-12);
	assert_near(l1.m[0][2], -s175, 1e-12);
	affine r1 = p->world[fixture_first_bone(m, "slerped_mirror") + R_ARM];
	assert_near(r1.m[0][0], c175 * c, 1e-12);
	assert_near(r1.m[0][1], -c175 * s, 1e-12);
	assert_near(r1.m[0][2], s175, 1e-12);
	motion mo;
	bone_motion(named("slerped_mirror"), R_ARM, 1, &mo);
	assert_true(mo.slerped);
}

/* turn_slerp ends at roll -170 (swivel 30); hold_170 (slerp) blends from
 * there to roll 170 over 2 frames: halfway is the shorter arc's roll 180,
 * the rows of slerped_and_mirrored_slerp's frame 2 (channel by channel it
 * would be roll 0). */
static void blend_by_slerp_takes_the_shorter_arc(void **state)
{
	(void)state;
	expect_l_arm_at_roll_180("blend_slerp", 5);
}

/* A key's ease pair [0, 1]: at u = 1/2 the camera is 0.625 of the way. */
static void key_ease_pair(void **state)
{
	(void)state;
	pose_frame(p, 5);
	assert_near(p->camera.location.x, 6.25, TOL);
	pose_frame(p, 2.5);
	assert_near(p->camera.location.x, 2.96875, TOL); /* 10 * 0.296875 */
}

/* A SubAction's ease [1, 0]: at u = 1/2, 90 * 0.375; at 3/4, 90 * 0.703125. */
static void subaction_ease_pair(void **state)
{
	(void)state;
	assert_near(tilt_at("eased_pair", L_ARM, 5), 33.75, TOL);
	assert_near(tilt_at("eased_pair", L_ARM, 7.5), 63.28125, TOL);
	assert_near(tilt_at("eased_pair", L_ARM, 10), 90, 0);
}

/*
 * A slerp action caught at the very start of its between frames (u' = 0)
 * gives its angles, not a rotation: an euler entry blending from there mixes
 * channel by channel, as choreo(5) "A script entry" says of a blend into an euler action.
 * One role, tilt 170 (a jump) then tilt -170 over 10 frames: at time 0 the second
 * SubAction has begun and its eased u is 0; at time 5 it is half way.
 */
static void slerp_at_its_start_gives_angles(void **state)
{
	(void)state;
	static const char *const roles[] = {"leg"};
	static const int parents[] = {-1};
	klass one = {
		.name = "one", .role_count = 1, .roles = roles, .role_parent = parents};
	subaction e[2];
	memset(e, 0, sizeof(e));
	memcpy(e[0].from, channel_rest, sizeof(e[0].from));
	memcpy(e[0].to, channel_rest, sizeof(e[0].to));
	e[0].to[CH_TILT] = 170;
	memcpy(e[1].from, e[0].to, sizeof(e[1].from));
	memcpy(e[1].to, e[0].to, sizeof(e[1].to));
	e[1].to[CH_TILT] = -170;
	e[1].frames = 10;
	e[0].to_q = e[1].from_q = quat_roll_tilt_swivel(0, 170, 0);
	e[1].to_q = quat_negate(quat_roll_tilt_swivel(0, -170, 0));
	subaction_list list = {e, 2};
	action a = {.name = "turn",
		    .klass = &one,
		    .length = 10,
		    .slerp = true,
		    .by_role = &list};
	motion got;
	action_motion(&a, 0, 0, &got);
	assert_false(got.slerped);
	assert_near(got.ch[CH_TILT], 170, 0);
	action_motion(&a, 0, 5, &got);
	assert_true(got.slerped);
	action_motion(&a, 0, 10, &got);
	assert_false(got.slerped);
	assert_near(got.ch[CH_TILT], -170, 0);
}

int main(void)
{
	const struct CMUnitTest timing[] = {
		cmocka_unit_test(phase_quarter_with_repeat),
		cmocka_unit_test(phase_near_one),
		cmocka_unit_test(phase_zero_is_the_plain_play),
		cmocka_unit_test(reverse_at_0_F_and_hold),
		cmocka_unit_test(blend_weights_and_before),
		cmocka_unit_test(blend_from_rest_and_across_repeats),
		cmocka_unit_test(ease_pairs),
	};
	const struct CMUnitTest posed[] = {
		cmocka_unit_test(plain_play),
		cmocka_unit_test(mirror_of_every_channel),
		cmocka_unit_test(mirror_reflects_the_pose),
		cmocka_unit_test(blend_at_0_half_and_end),
		cmocka_unit_test(blend_of_the_first_entry_from_rest),
		cmocka_unit_test(blend_across_repeats),
		cmocka_unit_test(phase_through_the_pose),
		cmocka_unit_test(slerped_and_mirrored_slerp),
		cmocka_unit_test(blend_by_slerp_takes_the_shorter_arc),
		cmocka_unit_test(key_ease_pair),
		cmocka_unit_test(subaction_ease_pair),
		cmocka_unit_test(slerp_at_its_start_gives_angles),
	};
	return cmocka_run_group_tests(timing, NULL, NULL) |
	       cmocka_run_group_tests(posed, setup, teardown);
}
