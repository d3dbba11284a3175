/*
 * choreo diff's two halves: povread (choreo's scene text read back, with the
 * position of every mistake) and povcompare (what moved, by how much). The
 * distances were worked out by hand from the four shape-space points of
 * choreo(1) "CHOREO DIFF":
 *
 *  - a translation by <0.3, 0.4, 0> moves all four by 0.5;
 *  - a roll of 90 degrees alone (rotate y) keeps the pivot <0,0,0> and the
 *    end <0,1,0>, and carries <1,0,0> to <0,0,-1>: sqrt 2;
 *  - scaling the radius from 0.05 to 0.06 moves the side axes by 0.01;
 *  - the camera's angle from 50 to 52.5 degrees is a change of 2.5, beside
 *    a look_at moved by 0.1.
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
#include "../../generator/base/numfmt.h"
#include "../../generator/diff/povcompare.h"
#include "../../generator/diff/povread.h"
#include "near.h"

static const char scene_text[] =
	"// choreo 0.1.0\n"
	"// choreography arm\n"
	"// frame 5\n"
	"#version 3.7;\n"
	"global_settings { assumed_gamma 1.0 }\n"
	"#include \"choreo_shapes.inc\"\n"
	"background { color rgb <0, 0, 0> }\n"
	"camera { perspective location <2, 1, -3> sky <0, 1, 0> right "
	"x*image_width/image_height angle 50 look_at <2, 0.8, 0> }\n"
	"light_source { <-4, 6, -5> color rgb <1, 1, 1> }\n"
	"light_source { <1.5, -2.25, 0> color rgb <0.5, 0.25, 0.125> }\n"
	"// bone arm/arm/upper\n"
	"object { Limb matrix <0.05, 0, 0, 0, 1, 0, 0, 0, 0.05, 2, 1, 0> texture { "
	"pigment { color rgb <0.8, 0.8, 0.8> } finish { diffuse 0.6 specular 0 } } }\n"
	"// bone arm/arm/fore\n"
	"object { Limb matrix <-0.011705, 0.048611, 0, -0.388888, -0.093639, 0, 0, 0, "
	"0.05, 1.80866, 0.53806, 0> texture { T_Skin } }\n";

typedef struct {
	diag_list *d;
	pov_scene *s;
} fixture;

static int setup(void **state)
{
	fixture *f = calloc(1, sizeof(*f));
	if (!f || !(f->d = diag_new()))
		return -1;
	*state = f;
	return 0;
}

static int teardown(void **state)
{
	fixture *f = *state;
	pov_scene_free(f->s);
	diag_free(f->d);
	free(f);
	return 0;
}

/* The one line the reader reported, for comparing. */
static const char *message(fixture *f, char *buf, size_t n)
{
	FILE *mem = fmemopen(buf, n, "w");
	assert_non_null(mem);
	diag_print(f->d, mem);
	fclose(mem);
	return buf;
}

static void read_ok(fixture *f, const char *text)
{
	f->s = pov_scene_read("t.pov", text, strlen(text), f->d);
	if (!f->s) {
		char buf[512];
		fail_msg("unexpected: %s", message(f, buf, sizeof(buf)));
	}
}

static void reads_camera_lights_and_bones(void **state)
{
	fixture *f = *state;
	read_ok(f, scene_text);
	const pov_scene *s = f->s;
	assert_true(s->has_camera);
	assert_false(s->camera.orthographic);
	assert_vec_near(s->camera.location, 2, 1, -3, 0);
	assert_vec_near(s->camera.sky, 0, 1, 0, 0);
	assert_vec_near(s->camera.look_at, 2, 0.8, 0, 0);
	assert_near(s->camera.angle, 50, 0);
	assert_int_equal(s->light_count, 2);
	assert_vec_near(s->lights[1].location, 1.5, -2.25, 0, 0);
	assert_vec_near(s->lights[1].color, 0.5, 0.25, 0.125, 0);
	assert_int_equal(s->bone_count, 2);
	assert_string_equal(s->bones[0].path, "arm/arm/upper");
	assert_int_equal(s->bones[0].line, 11);
	assert_string_equal(s->bones[1].path, "arm/arm/fore");
	assert_near(s->bones[1].matrix.m[1][0], -0.388888, 0);
	assert_near(s->bones[1].matrix.m[3][0], 1.80866, 0);
	assert_near(s->bones[1].matrix.m[3][1], 0.53806, 0);
}

static void reads_a_check_renderings_view(void **state)
{
	fixture *f = *state;
	read_ok(f, "camera { orthographic location <0, 1, -10> sky <0, 1, 0> right x*4.5 "
		   "up y*3.375 look_at <0, 1, 0> }\n");
	assert_true(f->s->camera.orthographic);
	assert_near(f->s->camera.width, 4.5, 0);
	assert_near(f->s->camera.height, 3.375, 0);
}

static void numbers_in_numfmts_grammar(void **state)
{
	(void)state;
	double v = 0;
	assert_int_equal(numread("-0.125>", 7, &v), 6);
	assert_near(v, -0.125, 0);
	assert_int_equal(numread("17,", 3, &v), 2);
	assert_near(v, 17, 0);
	assert_int_equal(numread("1e5", 3, &v), 1); /* the exponent is not read */
	assert_int_equal(numread("+1", 2, &v), 0);
	assert_int_equal(numread(".5", 2, &v), 0);
	assert_int_equal(numread("5.", 2, &v), 0);
	assert_int_equal(numread("-", 1, &v), 0);
	char big[NUMFMT_MAX + 2];
	memset(big, '9', sizeof(big));
	assert_int_equal(numread(big, sizeof(big), &v), 0);
	/* what numfmt writes reads back to within its rounding */
	char out[NUMFMT_MAX];
	size_t n = numfmt(out, -1234.5678915);
	assert_int_equal(numread(out, n, &v), n);
	assert_near(v, -1234.567892, 1e-9);
}

/* Each malformed text and the exact message, with its line and column. */
static void mistakes_are_placed(void **state)
{
	fixture *f = *state;
	static const struct {
		const char *text, *error;
	} cases[] = {
		{"light_source { <1, 2> color rgb <1, 1, 1> }\n",
		 "t.pov:1:21: error: expected ',', found '>'\n"},
		{"#version 3.7;\nlight_source { <1, 2, 3> color rgb <1, 1, x> }\n",
		 "t.pov:2:43: error: expected a number, found 'x'\n"},
		{"// bone a/b/c\n", "t.pov:1:14: error: a bone line is followed by its "
				    "'object { SHAPE matrix "
				    "<...> ... }'\n"},
		{"// bone a/b\nobject { Limb matrix <1> }\n",
		 "t.pov:1:9: error: a bone line names CHARACTER/FIGURE/BONE, each a name "
		 "([A-Za-z_][A-Za-z0-9_-], at most 63)\n"},
		{"// bone a/b/c\nobject { limb matrix <1> }\n",
		 "t.pov:2:10: error: shape 'limb' is not a POV-Ray identifier\n"},
		{"// bone a/b/c\nobject { Limb matrix <1, 2> }\n",
		 "t.pov:2:27: error: expected ',', found '>'\n"},
		{"sphere { <0, 0, 0>, 1 }\n",
		 "t.pov:1:1: error: not a line of choreo's scene text\n"},
		{"camera { fisheye }\n",
		 "t.pov:1:10: error: unknown camera field 'fisheye'\n"},
		{"camera { angle 5 }\ncamera { angle 5 }\n",
		 "t.pov:2:1: error: a second camera\n"},
		{"camera { angle 5 } x\n",
		 "t.pov:1:20: error: expected the end of the line, found 'x'\n"},
		{"object { Limb matrix <1> }\n",
		 "t.pov:1:1: error: an object without a '// bone' or '// prop' line "
		 "before it\n"},
	};
	for (size_t i = 0; i < sizeof(cases) / sizeof(*cases); i++) {
		diag_free(f->d);
		f->d = diag_new();
		assert_null(pov_scene_read("t.pov", cases[i].text, strlen(cases[i].text),
					   f->d));
		char buf[512];
		assert_string_equal(message(f, buf, sizeof(buf)), cases[i].error);
	}
}

static affine radius_length(double radius, double length)
{
	return affine_scale(vec3_make(radius, length, radius));
}

static void bone_distance_by_hand(void **state)
{
	(void)state;
	affine id = affine_identity();
	affine moved = affine_translate(vec3_make(0.3, 0.4, 0));
	assert_near(pov_bone_distance(&id, &moved), 0.5, 1e-15);
	affine rolled = affine_rotate_y(90);
	assert_near(pov_bone_distance(&id, &rolled), sqrt(2), 1e-15);
	affine thin = radius_length(0.05, 1), thick = radius_length(0.06, 1);
	assert_near(pov_bone_distance(&thin, &thick), 0.01, 1e-15);
	assert_near(pov_bone_distance(&moved, &moved), 0, 0);
}

/* A roll alone: pivot and end stay put, and still the bone has moved. */
static void a_roll_alone_is_reported(void **state)
{
	(void)state;
	affine a = affine_then(radius_length(0.04, 0.3),
			       affine_translate(vec3_make(1, 2, 3)));
	affine b = affine_then(affine_then(radius_length(0.04, 0.3), affine_rotate_y(10)),
			       affine_translate(vec3_make(1, 2, 3)));
	vec3 end_a = affine_apply(a, vec3_make(0, 1, 0));
	vec3 end_b = affine_apply(b, vec3_make(0, 1, 0));
	assert_near(vec3_length(vec3_sub(end_a, end_b)), 0, 1e-15);
	/* the side axes, radius 0.04, turn by 10 degrees: chord 2 r sin 5 */
	assert_near(pov_bone_distance(&a, &b),
		    2 * 0.04 * sin(5 * 3.14159265358979323846 / 180), 1e-15);

	pov_bone ba = {"c/f/b", a, 1}, bb = {"c/f/b", b, 1};
	pov_scene sa = {false, {0}, NULL, 0, &ba, 1, NULL};
	pov_scene sb = {false, {0}, NULL, 0, &bb, 1, NULL};
	pov_changes c = {NULL, 0, 0, 0};
	assert_true(pov_compare(&sa, &sb, 1e-6, &c));
	assert_int_equal(c.count, 1);
	assert_int_equal(c.items[0].kind, POV_MOVED);
	assert_int_equal(c.items[0].subject, POV_BONE);
	pov_changes_free(&c);
}

static void camera_and_light_changes(void **state)
{
	(void)state;
	pov_camera a = {false, {0, 1, -5}, {0, 1, 0}, {0, 1, 0}, 50, 0, 0};
	pov_camera b = a;
	b.angle = 52.5;
	b.look_at.x = 0.1;
	assert_near(pov_camera_change(&a, &b), 2.5, 1e-15);
	b.angle = 50;
	assert_near(pov_camera_change(&a, &b), 0.1, 1e-15);
	pov_light la = {.location = {1, 2, 3}, .color = {1, 1, 1}};
	pov_light lb = {.location = {1, 2, 3}, .color = {1, 0.7, 1}};
	assert_near(pov_light_change(&la, &lb), 0.3, 1e-15);
}

/* Bones paired by path (the k-th of a path with the k-th), listed camera,
 * lights, A's order, then B's leftovers; moves under the tolerance only count
 * for the largest. */
static void pairs_and_order(void **state)
{
	(void)state;
	affine id = affine_identity();
	affine far = affine_translate(vec3_make(0, 0, 2));
	affine near_by = affine_translate(vec3_make(0, 0, 1e-7));
	pov_bone a_bones[] = {{"c/f/x", id, 1},
			      {"c/f/dup", id, 2},
			      {"c/f/gone", id, 3},
			      {"c/f/dup", id, 4}};
	pov_bone b_bones[] = {{"c/f/new", id, 1},
			      {"c/f/dup", near_by, 2},
			      {"c/f/dup", far, 3},
			      {"c/f/x", id, 4}};
	const pov_light white = {.color = {1, 1, 1}};
	pov_light a_lights[] = {white};
	pov_light b_lights[] = {white, white};
	pov_camera cam = {false, {0, 1, -5}, {0, 1, 0}, {0, 1, 0}, 50, 0, 0};
	pov_scene a = {true, cam, a_lights, 1, a_bones, 4, NULL};
	pov_scene b = {false, cam, b_lights, 2, b_bones, 4, NULL};
	pov_changes c = {NULL, 0, 0, 0};
	assert_true(pov_compare(&a, &b, 1e-6, &c));
	assert_int_equal(c.count, 5);
	assert_int_equal(c.items[0].kind, POV_ONLY_A);
	assert_int_equal(c.items[0].subject, POV_CAMERA);
	assert_int_equal(c.items[1].kind, POV_ONLY_B);
	assert_int_equal(c.items[1].subject, POV_LIGHT);
	assert_int_equal(c.items[1].index, 1);
	assert_int_equal(c.items[2].kind, POV_ONLY_A); /* c/f/gone */
	assert_int_equal(c.items[2].index, 2);
	assert_int_equal(c.items[3].kind, POV_MOVED); /* the second c/f/dup */
	assert_int_equal(c.items[3].index, 3);
	assert_near(c.items[3].amount, 2, 0);
	assert_int_equal(c.items[4].kind, POV_ONLY_B); /* c/f/new */
	assert_int_equal(c.items[4].index, 0);
	assert_near(c.largest, 2, 0);

	pov_scene same = a;
	assert_true(pov_compare(&a, &same, 0, &c));
	assert_int_equal(c.count, 0);
	pov_changes_free(&c);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(reads_camera_lights_and_bones, setup,
						teardown),
		cmocka_unit_test_setup_teardown(reads_a_check_renderings_view, setup,
						teardown),
		cmocka_unit_test(numbers_in_numfmts_grammar),
		cmocka_unit_test_setup_teardown(mistakes_are_placed, setup, teardown),
		cmocka_unit_test(bone_distance_by_hand),
		cmocka_unit_test(a_roll_alone_is_reported),
		cmocka_unit_test(camera_and_light_changes),
		cmocka_unit_test(pairs_and_order),
	};
	return cmocka_run_group_tests_name("povdiff", tests, NULL, NULL);
}
