/*
 * povtext: the scene text of a frame of tests/unit/fixtures/scene.yaml
 * and its --poses lines. The expected text was worked out by hand:
 *
 *  - frame 7 of 24 fps: time 7/24 = 0.291667;
 *  - camera keys 0 and 28, the second with ease 1: u = 0.25 eases to 0.15625,
 *    location x = 3 * 0.15625 = 0.46875; the focal length 18 -> 54 is
 *    interpolated first (23.625) and converted after:
 *    2 atan(18 / 23.625) = 74.607897 degrees;
 *  - character h at <1,0,2>, heading 180 (x -> -x, z -> -z); host's body has
 *    radius 0.05 and extent <0,1,0>: matrix rows <-0.05,0,0> <0,1,0>
 *    <0,0,-0.05> <1,0,2>; its gadget bone is replaced by figure gadget, whose
 *    g_base swivels 90 inside gadget's tilt of 90: rows <0,0,-0.05>
 *    <0.3,0,0> <0,-0.05,0> and pivot <1,1,2>; g_top the same turned rows with
 *    length 0.2 at pivot <1.3,1,2>; the leg points down (align: 180 about z);
 *  - character t: a Box of radius 0.25 along +z, length 0.5 (align: 90 about
 *    x) with texture T_Fixture; its hidden and zero-length bones draw nothing.
 */
#include <ctype.h>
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
#include "../../generator/load/choreo.h"

#include "fixture.h"
#include "scene_fixture.h"

#ifndef CHOREO_VERSION
#error "the tests are built with the Makefile's -DCHOREO_VERSION"
#endif

#define SCENE "tests/unit/fixtures/scene.yaml"

static int setup(void **state)
{
	*state = scene_fixture_new(SCENE, NULL);
	return *state ? 0 : -1;
}

enum { FRAME_LINES = 64 };

/* The text of a frame (scene_text: *text, for test_free) split in place at
 * its newlines into `lines`; the text must end with one. */
static size_t frame_lines(scene_fixture *f, long frame, bool poses, char **text,
			  char *lines[FRAME_LINES])
{
	char *s = *text = scene_text(f, frame, poses);
	size_t n = 0;
	assert_true(s[0] != '\0');
	assert_int_equal(s[strlen(s) - 1], '\n');
	for (char *p = s; *p;) {
		char *nl = strchr(p, '\n');
		assert_non_null(nl);
		*nl = '\0';
		assert_true(n < FRAME_LINES);
		lines[n++] = p;
		p = nl + 1;
	}
	return n;
}

static void expect_line(char **lines, size_t n, size_t i, const char *want)
{
	assert_true(i < n);
	if (strcmp(lines[i], want) != 0)
		fail_msg("line %zu:\n  got  %s\n  want %s", i + 1, lines[i], want);
}

static const char *const bone_names[] = {"h/host/body", "h/gadget/g_base",
					 "h/gadget/g_top", "h/host/leg", "t/tex/block"};
static const char *const bone_shapes[] = {"Limb", "Limb", "Limb", "Limb", "Box"};
static const char *const bone_matrices[] = {
	"-0.05, 0, 0, 0, 1, 0, 0, 0, -0.05, 1, 0, 2",
	"0, 0, -0.05, 0.3, 0, 0, 0, -0.05, 0, 1, 1, 2",
	"0, 0, -0.05, 0.2, 0, 0, 0, -0.05, 0, 1.3, 1, 2",
	"0.05, 0, 0, 0, -1, 0, 0, 0, -0.05, 1, 0, 2",
	"0.25, 0, 0, 0, 0, 0.5, 0, -0.25, 0, 0, 0, 0"};

/* The scene text's order: comments, #version, global_settings, includes, background,
 * camera, lights, then per drawn bone its comment and its object. */
static void frame_sections_in_order(void **state)
{
	scene_fixture *f = *state;
	char *s, *lines[FRAME_LINES];
	size_t n = frame_lines(f, 7, false, &s, lines);
	assert_int_equal(n, 12 + 2 * 5);
	expect_line(lines, n, 0, "// choreo " CHOREO_VERSION);
	expect_line(lines, n, 1, "// choreography scene");
	expect_line(lines, n, 2, "// frame 7");
	expect_line(lines, n, 3, "// time 0.291667");
	expect_line(lines, n, 4, "#version 3.7;");
	expect_line(lines, n, 5, "global_settings { assumed_gamma 1.0 }");
	expect_line(lines, n, 6, "#include \"choreo_shapes.inc\"");
	expect_line(lines, n, 7, "#include \"extra.inc\"");
	expect_line(lines, n, 8, "background { color rgb <0.25, 0.5, 0.75> }");
	expect_line(lines, n, 9,
		    "camera { perspective location <0.46875, 1.5, -6> sky <0, 1, 0> "
		    "right x*image_width/image_height angle 74.607897 "
		    "look_at <0, 1, 0> }");
	expect_line(lines, n, 10, "light_source { <-4, 6, -5> color rgb <1, 1, 1> }");
	expect_line(lines, n, 11,
		    "light_source { <5, 3, -4> color rgb <0.4, 0.4, 0.45> }");
	for (size_t i = 0; i < 5; i++) {
		char want[256];
		snprintf(want, sizeof(want), "// bone %s", bone_names[i]);
		expect_line(lines, n, 12 + 2 * i, want);
		const char *object = lines[13 + 2 * i];
		snprintf(want, sizeof(want), "object { %s matrix <%s> texture { ",
			 bone_shapes[i], bone_matrices[i]);
		if (strncmp(object, want, strlen(want)) != 0)
			fail_msg("line %zu:\n  got  %s\n  want %s...", 14 + 2 * i, object,
				 want);
		size_t len = strlen(object);
		assert_true(len > 4);
		assert_string_equal(object + len - 3, "} }");
	}
	/* the replaced bone, the hidden one and the zero-length one: no object */
	assert_null(strstr(s, "h/host/gadget"));
	assert_null(strstr(s, "antenna"));
	assert_null(strstr(s, "hidden"));
	assert_null(strstr(s, "/dot"));
	test_free(s);
}

static void frame_textures(void **state)
{
	scene_fixture *f = *state;
	char *s, *lines[FRAME_LINES];
	size_t n = frame_lines(f, 7, false, &s, lines);
	assert_int_equal(n, 22);
	assert_non_null(strstr(lines[13], "pigment { color rgb <0.9, 0.1, 0.2> }"));
	assert_non_null(strstr(lines[13], "diffuse 0.6"));
	assert_non_null(strstr(lines[15], "pigment { color rgb <0.8, 0.8, 0.8> }"));
	assert_non_null(strstr(lines[21], "texture { T_Fixture"));
	assert_null(strstr(lines[21], "pigment"));
	test_free(s);
}

/* Focal lengths are interpolated, then converted: 2 atan(18 / f). */
static void camera_angle_from_focal_length(void **state)
{
	scene_fixture *f = *state;
	char *s0 = scene_text(f, 0, false);
	/* f = 18: 2 atan(1) = 90 */
	assert_non_null(
		strstr(s0, "location <0, 1.5, -6> sky <0, 1, 0> right "
			   "x*image_width/image_height angle 90 look_at <0, 1, 0> }"));
	assert_non_null(strstr(s0, "// frame 0\n// time 0\n"));
	test_free(s0);
	char *s28 = scene_text(f, 28, false);
	/* f = 54: 2 atan(1/3) = 36.8698976 */
	assert_non_null(strstr(s28,
			       "location <3, 1.5, -6> sky <0, 1, 0> right "
			       "x*image_width/image_height angle 36.869898 look_at"));
	assert_non_null(strstr(s28, "// frame 28\n// time 1.166667\n"));
	test_free(s28);
}

/*
 * Every number token: no "-0" (nor "-0.000"), no exponent, no trailing zero
 * after a point, no trailing point. Identifiers with digits are skipped, and so
 * are the fixed header lines ("// choreo 0.1.0", "#version 3.7;", "1.0").
 */
static const char *number_problem(const char *line)
{
	static char why[160];
	if (strncmp(line, "// choreo ", 10) == 0 || strncmp(line, "#version", 8) == 0 ||
	    strncmp(line, "global_settings", 15) == 0)
		return NULL;
	for (const char *p = line; *p; p++) {
		bool start = (isdigit((unsigned char)*p) ||
			      (*p == '-' && isdigit((unsigned char)p[1])));
		if (!start || (p > line && (isalnum((unsigned char)p[-1]) ||
					    p[-1] == '_' || p[-1] == '.')))
			continue;
		const char *q = p;
		bool negative = *q == '-';
		if (negative)
			q++;
		bool nonzero = false;
		while (isdigit((unsigned char)*q))
			nonzero |= *q++ != '0';
		const char *point = NULL;
		if (*q == '.') {
			point = q++;
			while (isdigit((unsigned char)*q))
				nonzero |= *q++ != '0';
		}
		int len = (int)(q - p);
		const char *what = NULL;
		if (negative && !nonzero)
			what = "negative zero";
		else if (*q == 'e' || *q == 'E')
			what = "exponent after";
		else if (point && (q == point + 1 || q[-1] == '0'))
			what = "untrimmed";
		else if (point && q - point - 1 > 6)
			what = "more than 6 decimals";
		if (what) {
			snprintf(why, sizeof(why), "%s '%.*s'", what, len, p);
			return why;
		}
		p = q - 1;
	}
	return NULL;
}

static void numbers_are_plain(void **state)
{
	scene_fixture *f = *state;
	for (long frame = 0; frame < f->m->frames; frame++) {
		for (int poses = 0; poses < 2; poses++) {
			char *s, *lines[FRAME_LINES];
			size_t n = frame_lines(f, frame, poses, &s, lines);
			for (size_t i = 0; i < n; i++) {
				const char *why = number_problem(lines[i]);
				if (why)
					fail_msg("frame %ld: %s in: %s", frame, why,
						 lines[i]);
			}
			test_free(s);
		}
	}
	/* the checker itself catches what it is for, and only that */
	const char *const bad[] = {"<-0, 1, 2>", "x -0.000 y", "1e-07",	    "<1, 2.5E3>",
				   "0.50",	 "3. ",	       "1.0000001", "7 a/b/c -0"};
	for (size_t i = 0; i < sizeof(bad) / sizeof(bad[0]); i++)
		if (!number_problem(bad[i]))
			fail_msg("the checker misses \"%s\"", bad[i]);
	const char *const good[] = {"<-0.05, 0, 10>", "// bone a2/b_3/c-0x", "1.000001",
				    "global_settings { assumed_gamma 1.0 }",
				    "-1 0.5 -100"};
	for (size_t i = 0; i < sizeof(good) / sizeof(good[0]); i++)
		if (number_problem(good[i]))
			fail_msg("the checker rejects \"%s\": %s", good[i],
				 number_problem(good[i]));
}

/* --poses: `FRAME CHARACTER/FIGURE/BONE` and the 12 numbers, space-separated. */
static void poses_lines(void **state)
{
	scene_fixture *f = *state;
	char *s, *lines[FRAME_LINES];
	size_t n = frame_lines(f, 7, true, &s, lines);
	assert_int_equal(n, 5);
	for (size_t i = 0; i < 5; i++) {
		char want[256], numbers[128];
		size_t k = 0;
		for (const char *c = bone_matrices[i]; *c; c++)
			if (*c != ',')
				numbers[k++] = *c;
		numbers[k] = '\0';
		snprintf(want, sizeof(want), "7 %s %s", bone_names[i], numbers);
		expect_line(lines, n, i, want);
	}
	test_free(s);
}

/* The poses of any frame are the scene text's bones, names and numbers. */
static void poses_follow_the_scene_text(void **state)
{
	scene_fixture *f = *state;
	const long frames[] = {0, 3, 7, 28};
	for (size_t j = 0; j < 4; j++) {
		char *scene, *poses, *sl[FRAME_LINES], *pl[FRAME_LINES];
		size_t sn = frame_lines(f, frames[j], false, &scene, sl);
		size_t pn = frame_lines(f, frames[j], true, &poses, pl);
		assert_int_equal(pn, f->m->drawn_count);
		assert_int_equal(sn, 12 + 2 * pn);
		for (size_t i = 0; i < pn; i++) {
			const char *name = sl[12 + 2 * i] + strlen("// bone ");
			const char *m = strstr(sl[13 + 2 * i], "matrix <") +
					strlen("matrix <");
			const char *end = strchr(m, '>');
			char want[512];
			int len = snprintf(want, sizeof(want), "%ld %s ", frames[j],
					   name);
			for (const char *c = m; c < end; c++)
				if (*c != ',')
					want[len++] = *c;
			want[len] = '\0';
			expect_line(pl, pn, i, want);
		}
		test_free(scene);
		test_free(poses);
	}
}

/* The buffer is reused: each call replaces what was there. */
static void buffer_is_replaced(void **state)
{
	scene_fixture *f = *state;
	char *a = scene_text(f, 7, false);
	char *b = scene_text(f, 7, false);
	assert_string_equal(a, b);
	char *c = scene_text(f, 7, true);
	assert_int_equal(c[0], '7');
	assert_null(strstr(c, "#version"));
	char *d = scene_text(f, 7, false);
	assert_string_equal(a, d);
	test_free(a);
	test_free(b);
	test_free(c);
	test_free(d);
}

/* The last guard (choreo(5) "LIMITS"): a number the scene text cannot hold (infinite,
 * not a number, past 1e9) refuses the frame and names what holds it. */
static void unwritable_numbers_refuse_the_frame(void **state)
{
	scene_fixture *f = *state;
	const double bad[] = {HUGE_VAL, -HUGE_VAL, (double)NAN, 1.000001e9, -2e9};
	for (size_t i = 0; i < sizeof(bad) / sizeof(*bad); i++) {
		for (int poses = 0; poses < 2; poses++) {
			pose_frame(f->p, 7);
			f->p->shapes[1].m[3][2] = bad[i]; /* g_base's pivot z */
			bool ok = poses ? povtext_poses(f->w, &f->b, f->p, 7)
					: povtext_frame(f->w, &f->b, f->p, 7);
			assert_false(ok);
			const unwritable *u = povtext_unwritable(f->w);
			assert_non_null(u);
			assert_string_equal(u->what, "bone 'h/gadget/g_base'");
			assert_true(isnan(bad[i]) ? isnan(u->value) : u->value == bad[i]);
		}
	}
	pose_frame(f->p, 7);
	f->p->camera.look_at.y = 1e10;
	assert_false(povtext_frame(f->w, &f->b, f->p, 7));
	assert_string_equal(povtext_unwritable(f->w)->what, "the camera");
	assert_true(povtext_poses(f->w, &f->b, f->p, 7)); /* no camera there */
	/* 1e9 itself is written, and a good frame clears the refusal */
	pose_frame(f->p, 7);
	f->p->shapes[1].m[3][2] = -1e9;
	assert_true(povtext_frame(f->w, &f->b, f->p, 7));
	assert_null(povtext_unwritable(f->w));
	f->b.data[f->b.length - 1] = '\0'; /* the last newline */
	assert_non_null(strstr(f->b.data, ", -1000000000>"));
}

/* --inline: the #include lines POV-Ray would read, not those inside a
 * comment or a string (base/povscan.h). */
static void inline_skips_comments_and_strings(void **state)
{
	(void)state;
	scene_fixture *f = scene_fixture_new("tests/unit/fixtures/inline.yaml", NULL);
	assert_non_null(f);
	povtext_inline_includes(f->w);
	char *s = scene_text(f, 0, false);
	const char *want =
		"// #include \"inline_b.inc\"\n"
		"/* an old line, kept:\n#include \"inline_a.inc\"\n*/\n"
		"#declare S = \"#include \\\"inline_a.inc\\\"\";\n"
		"// #include \"inline_a.inc\"\n"
		"// test_povtext.c: inlined where its #include stands outside comments\n"
		"#declare InlineA = 1;\n";
	assert_non_null(strstr(s, want));
	test_free(s);
	scene_fixture_free(f);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(frame_sections_in_order, setup,
						scene_fixture_teardown),
		cmocka_unit_test_setup_teardown(frame_textures, setup,
						scene_fixture_teardown),
		cmocka_unit_test_setup_teardown(camera_angle_from_focal_length, setup,
						scene_fixture_teardown),
		cmocka_unit_test_setup_teardown(numbers_are_plain, setup,
						scene_fixture_teardown),
		cmocka_unit_test(inline_skips_comments_and_strings),
		cmocka_unit_test_setup_teardown(poses_lines, setup,
						scene_fixture_teardown),
		cmocka_unit_test_setup_teardown(poses_follow_the_scene_text, setup,
						scene_fixture_teardown),
		cmocka_unit_test_setup_teardown(buffer_is_replaced, setup,
						scene_fixture_teardown),
		cmocka_unit_test_setup_teardown(unwritable_numbers_refuse_the_frame,
						setup, scene_fixture_teardown),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
