/*
 * The bench vignette, choreos/bench.yaml (choreo(5) "A pin", "A prop"), checked pin by
 * pin from the model, so that a pin added to it is checked too.
 *
 * At every frame where a pin's weight is 1: a two-bone pin's effector (the
 * end of its bone B) is at its target within 1e-9 in memory and within the
 * scene text's rounding (2e-6: two numbers of 6 decimals a coordinate) in
 * the --poses text; an aim pin's axis (its `aim` through the bone's world
 * frame) points at its target within 1e-9 radians. A target is read as the
 * pin reads it (a tracked point of choreo(5) "A tracking target", from the poses as they
 * stand): the bench's targets track bones that no later pin moves, so the final
 * poses give them. The newspaper keeps its offset to Bobby's right hand
 * exactly (1e-12) from the frame it is attached to the end, and lies where
 * its own fields put it before.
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

#define BENCH "choreos/bench.yaml"

static vec3 target_of(const pose *p, const pin *pn, double frame)
{
	tracked_world posed = {p->model, p->world, p->positions};
	return track_points_at(&pn->target, frame, tracked_point, &posed);
}

static vec3 end_of(const pose *p, const character *ch, size_t world, size_t index)
{
	return affine_apply(p->world[world + index], ch->bones[index].bone->extent);
}

static vec3 unit(vec3 v)
{
	return vec3_scale(v, 1 / vec3_length(v));
}

static affine offset_to(const pose *p, size_t which, affine bone_frame)
{
	affine inverse;
	assert_true(affine_invert(bone_frame, &inverse));
	return affine_then(p->props[which], inverse);
}

FIXTURE_GROUP(BENCH)

static void pins_at_weight_one_reach_their_targets(void **state)
{
	(void)state;
	povtext *w = povtext_new(m, NULL);
	assert_non_null(w);
	textbuf b = {0};
	size_t two_bone = 0, aims = 0;
	for (long f = 0; f < m->frames; f++) {
		pose_frame(p, (double)f);
		b.length = 0;
		assert_true(povtext_poses(w, &b, p, f));
		textbuf_add_char(&b, '\0');
		for (size_t c = 0; c < m->character_count; c++) {
			const character *ch = &m->characters[c];
			size_t world = fixture_first_bone(m, ch->name);
			for (size_t i = 0; i < ch->pin_count; i++) {
				const pin *pn = &ch->pins[i];
				if (track_at(&pn->weight, (double)f).x != 1)
					continue;
				vec3 target = target_of(p, pn, (double)f);
				if (pn->aims) {
					vec3 pivot = affine_apply(
						p->world[world + pn->bone],
						vec3_make(0, 0, 0));
					vec3 axis = vec3_sub(
						affine_apply(p->world[world + pn->bone],
							     pn->aim),
						pivot);
					vec3 to = unit(vec3_sub(target, pivot));
					double off = vec3_length(
						vec3_sub(unit(axis), to));
					if (off >= 1e-9)
						fail_msg("frame %ld: %s's aim pin %zu is "
							 "off by %g",
							 f, ch->name, i, off);
					aims++;
					continue;
				}
				double off = vec3_length(
					vec3_sub(end_of(p, ch, world, pn->bone), target));
				if (off >= 1e-9)
					fail_msg("frame %ld: %s's pin %zu is %g from its "
						 "target",
						 f, ch->name, i, off);
				char path[160];
				snprintf(path, sizeof(path), " %s/%s/%s ", ch->name,
					 ch->parts[ch->bones[pn->bone].part].figure->name,
					 ch->bones[pn->bone].bone->name);
				off = vec3_length(
					vec3_sub(poses_line_end(b.data, path), target));
				if (off >= 2e-6)
					fail_msg("frame %ld: %s in the text is %g from "
						 "its target",
						 f, path, off);
				two_bone++;
			}
		}
	}
	/* the feet from frame 60 on, the left hand from 76, the right hand at its
	 * knee from 76 to 80 and at the paper from 90, the head from 92 */
	assert_int_equal(two_bone, 2 * 72 + 56 + 5 + 42);
	assert_int_equal(aims, 40);
	textbuf_free(&b);
	povtext_free(w);
}

static void the_paper_keeps_its_offset_to_the_hand(void **state)
{
	(void)state;
	assert_int_equal(m->prop_count, 1);
	const prop *paper = &m->props[0];
	assert_int_equal(paper->attach_count, 1);
	double from = paper->attach[0].frame;
	size_t hand = fixture_bone(m, "bobby", "r_hand");
	for (long f = 0; f < (long)from; f++) {
		pose_frame(p, (double)f);
		assert_near(p->props[0].m[3][0], -1.72, 1e-12);
		assert_near(p->props[0].m[3][1], 0.45, 1e-12);
		assert_near(p->props[0].m[3][2], 3.9, 1e-12);
	}
	pose_frame(p, from);
	affine held = offset_to(p, 0, p->world[hand]);
	for (long f = (long)from + 1; f < m->frames; f++) {
		pose_frame(p, (double)f);
		affine now = offset_to(p, 0, p->world[hand]);
		for (int r = 0; r < 4; r++)
			for (int k = 0; k < 3; k++)
				assert_near(now.m[r][k], held.m[r][k], 1e-12);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(pins_at_weight_one_reach_their_targets,
						setup, teardown),
		cmocka_unit_test_setup_teardown(the_paper_keeps_its_offset_to_the_hand,
						setup, teardown),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
