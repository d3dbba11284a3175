/*
 * Pins and props in a loaded choreography (choreo(5) "A pin", "A prop").
 *
 * choreos/handover.yaml: Bobby's left forearm is pinned (weight 1 from frame
 * 16 to 26) to the point (0, 1.05, -0.15); the short man's right forearm
 * (weight 1 from frame 22 on) to Bobby's left hand's end plus (0.005, 0,
 * 0.05) until frame 26 and to (-0.2, 1, -0.25) from frame 42. There the
 * effector (B's end) must be at its target within 1e-9, and within the
 * scene text's rounding in --poses' text. The cup rides Bobby's left hand
 * from frame 0 and the short man's right hand from frame 24: its offset to
 * the bone it rides is the same at every frame of the ride.
 *
 * tests/unit/fixtures/pin_order.yaml: a target reads a character listed
 * later unpinned, one listed earlier pinned; the camera reads it pinned.
 *
 * tests/unit/fixtures/props.yaml: a keyed prop that rides a forearm, is let
 * go, rides a path frame and then an upper arm, and never jumps.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "../../generator/base/diag.h"
#include "../../generator/emit/povtext.h"
#include "../../generator/eval/pose.h"
#include "../../generator/eval/track.h"
#include "../../generator/load/choreo.h"
#include "fixture.h"
#include "near.h"
#include "scene_fixture.h"

static const double pi = 3.14159265358979323846;

static const bone *bone_at(const model *m, size_t world)
{
	for (size_t c = 0; c < m->character_count; c++) {
		if (world < m->characters[c].bone_count)
			return m->characters[c].bones[world].bone;
		world -= m->characters[c].bone_count;
	}
	return NULL;
}

static vec3 end_of(const pose *p, size_t world)
{
	return affine_apply(p->world[world], bone_at(p->model, world)->extent);
}

static double distance(vec3 a, vec3 b)
{
	return vec3_length(vec3_sub(a, b));
}

static size_t prop_index(const model *m, const char *name)
{
	for (size_t i = 0; i < m->prop_count; i++)
		if (strcmp(m->props[i].name, name) == 0)
			return i;
	fail_msg("no prop %s", name);
	return 0;
}

/* The prop's frame in the bone's: W(f) then the inverse bone frame at f. */
static affine offset_to(const pose *p, size_t which, const affine *bone_frame)
{
	affine inverse;
	assert_true(affine_invert(*bone_frame, &inverse));
	return affine_then(p->props[which], inverse);
}

static void assert_affine_near(affine a, affine b, double tol)
{
	for (int r = 0; r < 4; r++)
		for (int c = 0; c < 3; c++)
			assert_near(a.m[r][c], b.m[r][c], tol);
}

FIXTURE_GROUP("choreos/handover.yaml")

/* Where prop `which` is, its frame's fourth row. */
static void expect_prop_at(size_t which, double x, double y, double z)
{
	assert_near(p->props[which].m[3][0], x, 1e-12);
	assert_near(p->props[which].m[3][1], y, 1e-12);
	assert_near(p->props[which].m[3][2], z, 1e-12);
}

static void effectors_reach_their_targets(void **state)
{
	(void)state;
	size_t bobby_fore = fixture_bone(m, "bobby", "l_forearm");
	size_t bobby_hand = fixture_bone(m, "bobby", "l_hand");
	size_t short_fore = fixture_bone(m, "short", "r_forearm");
	for (int f = 16; f <= 26; f++) {
		pose_frame(p, f);
		assert_true(distance(end_of(p, bobby_fore), vec3_make(0, 1.05, -0.15)) <
			    1e-9);
	}
	for (int f = 22; f <= 47; f++) {
		pose_frame(p, f);
		vec3 target = vec3_add(end_of(p, bobby_hand), vec3_make(0.005, 0, 0.05));
		if (f >= 42)
			target = vec3_make(-0.2, 1, -0.25);
		if (f <= 26 || f >= 42)
			assert_true(distance(end_of(p, short_fore), target) < 1e-9);
	}
}

static void effectors_in_the_text(void **state)
{
	(void)state;
	povtext *w = povtext_new(m, NULL);
	textbuf b = {0};
	assert_non_null(w);
	for (int f = 16; f <= 26; f++) {
		pose_frame(p, f);
		assert_true(povtext_poses(w, &b, p, f));
		textbuf_add_char(&b, '\0');
		vec3 e = poses_line_end(b.data, " bobby/bobby/l_forearm ");
		assert_true(distance(e, vec3_make(0, 1.05, -0.15)) < 2e-6);
	}
	for (int f = 42; f <= 47; f++) {
		pose_frame(p, f);
		assert_true(povtext_poses(w, &b, p, f));
		textbuf_add_char(&b, '\0');
		vec3 e = poses_line_end(b.data, " short/short_man/r_forearm ");
		assert_true(distance(e, vec3_make(-0.2, 1, -0.25)) < 2e-6);
	}
	textbuf_free(&b);
	povtext_free(w);
}

static void targets_read_poses_as_they_stand(void **state)
{
	(void)state;
	pose_frame(p, 0);
	vec3 second = end_of(p, fixture_bone(m, "second", "fore"));
	assert_true(distance(second, vec3_make(0.8, 0.6, 0.2)) < 1e-9);
	assert_true(distance(end_of(p, fixture_bone(m, "first", "fore")),
			     vec3_make(0.2, 0.5, 0)) < 1e-9);
	assert_true(distance(end_of(p, fixture_bone(m, "third", "fore")),
			     vec3_make(0.5, 1, 0.2)) < 1e-9);
	assert_true(distance(p->camera.look_at, second) < 1e-12);
}

/*
 * interpolate: spline (choreo(5) "TIMING"). The box's at, x: keys 0, 1, 3 at frames 0,
 * 10, 20; tangents (1 - 0) / 10 = 0.1 at 0, (3 - 0) / 20 = 0.15 at 10; at
 * frame 5, s = 1/2, h = 10: 0.5 v0 + 0.125 h m0 + 0.5 v1 - 0.125 h m1 =
 * 0.125 + 0.5 - 0.1875 = 0.4375 (a line would give 0.5). The pin's weight
 * stays linear: 0.5 at frame 5.
 */
static void spline_keys(void **state)
{
	(void)state;
	const pin *pn = &m->characters[0].pins[0];
	assert_true(pn->target.spline);
	assert_false(pn->weight.spline);
	assert_near(track_at(&pn->weight, 5).x, 0.5, 1e-15);
	pose_frame(p, 5);
	assert_near(p->props[0].m[3][0], 0.4375, 1e-12);
	/* the pin reaches the curve's point at a key, where its weight is 1 */
	pose_frame(p, 10);
	assert_true(distance(end_of(p, fixture_bone(m, "arm", "fore")),
			     vec3_make(0.4, 0.6, 0.2)) < 1e-9);
}

/* Over frames [from, to) prop `which` keeps its frame `offset` in bone
 * `world` (an index of p->world). */
static void expect_riding(size_t which, size_t world, affine offset, int from, int to)
{
	for (int f = from; f < to; f++) {
		pose_frame(p, f);
		assert_affine_near(offset_to(p, which, &p->world[world]), offset, 1e-12);
	}
}

static void a_riding_prop_keeps_its_offset(void **state)
{
	(void)state;
	size_t cup = prop_index(m, "cup");
	size_t bobby_hand = fixture_bone(m, "bobby", "l_hand");
	size_t short_hand = fixture_bone(m, "short", "r_hand");
	pose_frame(p, 0);
	affine first = offset_to(p, cup, &p->world[bobby_hand]);
	/* at frame 0 the cup is where its own fields put it */
	expect_prop_at(cup, 0.35, 0.7, -0.19);
	expect_riding(cup, bobby_hand, first, 1, 24);
	/* handed over at 24: where Bobby's hand had it, then the short man's */
	pose_frame(p, 24);
	affine second = offset_to(p, cup, &p->world[short_hand]);
	affine carried = affine_then(first, p->world[bobby_hand]);
	assert_affine_near(p->props[cup], carried, 1e-12);
	expect_riding(cup, short_hand, second, 25, 48);
}

static void attach_let_go_and_ride_again(void **state)
{
	(void)state;
	size_t box_prop = prop_index(m, "box");
	size_t fore = fixture_bone(m, "arm", "fore");
	size_t upper = fixture_bone(m, "arm", "upper");
	/* keyed, frame 2: half way, at (1.5, 0.75, 0.6), scale (0.1, 0.15, 0.1),
	 * tilt 20 then roll 10: the x row is (0.1 cos 10, 0, -0.1 sin 10) */
	pose_frame(p, 2);
	expect_prop_at(box_prop, 1.5, 0.75, 0.6);
	assert_near(p->props[box_prop].m[0][0], 0.1 * cos(10 * pi / 180), 1e-12);
	assert_near(p->props[box_prop].m[0][2], -0.1 * sin(10 * pi / 180), 1e-12);
	/* frame 4 on: the last key's place, until the ride begins at 5 */
	pose_frame(p, 4);
	affine at4 = p->props[box_prop];
	pose_frame(p, 5);
	assert_affine_near(p->props[box_prop], at4, 1e-12);
	affine on_fore = offset_to(p, box_prop, &p->world[fore]);
	pose_frame(p, 9);
	assert_affine_near(offset_to(p, box_prop, &p->world[fore]), on_fore, 1e-12);
	/* let go at 10: where the forearm had it at 10, until 15 */
	pose_frame(p, 10);
	affine let_go = p->props[box_prop];
	assert_affine_near(offset_to(p, box_prop, &p->world[fore]), on_fore, 1e-12);
	for (int f = 11; f < 25; f++) {
		pose_frame(p, f);
		/* from 15 it rides other's path frame, which turns: not before */
		if (f < 15)
			assert_affine_near(p->props[box_prop], let_go, 0);
	}
	/* other's path frame turns by 90 / 40 a frame about y at the origin */
	pose_frame(p, 15);
	assert_affine_near(p->props[box_prop], let_go, 1e-12);
	pose_frame(p, 19);
	affine turned = affine_then(let_go, affine_rotate_y(4 * 90.0 / 40));
	assert_affine_near(p->props[box_prop], turned, 1e-12);
	/* from 25 on the upper arm, without a jump */
	pose_frame(p, 25);
	affine on_upper = offset_to(p, box_prop, &p->world[upper]);
	assert_affine_near(p->props[box_prop],
			   affine_then(let_go, affine_rotate_y(10 * 90.0 / 40)), 1e-12);
	pose_frame(p, 40);
	assert_affine_near(offset_to(p, box_prop, &p->world[upper]), on_upper, 1e-12);
	/* a prop that never rides */
	size_t plate = prop_index(m, "plate");
	assert_near(p->props[plate].m[1][1], 0.01, 0);
	assert_near(p->props[plate].m[3][1], 0.01, 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(effectors_reach_their_targets, setup,
						teardown),
		cmocka_unit_test_setup_teardown(effectors_in_the_text, setup, teardown),
		fixture_test(targets_read_poses_as_they_stand,
			     "tests/unit/fixtures/pin_order.yaml"),
		fixture_test(spline_keys, "tests/unit/fixtures/pin_spline.yaml"),
		cmocka_unit_test_setup_teardown(a_riding_prop_keeps_its_offset, setup,
						teardown),
		fixture_test(attach_let_go_and_ride_again,
			     "tests/unit/fixtures/props.yaml"),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
