/*
 * Motion blur's scene files (choreo(1) "MOTION BLUR"): their names, their text at the
 * samples' fractional times, what --list and NAME.ini say of them.
 *
 * The times: the worked example, choreos/arm.yaml, with 3 samples over
 * a half-open shutter: frame 5's samples are at 4.75, 5 and 5.25 (f + 0.5
 * (j / 2 - 1/2)). The script [lift, 20] plays the 10-frame action at half
 * speed, a = f / 2. Worked out by hand at f = 4.75 (a = 2.375):
 *  - upper: linear, tilt 90 * 0.2375 = 21.375 degrees; its extent <0,-0.5,0>
 *    tilted about x and turned by heading 90 (z to x) is the matrix's second
 *    row <-0.5 sin 21.375, -0.5 cos 21.375, 0> = <-0.182235, -0.465607, 0>,
 *    its pivot <2, 1, 0>;
 *  - fore: eased, u = 0.2375, 3u^2 - 2u^3 = 0.142426, tilt 12.818320, so
 *    34.193320 in all: row <-0.4 sin, -0.4 cos, 0> = <-0.224795, -0.330858,
 *    0>; its pivot the upper's end <2 - 0.182235, 1 - 0.465607, 0> =
 *    <1.817765, 0.534393, 0>.
 * And at f = 5.25 (a = 2.625): upper 23.625, <-0.200374, -0.458094, 0>; fore
 * 23.625 + 15.348867, <-0.251586, -0.310973, 0> from <1.799626, 0.541906, 0>.
 * The times in seconds at 24 fps: 4.75 / 24 = 0.197917, 5.25 / 24 = 0.21875.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "../../generator/base/diag.h"
#include "../../generator/base/output.h"
#include "../../generator/emit/animation.h"
#include "../../generator/emit/povtext.h"
#include "../../generator/emit/runlist.h"
#include "../../generator/eval/pose.h"
#include "../../generator/eval/shutter.h"
#include "../../generator/load/choreo.h"

#include "fixture.h"
#include "scene_fixture.h"

#define ARM "choreos/arm.yaml"
#define BLUR "tests/render/blur.yaml"

/* The options of --motion-blur's samples and shutter (0: the file's). */
static load_options blur(int samples, double shutter)
{
	return (load_options){.shapes_folder = FIXTURE_SHAPES,
			      .blur_samples = samples,
			      .blur_shutter = shutter};
}

/* `path` loaded with them. */
static model *load(const char *path, int samples, double shutter)
{
	load_options o = blur(samples, shutter);
	return fixture_model(path, &o);
}

static int setup(void **state)
{
	load_options o = blur(3, 0.5);
	*state = scene_fixture_new(ARM, &o);
	return *state ? 0 : -1;
}

/* The text in the fixture's buffer, NUL-terminated, from line `from` on
 * (counting from 1). */
static const char *text_from(scene_fixture *f, int from)
{
	assert_true(textbuf_reserve(&f->b, 1));
	f->b.data[f->b.length] = '\0';
	const char *s = f->b.data;
	for (int i = 1; i < from; i++) {
		s = strchr(s, '\n');
		assert_non_null(s);
		s++;
	}
	return s;
}

static bool starts_with(const char *s, const char *prefix)
{
	return strncmp(s, prefix, strlen(prefix)) == 0;
}

static void sample_text(scene_fixture *f, long frame, int sample)
{
	double t = shutter_sample_time(f->m, frame, sample);
	pose_frame(f->p, t);
	assert_true(povtext_sample(f->w, &f->b, f->p, frame, sample, t));
}

static void file_names(void **state)
{
	(void)state;
	char s[64];
	sample_file_name(s, sizeof(s), "arm", 5, 4, 0);
	assert_string_equal(s, "arm_0005_s0.pov");
	sample_file_name(s, sizeof(s), "walk", 37, 4, 63);
	assert_string_equal(s, "walk_0037_s63.pov");
	sample_file_name(s, sizeof(s), "long", 12345, frame_digits(99999), 10);
	assert_string_equal(s, "long_12345_s10.pov");
}

/* The header of a sample names it and its time; the body is the pose there. */
static void samples_at_quarter_frames(void **state)
{
	scene_fixture *f = *state;
	sample_text(f, 5, 0);
	assert_true(starts_with(text_from(f, 3),
				"// frame 5\n// sample 0 of 3, at frame 4.75\n"
				"// time 0.197917\n#version 3.7;\n"));
	const char *s = text_from(f, 1);
	assert_non_null(strstr(s,
			       "// bone arm/arm/upper\nobject { Limb matrix <0, 0, 0.06, "
			       "-0.182235, -0.465607, 0, "));
	assert_non_null(strstr(s, ", 2, 1, 0> texture"));
	assert_non_null(strstr(s,
			       "// bone arm/arm/fore\nobject { Limb matrix <0, 0, 0.05, "
			       "-0.224795, -0.330858, 0, "));
	assert_non_null(strstr(s, ", 1.817765, 0.534393, 0> texture"));

	sample_text(f, 5, 2);
	s = text_from(f, 3);
	assert_true(starts_with(s, "// frame 5\n// sample 2 of 3, at frame 5.25\n"
				   "// time 0.21875\n#version 3.7;\n"));
	assert_non_null(strstr(s, "-0.200374, -0.458094, 0, "));
	assert_non_null(strstr(s, "-0.251586, -0.310973, 0, "));
	assert_non_null(strstr(s, ", 1.799626, 0.541906, 0> texture"));
}

/* The middle sample is at the frame itself: its text is the frame's, but for
 * the one line that says it is a sample. */
static void middle_sample_is_the_frame(void **state)
{
	scene_fixture *f = *state;
	sample_text(f, 5, 1);
	char *sample = strdup(text_from(f, 1));
	assert_non_null(sample);
	pose_frame(f->p, 5);
	assert_true(povtext_frame(f->w, &f->b, f->p, 5));
	const char *frame = text_from(f, 1);
	const char *line = "// sample 1 of 3, at frame 5\n";
	char *at = strstr(sample, line);
	assert_non_null(at);
	memmove(at, at + strlen(line), strlen(at + strlen(line)) + 1);
	assert_string_equal(sample, frame);
	free(sample);
}

/* The frames `5,7` of the fixture (frame_set_free them). */
static frame_set frames_5_and_7(const scene_fixture *f)
{
	frame_list l;
	frame_set s;
	assert_null(frame_list_parse(&l, "5,7"));
	assert_true(frame_set_make(&s, &l, f->m->frames));
	return s;
}

/* --list: the blur, then each frame followed by its samples. */
static void list_names_the_samples(void **state)
{
	scene_fixture *f = *state;
	frame_set s = frames_5_and_7(f);
	assert_true(runlist_text(&f->b, f->m, &s, "out/arm", NULL));
	frame_set_free(&s);
	const char *t = text_from(f, 1);
	assert_non_null(strstr(t, "\nframes 24\nmotion_blur 3 0.5\nfolder out/arm\n"));
	assert_non_null(strstr(t,
			       "\nframe 5 arm_0005.pov\nsample 5 0 arm_0005_s0.pov\n"
			       "sample 5 1 arm_0005_s1.pov\nsample 5 2 arm_0005_s2.pov\n"
			       "frame 7 arm_0007.pov\nsample 7 0 arm_0007_s0.pov\n"));
	assert_int_equal(t[strlen(t) - 1], '\n');
	assert_non_null(strstr(t, "sample 7 2 arm_0007_s2.pov\n"));
	assert_null(strstr(t, "_s3"));
}

/* NAME.ini renders the frames unblurred, and says so. */
static void ini_says_it_renders_unblurred(void **state)
{
	scene_fixture *f = *state;
	frame_set s;
	assert_true(frame_set_make(&s, NULL, f->m->frames));
	assert_true(animation_ini(&f->b, f->m, &s));
	frame_set_free(&s);
	assert_non_null(
		strstr(text_from(f, 1),
		       "; Motion blur: this renders each frame at its own time, without "
		       "blur.\n; POV-Ray's animation loop cannot average images: the 3 "
		       "samples of each\n; frame (arm_0000_s0.pov .. arm_0000_s2.pov for "
		       "frame 0)\n; are averaged by choreo-render into the frame's PNG.\n"
		       "Input_File_Name=arm.pov\n"));
}

/* A batch's master scene under blur: POV-Ray's frames are the samples of
 * each frame in turn, 2 frames of 3 samples: k = 1..6. */
static void batch_scene_walks_the_samples(void **state)
{
	scene_fixture *f = *state;
	frame_set s = frames_5_and_7(f);
	assert_true(animation_batch_scene(&f->b, f->m, &s));
	frame_set_free(&s);
	const char *t = text_from(f, 1);
	assert_non_null(
		strstr(t, "// POV-Ray's frame k, 1 to 6, is sample mod(k - 1, 3) of the "
			  "(div(k - 1, 3) + 1)-th of "));
	assert_non_null(strstr(
		t,
		" +KFI1 +KFF6\n#version 3.7;\n"
		"#declare choreo_sample = mod(frame_number - 1, 3);\n"
		"#declare choreo_frames = array[2] {\n  5, 7\n}\n"
		"#declare choreo_frame = choreo_frames[div(frame_number - 1, 3)];\n"
		"#declare choreo_frame_file = concat(\"arm_\", str(choreo_frame, -4, 0), "
		"\"_s\", str(choreo_sample, 0, 0), \".pov\");\n"
		"#if (!file_exists(choreo_frame_file))\n"));
}

/* Without blur, none of it. */
static void no_blur_no_samples(void **state)
{
	(void)state;
	model *m = load(ARM, 0, 0);
	frame_set s;
	textbuf b = {0};
	assert_int_equal(m->blur_samples, 0);
	assert_true(frame_set_make(&s, NULL, m->frames));
	assert_true(runlist_text(&b, m, &s, "out/arm", NULL) && textbuf_reserve(&b, 1));
	b.data[b.length] = '\0';
	assert_null(strstr(b.data, "sample"));
	assert_null(strstr(b.data, "motion_blur"));
	assert_true(animation_ini(&b, m, &s) && textbuf_reserve(&b, 1));
	b.data[b.length] = '\0';
	assert_null(strstr(b.data, "Motion blur"));
	frame_set_free(&s);
	textbuf_free(&b);
	model_free(m);
}

/* --motion-blur over the file's motion_blur: replaces it, or turns it off. */
static void option_over_the_file(void **state)
{
	(void)state;
	model *m = load(BLUR, 0, 0);
	assert_int_equal(m->blur_samples, 4);
	assert_true(m->blur_shutter == 1);
	model_free(m);
	m = load(BLUR, 7, 0.25);
	assert_int_equal(m->blur_samples, 7);
	assert_true(m->blur_shutter == 0.25);
	model_free(m);
	m = load(BLUR, -1, 0);
	assert_int_equal(m->blur_samples, 0);
	model_free(m);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(file_names),
		cmocka_unit_test_setup_teardown(samples_at_quarter_frames, setup,
						scene_fixture_teardown),
		cmocka_unit_test_setup_teardown(middle_sample_is_the_frame, setup,
						scene_fixture_teardown),
		cmocka_unit_test_setup_teardown(list_names_the_samples, setup,
						scene_fixture_teardown),
		cmocka_unit_test_setup_teardown(ini_says_it_renders_unblurred, setup,
						scene_fixture_teardown),
		cmocka_unit_test_setup_teardown(batch_scene_walks_the_samples, setup,
						scene_fixture_teardown),
		cmocka_unit_test(no_blur_no_samples),
		cmocka_unit_test(option_over_the_file),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
