/*
 * loading (choreo(5) "FIGURE FILES", "SUBSTITUTION") through choreo_load(): role mapping
 * with `as:`, a classless figure as its own class, a class mismatch, substitution (on,
 * off per character, off for the run), a substitution cycle, and the worked
 * example of choreos/arm.yaml posed with eval/pose.h.
 *
 * Fixtures: tests/unit/fixtures/ (see its README). The tests run from the
 * repository root; choreo's own include files come from shapes/.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "near.h"

#include "../../generator/base/diag.h"
#include "../../generator/eval/pose.h"
#include "../../generator/load/choreo.h"
#include "../../generator/model.h"

#include "fixture.h"

#define FIX "tests/unit/fixtures/"
#define TOL 1e-12

static model *load(const char *path, bool no_substitute, diag_list *d)
{
	load_options o = {.shapes_folder = FIXTURE_SHAPES,
			  .no_substitute = no_substitute};
	return choreo_load(path, &o, d);
}

/* Loads a fixture that must load; prints the diagnostics if it does not. */
static model *load_ok(const char *path, bool no_substitute)
{
	load_options o = {.shapes_folder = FIXTURE_SHAPES,
			  .no_substitute = no_substitute};
	return fixture_model(path, &o);
}

/* Loads a fixture that must fail; returns everything diag_print wrote. */
static char *load_fails(const char *path)
{
	diag_list *d = diag_new();
	assert_non_null(d);
	model *m = load(path, false, d);
	assert_null(m);
	assert_true(diag_count(d) > 0);
	FILE *f = tmpfile();
	assert_non_null(f);
	diag_print(d, f);
	long n = ftell(f);
	rewind(f);
	char *text = test_malloc((size_t)n + 1);
	assert_int_equal(fread(text, 1, (size_t)n, f), (size_t)n);
	text[n] = '\0';
	fclose(f);
	diag_free(d);
	return text;
}

static void assert_contains(const char *text, const char *part)
{
	if (!strstr(text, part))
		fail_msg("\"%s\" does not contain \"%s\"", text, part);
}

/* Index of the character's first bone in pose->world. */
static size_t world_offset(const model *m, const character *c)
{
	size_t offset = 0;
	for (size_t i = 0; i < m->character_count && &m->characters[i] != c; i++)
		offset += m->characters[i].bone_count;
	return offset;
}

static void assert_bones(const character *c, const char *const *names, size_t n)
{
	assert_int_equal(c->bone_count, n);
	for (size_t i = 0; i < n; i++)
		assert_string_equal(c->bones[i].bone->name, names[i]);
}

/* World position of a point given in bone i's own frame. */
static vec3 world_point(const pose *p, const character *c, size_t i, vec3 at)
{
	return affine_apply(p->world[world_offset(p->model, c) + i], at);
}

static vec3 bone_end(const pose *p, const character *c, size_t i)
{
	return world_point(p, c, i, c->bones[i].bone->extent);
}

static vec3 bone_pivot(const pose *p, const character *c, size_t i)
{
	return world_point(p, c, i, vec3_make(0, 0, 0));
}

/* ---- classes and roles ---- */

/* stick (class trio) names its bones apart from the roles, in its own order. */
static void role_mapping_with_as(void **state)
{
	(void)state;
	model *m = load_ok(FIX "roles.yaml", false);
	const character *s = fixture_character(m, "s");
	const figure *f = s->parts[0].figure;
	assert_string_equal(f->name, "stick");
	assert_string_equal(f->klass->name, "trio");
	assert_int_equal(f->klass->role_count, 4);
	const char *const roles[] = {"base", "mid", "tip", "side"};
	const int parents[] = {-1, 0, 1, 0};
	for (int i = 0; i < 4; i++) {
		assert_string_equal(f->klass->roles[i], roles[i]);
		assert_int_equal(f->klass->role_parent[i], parents[i]);
	}
	const char *const bones[] = {"root", "side", "middle", "end"};
	const char *const played[] = {"base", "side", "mid", "tip"};
	assert_bones(s, bones, 4);
	for (int i = 0; i < 4; i++)
		assert_string_equal(f->klass->roles[s->bones[i].bone->role], played[i]);
	assert_int_equal(s->drawn_count, 4);

	/* wave swivels role tip by 90: bone end, pivot <0,2,0>, points to -x */
	pose *p = fixture_pose(m);
	pose_frame(p, 0);
	vec3 end_pivot = bone_pivot(p, s, 3);
	vec3 end_end = bone_end(p, s, 3);
	vec3 side_end = bone_end(p, s, 1);
	vec3 middle_end = bone_end(p, s, 2);
	assert_vec_near(end_pivot, 0, 2, 0, TOL);
	assert_vec_near(end_end, -0.5, 2, 0, TOL);
	assert_vec_near(side_end, 0.5, 0.5, 0, TOL);
	assert_vec_near(middle_end, 0, 2, 0, TOL);
	/* natural timing: the script is wave's length, 10 frames */
	assert_int_equal(s->parts[0].script.count, 1);
	assert_near(s->parts[0].script.total, 10, TOL);
	assert_int_equal(m->frames, 10); /* no frames: key: the longest script */
	fixture_free(m, p);
}

/* lone has no class: its class is named lone, its roles its bones (or as:). */
static void classless_figure_is_its_own_class(void **state)
{
	(void)state;
	model *m = load_ok(FIX "roles.yaml", false);
	const character *l = fixture_character(m, "l");
	const figure *f = l->parts[0].figure;
	assert_string_equal(f->name, "lone");
	assert_non_null(f->klass);
	assert_string_equal(f->klass->name, "lone");
	assert_int_equal(f->klass->role_count, 4);
	const char *const roles[] = {"torso", "arm", "hand", "peg"};
	const int parents[] = {-1, 0, 1, 0};
	for (int i = 0; i < 4; i++) {
		assert_string_equal(f->klass->roles[i], roles[i]);
		assert_int_equal(f->klass->role_parent[i], parents[i]);
		assert_int_equal(l->bones[i].bone->role, i);
	}
	const char *const bones[] = {"torso", "arm", "hand", "pin"};
	assert_bones(l, bones, 4);
	/* nod rolls role peg (bone pin) by 90: <0.1,0,0> turns to <0,0,-0.1>;
	 * pin's pivot is torso's end <0,0.5,0>; the path puts it at x = 1 */
	pose *p = fixture_pose(m);
	pose_frame(p, 1);
	vec3 pin_end = bone_end(p, l, 3);
	vec3 hand_end = bone_end(p, l, 2);
	assert_vec_near(pin_end, 1, 0.5, -0.1, TOL);
	assert_vec_near(hand_end, 1, 0.1, 0, TOL);
	fixture_free(m, p);
}

/* choreo(5) "FIGURE FILES": the error names the first offending bone and both parents. */
static void class_mismatch_names_the_bone(void **state)
{
	(void)state;
	char *text = load_fails(FIX "mismatch.yaml");
	/* the `name: end` of bad_stick.yaml, line 12, column 13 */
	assert_contains(text, FIX "library/figures/bad_stick.yaml:12:13: error: ");
	assert_contains(text, "'end'");
	assert_contains(text, "'root'");
	assert_contains(text, "'mid'");
	test_free(text);
}

/* ---- substitution ---- */

static void substitute_joins_where_the_bone_stands(void **state)
{
	(void)state;
	model *m = load_ok(FIX "subst.yaml", false);
	const character *h = fixture_character(m, "h");
	const char *const names[] = {"body", "gadget", "g_base", "g_top", "leg"};
	const int parents[] = {-1, 0, 1, 2, 0};
	const int parts[] = {0, 0, 1, 1, 0};
	const bool drawn[] = {true, false, true, true, true};
	assert_bones(h, names, 5); /* antenna, gadget's own child, is left out */
	for (int i = 0; i < 5; i++) {
		assert_int_equal(h->bones[i].parent, parents[i]);
		assert_int_equal(h->bones[i].part, parts[i]);
		assert_int_equal(h->bones[i].drawn, drawn[i]);
	}
	assert_int_equal(h->drawn_count, 4);
	assert_int_equal(h->part_count, 2);
	assert_string_equal(h->parts[0].figure->name, "host");
	assert_string_equal(h->parts[1].figure->name, "gadget");
	assert_int_equal(h->substitution_count, 1);
	assert_string_equal(h->substitutions[0].bone, "gadget");
	assert_string_equal(h->substitutions[0].figure, "gadget");
	assert_string_equal(h->substitutions[0].parent_figure, "host");
	/* both characters counted: h 5 bones (4 drawn), plain 4 (4 drawn) */
	assert_int_equal(m->bone_count, 9);
	assert_int_equal(m->drawn_count, 8);
	model_free(m);
}

/*
 * Frame 0: host's bend tilts bone gadget by 90 (its pivot <0,1,0>, body's
 * end); gadget's spin swivels g_base by 90 in gadget's frame. g_base's extent
 * <0,0.3,0> swivels to <-0.3,0,0>, which the tilt keeps: end <-0.3,1,0>.
 */
static void substitute_runs_its_own_script(void **state)
{
	(void)state;
	model *m = load_ok(FIX "subst.yaml", false);
	const character *h = fixture_character(m, "h");
	pose *p = fixture_pose(m);
	pose_frame(p, 0);
	vec3 gadget_end = bone_end(p, h, 1);
	vec3 base_pivot = bone_pivot(p, h, 2);
	vec3 base_end = bone_end(p, h, 2);
	vec3 top_end = bone_end(p, h, 3);
	vec3 leg_end = bone_end(p, h, 4);
	assert_vec_near(gadget_end, 0, 1, 0.5, TOL);
	assert_vec_near(base_pivot, 0, 1, 0, TOL);
	assert_vec_near(base_end, -0.3, 1, 0, TOL);
	assert_vec_near(top_end, -0.5, 1, 0, TOL);
	assert_vec_near(leg_end, 0, -1, 0, TOL);
	/* the drawn shapes skip the replaced bone: shapes[1] is g_base's */
	vec3 shape_top = affine_apply(p->shapes[1], vec3_make(0, 1, 0));
	vec3 shape_base = affine_apply(p->shapes[1], vec3_make(0, 0, 0));
	assert_vec_near(shape_top, -0.3, 1, 0, TOL);
	assert_vec_near(shape_base, 0, 1, 0, TOL);
	fixture_free(m, p);
}

/*
 * A radius [0.2, 0.05] scales shape space by <0.2, |extent|, 0.05> (choreo(5) "A bone"):
 * with the extent along +y the shape's x and z stay the bone's, and heading
 * 90 turns the bone's x to world -z and its z to world +x.
 */
static void radius_pair_scales_x_and_z(void **state)
{
	(void)state;
	model *m = load_ok(FIX "plate.yaml", false);
	pose *p = fixture_pose(m);
	pose_frame(p, 0);
	const affine *s = &p->shapes[0];
	vec3 pivot = affine_apply(*s, vec3_make(0, 0, 0));
	assert_vec_near(pivot, 1, 1, 2, TOL);
	assert_vec_near(vec3_sub(affine_apply(*s, vec3_make(1, 0, 0)), pivot), 0, 0, -0.2,
			TOL);
	assert_vec_near(vec3_sub(affine_apply(*s, vec3_make(0, 1, 0)), pivot), 0, 0.5, 0,
			TOL);
	assert_vec_near(vec3_sub(affine_apply(*s, vec3_make(0, 0, 1)), pivot), 0.05, 0, 0,
			TOL);
	fixture_free(m, p);
}

static void substitute_false_keeps_the_bone(void **state)
{
	(void)state;
	model *m = load_ok(FIX "subst.yaml", false);
	const character *c = fixture_character(m, "plain");
	const char *const names[] = {"body", "gadget", "antenna", "leg"};
	assert_bones(c, names, 4);
	assert_int_equal(c->part_count, 1);
	assert_int_equal(c->substitution_count, 0);
	assert_int_equal(c->drawn_count, 4);
	for (int i = 0; i < 4; i++)
		assert_true(c->bones[i].drawn);
	/* antenna hangs from gadget's end: <0,0.7,0> in gadget's frame, tilted */
	pose *p = fixture_pose(m);
	pose_frame(p, 0);
	vec3 antenna_end = bone_end(p, c, 2);
	assert_vec_near(antenna_end, 0, 1, 0.7, TOL);
	fixture_free(m, p);
}

/* substitute: false leaves the would-be substitute's script unused. */
static void substitute_false_ignores_the_substitute_script(void **state)
{
	(void)state;
	model *m = load_ok(FIX "nosub_script.yaml", false);
	const character *c = fixture_character(m, "plain");
	const char *const names[] = {"body", "gadget", "antenna", "leg"};
	assert_bones(c, names, 4);
	assert_int_equal(c->part_count, 1);
	assert_int_equal(c->parts[0].script.count, 0);
	model_free(m);
}

/* Two and three levels deep: substitutes of substitutes join with
 * substitution on, and their scripts are left unused with substitution off
 * (each script name searched for on its own: deep_leaf lies inside deep_mid,
 * which the search for deep_tip went through first). */
static void substitute_false_ignores_a_deeper_substitute_script(void **state)
{
	(void)state;
	model *m = load_ok(FIX "nosub_deep.yaml", false);
	const character *a = fixture_character(m, "a");
	const char *const joined[] = {"trunk",	"deep_mid",  "m_base", "deep_tip",
				      "t_base", "deep_leaf", "l_base"};
	assert_bones(a, joined, 7);
	assert_int_equal(a->part_count, 4);
	assert_int_equal(a->substitution_count, 3);
	assert_int_equal(a->parts[2].script.count, 1);
	const character *b = fixture_character(m, "b");
	const char *const plain[] = {"trunk", "deep_mid"};
	assert_bones(b, plain, 2);
	assert_int_equal(b->part_count, 1);
	assert_int_equal(b->parts[0].script.count, 0);
	model_free(m);
}

/* A figure that substitution would not have added is still an error. */
static void substitute_false_then_no_such_figure(void **state)
{
	(void)state;
	char *text = load_fails(FIX "nosub_stranger.yaml");
	assert_contains(text, FIX "nosub_stranger.yaml:11:7: error: ");
	assert_contains(text, "'stick'");
	test_free(text);
}

/* load_options.no_substitute turns substitution off for the whole run. */
static void no_substitute_option(void **state)
{
	(void)state;
	model *m = load_ok(FIX "subst_plain.yaml", false);
	const character *h = fixture_character(m, "h");
	const char *const joined[] = {"body", "gadget", "g_base", "g_top", "leg"};
	assert_bones(h, joined, 5);
	assert_int_equal(h->substitution_count, 1);
	/* gadget has no script: at rest, hanging from the tilted gadget bone */
	pose *p = fixture_pose(m);
	pose_frame(p, 0);
	vec3 base_end = bone_end(p, h, 2);
	assert_vec_near(base_end, 0, 1, 0.3, TOL);
	fixture_free(m, p);

	m = load_ok(FIX "subst_plain.yaml", true);
	h = fixture_character(m, "h");
	const char *const plain[] = {"body", "gadget", "antenna", "leg"};
	assert_bones(h, plain, 4);
	assert_int_equal(h->substitution_count, 0);
	assert_int_equal(h->part_count, 1);
	assert_int_equal(h->drawn_count, 4);
	assert_int_equal(m->drawn_count, 4);
	model_free(m);
}

static void substitution_cycle_is_reported(void **state)
{
	(void)state;
	char *text = load_fails(FIX "cycle.yaml");
	assert_contains(text, "cycle");
	assert_contains(text, "loop_a");
	assert_contains(text, "loop_b");
	/* at the bone of loop_b.yaml that closes it, `name: loop_a`, 6:13 */
	assert_contains(text, FIX "library/figures/loop_b.yaml:6:13: error: ");
	test_free(text);
}

/* ---- the bone frame ---- */

/*
 * shift (reference 0.5) on stick (patriarch length 1): k = 2, so the root's
 * translate <0.1,0,-0.05> moves it by <0.2,0,-0.1>; its scale 2 comes first
 * and carries its children's positions with it.
 */
static void translate_scaled_by_reference_after_scale(void **state)
{
	(void)state;
	model *m = load_ok(FIX "scaled.yaml", false);
	const character *s = fixture_character(m, "s");
	assert_near(s->parts[0].script.k[0], 2, TOL);
	/* natural length: the longest script, 4 frames */
	assert_int_equal(m->frames, 4);
	pose *p = fixture_pose(m);
	pose_frame(p, 1);
	vec3 root_pivot = bone_pivot(p, s, 0);
	vec3 root_end = bone_end(p, s, 0);
	vec3 side_pivot = bone_pivot(p, s, 1);
	vec3 middle_end = bone_end(p, s, 2);
	assert_vec_near(root_pivot, 0.2, 0, -0.1, TOL);
	assert_vec_near(root_end, 0.2, 2, -0.1, TOL);
	assert_vec_near(side_pivot, 0.6, 1, -0.1, TOL);
	assert_vec_near(middle_end, 0.2, 4, -0.1, TOL);
	fixture_free(m, p);
}

/* rotate ACTION, then rotate REST: tilt 90 takes <0,1,0> to <0,0,1>, which
 * the rest swivel keeps; at rest the swivel alone points it to -x. */
static void action_rotation_before_rest(void **state)
{
	(void)state;
	model *m = load_ok(FIX "scaled.yaml", false);
	const character *r = fixture_character(m, "r");
	const character *still = fixture_character(m, "still");
	pose *p = fixture_pose(m);
	pose_frame(p, 0);
	vec3 moved = bone_end(p, r, 0);
	vec3 rest = bone_end(p, still, 0);
	assert_vec_near(moved, 0, 0, 1, TOL);
	assert_vec_near(rest, -1, 0, 0, TOL);
	fixture_free(m, p);
}

/* ---- the worked example of choreos/arm.yaml ---- */

static void worked_example_settings(void **state)
{
	(void)state;
	model *m = load_ok("choreos/arm.yaml", false);
	assert_string_equal(m->name, "arm");
	assert_string_equal(m->basename, "arm");
	assert_near(m->fps, 24, 0);
	assert_int_equal(m->frames, 24);
	assert_int_equal(m->width, 320);
	assert_int_equal(m->height, 240);
	assert_int_equal(m->light_count, 2);
	assert_int_equal(m->character_count, 1);
	const character *c = &m->characters[0];
	const char *const names[] = {"upper", "fore"};
	assert_bones(c, names, 2);
	assert_int_equal(c->bones[1].parent, 0);
	assert_int_equal(c->parts[0].script.count, 1);
	assert_near(c->parts[0].script.frames[0], 20, 0);
	assert_near(c->parts[0].script.actions[0]->length, 10, 0);
	model_free(m);
}

static void worked_example_frame_5(void **state)
{
	(void)state;
	model *m = load_ok("choreos/arm.yaml", false);
	const character *c = &m->characters[0];
	pose *p = fixture_pose(m);
	pose_frame(p, 5);
	vec3 upper_pivot = bone_pivot(p, c, 0);
	vec3 upper_end = bone_end(p, c, 0);
	vec3 fore_pivot = bone_pivot(p, c, 1);
	vec3 fore_end = bone_end(p, c, 1);
	assert_vec_near(upper_pivot, 2, 1, 0, 1e-5);
	assert_vec_near(upper_end, 1.80866, 0.53806, 0, 1e-5);
	assert_vec_near(fore_pivot, 1.80866, 0.53806, 0, 1e-5);
	assert_vec_near(fore_end, 1.57038, 0.21678, 0, 1e-5);
	fixture_free(m, p);
}

static void worked_example_frame_20_and_after(void **state)
{
	(void)state;
	model *m = load_ok("choreos/arm.yaml", false);
	const character *c = &m->characters[0];
	pose *p = fixture_pose(m);
	const double frames[] = {20, 23, 21};
	for (int i = 0; i < 3; i++) {
		pose_frame(p, frames[i]);
		vec3 upper_end = bone_end(p, c, 0);
		vec3 fore_end = bone_end(p, c, 1);
		assert_vec_near(upper_end, 1.5, 1, 0, 1e-5);
		assert_vec_near(fore_end, 1.5, 1.4, 0, 1e-5);
	}
	/* the shape of upper: the unit segment onto pivot..end, radius 0.06 */
	vec3 o = affine_apply(p->shapes[0], vec3_make(0, 0, 0));
	vec3 y = affine_apply(p->shapes[0], vec3_make(0, 1, 0));
	vec3 x = vec3_sub(affine_apply(p->shapes[0], vec3_make(1, 0, 0)), o);
	vec3 z = vec3_sub(affine_apply(p->shapes[0], vec3_make(0, 0, 1)), o);
	assert_vec_near(o, 2, 1, 0, 1e-9);
	assert_vec_near(y, 1.5, 1, 0, 1e-9);
	assert_near(vec3_length(x), 0.06, 1e-12);
	assert_near(vec3_length(z), 0.06, 1e-12);
	assert_near(vec3_dot(x, vec3_sub(y, o)), 0, 1e-12);
	assert_near(vec3_dot(z, vec3_sub(y, o)), 0, 1e-12);
	/* frames in any order: 5 again after 20 gives frame 5's pose */
	pose_frame(p, 5);
	vec3 fore_end = bone_end(p, c, 1);
	assert_vec_near(fore_end, 1.57038, 0.21678, 0, 1e-5);
	fixture_free(m, p);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(role_mapping_with_as),
		cmocka_unit_test(classless_figure_is_its_own_class),
		cmocka_unit_test(class_mismatch_names_the_bone),
		cmocka_unit_test(substitute_joins_where_the_bone_stands),
		cmocka_unit_test(substitute_runs_its_own_script),
		cmocka_unit_test(radius_pair_scales_x_and_z),
		cmocka_unit_test(substitute_false_keeps_the_bone),
		cmocka_unit_test(substitute_false_ignores_the_substitute_script),
		cmocka_unit_test(substitute_false_then_no_such_figure),
		cmocka_unit_test(substitute_false_ignores_a_deeper_substitute_script),
		cmocka_unit_test(no_substitute_option),
		cmocka_unit_test(substitution_cycle_is_reported),
		cmocka_unit_test(translate_scaled_by_reference_after_scale),
		cmocka_unit_test(action_rotation_before_rest),
		cmocka_unit_test(worked_example_settings),
		cmocka_unit_test(worked_example_frame_5),
		cmocka_unit_test(worked_example_frame_20_and_after),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
