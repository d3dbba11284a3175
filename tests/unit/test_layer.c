/*
 * Layers (choreo(5) "A layer"), through choreo_load() and the pose, on
 * tests/unit/fixtures/layers.yaml (figure limber, class limbs: root; l_up,
 * l_low, l_tip; r_up, r_low, r_tip; top, the arms a mirror pair). The base
 * motion M is base_pose's (every role held: l_up tilt -20 swivel 30, top
 * tilt 5 roll 15, the others tilt 5) or stand_still's (l_up swivel 30).
 * raise, played in 10 frames, gives at frame f < 10 l_up tilt 4f, l_low tilt
 * 3f, translate y 0.01f, scale 1 + 0.1f, and lists no other role. Every
 * expected value is worked out by hand in the comments.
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
#include "../../generator/eval/skeleton.h"
#include "../../generator/load/choreo.h"
#include "../../generator/model.h"

#include "fixture.h"

#define TOL 1e-12

enum { ROOT, L_UP, L_LOW, L_TIP, R_UP, R_LOW, R_TIP, TOP, BONES };

FIXTURE_GROUP("tests/unit/fixtures/layers.yaml")

static const character *named(const char *name)
{
	return fixture_character(m, name);
}

/* Bone `index` of a character at a frame, with the layers' points made once
 * for the frame (as a frame is posed); the same as each bone evaluating its
 * layers itself (as the followed path's chain does), bit for bit. */
static motion motion_of(const char *name, int index, double frame)
{
	const character *c = named(name);
	script_point parts[2];
	layer_point layers[4];
	assert_true(c->part_count <= 2 && c->layers.count <= 4);
	skeleton_time t;
	skeleton_at(&t, c, frame, parts, layers);
	motion mo, alone;
	skeleton_motion(&t, (size_t)index, &mo);
	skeleton_at(&t, c, frame, parts, NULL);
	skeleton_motion(&t, (size_t)index, &alone);
	assert_memory_equal(mo.ch, alone.ch, sizeof(mo.ch));
	assert_int_equal(mo.slerped, alone.slerped);
	return mo;
}

/* Channels roll tilt swivel, tx ty tz, sx sy sz of an unslerped motion. */
static void expect(const char *name, int index, double frame, const double want[9])
{
	motion mo = motion_of(name, index, frame);
	assert_false(mo.slerped);
	for (int c = 0; c < 9; c++) {
		if (!(fabs(mo.ch[c] - want[c]) <= TOL)) {
			print_error("%s bone %d frame %g: channel %d = %.17g, expected "
				    "%.17g\n",
				    name, index, frame, c, mo.ch[c], want[c]);
			fail();
		}
	}
}

static void expect_same_motion(const char *a, const char *b, int index, double frame)
{
	motion x = motion_of(a, index, frame), y = motion_of(b, index, frame);
	assert_int_equal(x.slerped, y.slerped);
	assert_memory_equal(x.ch, y.ch, sizeof(x.ch));
}

static const double tilt5[9] = {0, 5, 0, 0, 0, 0, 1, 1, 1};
static const double l_up_base[9] = {0, -20, 30, 0, 0, 0, 1, 1, 1};

/* An arm from bone `up` (L_UP or R_UP): the upper and lower bones' channels,
 * and the tip's tilt 5. */
static void expect_arm(const char *name, int up, double frame, const double upper[9],
		       const double lower[9])
{
	expect(name, up, frame, upper);
	expect(name, up + 1, frame, lower);
	expect(name, up + 2, frame, tilt5);
}

/* weight 0 (fixed, replace and add): every bone's world frame is the base's,
 * bit for bit, while the layers play and after. */
static void weight_zero_is_the_base_exactly(void **state)
{
	(void)state;
	const double frames[] = {0, 5, 9, 20};
	size_t plain = fixture_first_bone(m, "plain"),
	       zero = fixture_first_bone(m, "zero");
	for (size_t f = 0; f < 4; f++) {
		pose_frame(p, frames[f]);
		assert_memory_equal(&p->world[plain], &p->world[zero],
				    BONES * sizeof(affine));
	}
	/* a keyed weight at its 0: frame 0 of faded */
	size_t faded = fixture_first_bone(m, "faded");
	pose_frame(p, 0);
	assert_memory_equal(&p->world[plain], &p->world[faded], BONES * sizeof(affine));
}

/* replace at weight 1: the roles raise lists take its motion exactly (as
 * the character that plays raise as its script); those it does not list keep
 * M; after the layer's span (10 frames) everything is M. */
static void replace_at_weight_one_is_the_layer_exactly(void **state)
{
	(void)state;
	for (double f = 0; f < 10; f += 2.5) {
		expect_same_motion("full", "raised", L_UP, f);
		expect_same_motion("full", "raised", L_LOW, f);
		expect_same_motion("full", "plain", ROOT, f);
		expect_same_motion("full", "plain", L_TIP, f);
		expect_same_motion("full", "plain", R_UP, f);
		expect_same_motion("full", "plain", TOP, f);
	}
	const double l_low_5[9] = {0, 15, 0, 0, 0.05, 0, 1.5, 1.5, 1.5};
	expect("full", L_LOW, 5, l_low_5);
	for (int b = 0; b < BONES; b++)
		expect_same_motion("full", "plain", b, 10);
}

/* keyed weight 0 at 0 to 1 at 10, linear: frame 5 w = 1/2, channel by
 * channel. l_up: tilt (-20 + 20) / 2 = 0, swivel 30 / 2 = 15; l_low: tilt
 * (5 + 15) / 2 = 10, ty 0.05 / 2 = 0.025, scale (1 + 1.5) / 2 = 1.25. */
static void replace_by_a_keyed_weight(void **state)
{
	(void)state;
	expect_arm("faded", L_UP, 5, (const double[9]){0, 0, 15, 0, 0, 0, 1, 1, 1},
		   (const double[9]){0, 10, 0, 0, 0.025, 0, 1.25, 1.25, 1.25});
}

static void expect_rotation(const char *name, int index, double frame, affine want)
{
	motion mo = motion_of(name, index, frame);
	affine got = quat_to_affine(motion_rotation(&mo));
	for (int r = 0; r < 3; r++)
		for (int c = 0; c < 3; c++)
			assert_near(got.m[r][c], want.m[r][c], TOL);
}

/* add of a pure swivel adds its angle: 30 + 20 = 50; at weight 1/2, 30 + 10;
 * two such layers, 30 + 20 + 20. */
static void add_of_a_pure_swivel_adds_its_angle(void **state)
{
	(void)state;
	expect_rotation("swivelled", L_UP, 3, affine_roll_tilt_swivel(0, 0, 50));
	expect_rotation("half_swivelled", L_UP, 3, affine_roll_tilt_swivel(0, 0, 40));
	expect_rotation("stacked", L_UP, 3, affine_roll_tilt_swivel(0, 0, 70));
	assert_true(motion_of("swivelled", L_UP, 3).slerped);
	/* past the layer's 10 frames: the base's swivel 30 */
	expect_rotation("swivelled", L_UP, 10, affine_roll_tilt_swivel(0, 0, 30));
}

/*
 * add at weight 1/2 of raise at frame 5: l_low M tilt 5, N tilt 15: the
 * rotation tilt 5 then tilt 7.5 = tilt 12.5; translate 0 + 0.5 0.05 = 0.025;
 * scale 1 (1 + 0.5 (1.5 - 1)) = 1.25. l_up: M (tilt -20, swivel 30) then
 * tilt 10.
 */
static void add_translates_scales_and_turns_after_m(void **state)
{
	(void)state;
	motion mo = motion_of("added", L_LOW, 5);
	assert_near(mo.ch[CH_TY], 0.025, TOL);
	assert_near(mo.ch[CH_TX], 0, TOL);
	for (int c = CH_SX; c <= CH_SZ; c++)
		assert_near(mo.ch[c], 1.25, TOL);
	expect_rotation("added", L_LOW, 5, affine_roll_tilt_swivel(0, 12.5, 0));
	expect_rotation("added", L_UP, 5,
			affine_then(affine_roll_tilt_swivel(0, -20, 30),
				    affine_roll_tilt_swivel(0, 10, 0)));
}

/* roles [l_low, top]: l_low and its descendant l_tip, and top, take
 * all_tilt's tilt 10 (top's roll 15 of M replaced by all_tilt's 0); l_up
 * above them, the root and the right arm keep M. */
static void mask_stops_at_its_roles_subtrees(void **state)
{
	(void)state;
	const double tilt10[9] = {0, 10, 0, 0, 0, 0, 1, 1, 1};
	expect("masked", L_LOW, 3, tilt10);
	expect("masked", L_TIP, 3, tilt10);
	expect("masked", TOP, 3, tilt10);
	expect("masked", L_UP, 3, l_up_base);
	expect("masked", ROOT, 3, tilt5);
	expect("masked", R_UP, 3, tilt5);
	expect("masked", R_LOW, 3, tilt5);
	expect("masked", R_TIP, 3, tilt5);
}

/*
 * start 5, ramp in 10 frames (l_up tilt 10 a frame of the layer's script):
 * it plays at frames 5..14 as its own frames 0..9; before and after, M. From
 * start -5, frames 0..4 are its frames 5..9.
 */
static void start_and_the_span(void **state)
{
	(void)state;
	const double at[] = {4, 5, 10, 14, 15};
	const double tilt[] = {-20, 0, 50, 90, -20};
	for (int i = 0; i < 5; i++) {
		motion mo = motion_of("started", L_UP, at[i]);
		assert_near(mo.ch[CH_TILT], tilt[i], TOL);
		assert_near(mo.ch[CH_SWIVEL], at[i] == 4 || at[i] == 15 ? 30 : 0, TOL);
	}
	assert_near(motion_of("early", L_UP, 0).ch[CH_TILT], 50, TOL);
	assert_near(motion_of("early", L_UP, 4).ch[CH_TILT], 90, TOL);
	assert_near(motion_of("early", L_UP, 5).ch[CH_TILT], -20, TOL);
}

/*
 * Mirrored, the mask names the roles that move: roles [r_up] with raise
 * mirrored gives r_up l_up's tilt 4f and r_low l_low's (tilt 3f, ty 0.01f,
 * scale 1 + 0.1f; tx, roll and swivel negated: 0); r_tip's partner is not
 * listed: M. The left arm keeps M. With roles [l_up] mirrored, the left arm
 * would take the right arm's values, which raise does not list: all M.
 */
static void mirrored_layer_roles(void **state)
{
	(void)state;
	expect_arm("mirrored", R_UP, 5, (const double[9]){0, 20, 0, 0, 0, 0, 1, 1, 1},
		   (const double[9]){0, 15, 0, 0, 0.05, 0, 1.5, 1.5, 1.5});
	expect("mirrored", L_UP, 5, l_up_base);
	for (int b = 0; b < BONES; b++)
		expect_same_motion("mirrored_wrong_side", "plain", b, 5);
}

static size_t bone_named(const character *c, const char *name)
{
	for (size_t i = 0; i < c->bone_count; i++)
		if (strcmp(c->bones[i].bone->name, name) == 0)
			return i;
	fail_msg("no bone %s", name);
	return 0;
}

/*
 * A layer over a substitute (host's bone gadget is the figure gadget) drives
 * the substitute's bones only: g_base swivels 90 (spin), the host's own body
 * and the replaced bone stay at rest. A layer over a figure without a class
 * names its roles (lone's bone pin plays peg): pin rolls half of nod's 90.
 */
static void layers_over_a_substitute_and_a_classless_figure(void **state)
{
	(void)state;
	const character *hosted = named("hosted");
	const double swivel90[9] = {0, 0, 90, 0, 0, 0, 1, 1, 1};
	const double rest[9] = {0, 0, 0, 0, 0, 0, 1, 1, 1};
	expect("hosted", (int)bone_named(hosted, "g_base"), 1, swivel90);
	expect("hosted", (int)bone_named(hosted, "g_top"), 1, rest);
	expect("hosted", (int)bone_named(hosted, "body"), 1, rest);
	expect("hosted", (int)bone_named(hosted, "gadget"), 1, rest);
	expect_rotation("loner", (int)bone_named(named("loner"), "pin"), 1,
			affine_roll_tilt_swivel(45, 0, 0));
}

/* The layers as loaded: modes, starts, masks; the choreography's frames. */
static void loaded_layers(void **state)
{
	(void)state;
	const layer_list *l = &named("masked")->layers;
	assert_int_equal(l->count, 1);
	assert_int_equal(l->items[0].mode, LAYER_REPLACE);
	const bool want[BONES] = {false, false, true, true, false, false, false, true};
	const character *c = named("masked");
	for (int b = 0; b < BONES; b++)
		assert_int_equal(layer_drives(&l->items[0], &c->bones[b], c->parts),
				 want[b]);
	assert_int_equal(named("swivelled")->layers.items[0].mode, LAYER_ADD);
	assert_near(named("early")->layers.items[0].start, -5, 0);
	assert_near(named("full")->layers.items[0].weight.keys[0].value.x, 1, 0);
	assert_false(named("faded")->layers.items[0].weight.spline);
	assert_int_equal(named("plain")->layers.count, 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(weight_zero_is_the_base_exactly),
		cmocka_unit_test(replace_at_weight_one_is_the_layer_exactly),
		cmocka_unit_test(replace_by_a_keyed_weight),
		cmocka_unit_test(add_of_a_pure_swivel_adds_its_angle),
		cmocka_unit_test(add_translates_scales_and_turns_after_m),
		cmocka_unit_test(mask_stops_at_its_roles_subtrees),
		cmocka_unit_test(start_and_the_span),
		cmocka_unit_test(mirrored_layer_roles),
		cmocka_unit_test(layers_over_a_substitute_and_a_classless_figure),
		cmocka_unit_test(loaded_layers),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
