/*
 * Lights for films (choreo(5) "A light"): spotlights and area lights in the scene
 * text of tests/unit/fixtures/lights.yaml, worked out by hand:
 *
 *  - `plain`: point_at alone, so radius 30, falloff 45, tightness 0;
 *  - `swing` at frame 2: radius 10 -> 44 over frames 0-4 is 27; falloff 20 ->
 *    31 over frames 0-3 with ease 1, u = 2/3 eased 3u² - 2u³ = 20/27, is
 *    20 + 11 * 20/27 = 28.148148; tightness 5 -> 25 is 15; point_at <2, 0, 0>;
 *  - `swing` at frame 3: radius 35.5 passes the falloff key's 31, so the cone
 *    is 31 wide (radius at most falloff);
 *  - `panel` at frame 2: area [2, 1] -> [4, 3] is [3, 2]; samples [3, 4].
 *
 * tests/unit/fixtures/lights_edge.yaml: a falloff is never written as 90, the
 * edge its range leaves out: `wide`, keyed at 89.9999996, and `swing` at
 * frame 8, where its spline through 15, 88 and 89 (frames 0, 5, 10) reaches
 * 0.352 * 88 + 0.096 * 5 * 7.4 + 0.648 * 89 - 0.144 * 5 * 0.2 = 92.056 (s = 0.6,
 * tangents 7.4 and 0.2), are both 89.999999; at frame 9 the curve is back
 * under 90.
 *
 * choreo diff reads the lights back: from frame 2 to 3, `swing` changes most
 * in its tightness (15 to 20; its radius 27 to 31), `panel` in its panel's
 * width (0.5).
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
#include "../../generator/diff/povcompare.h"
#include "../../generator/diff/povread.h"
#include "../../generator/emit/povtext.h"
#include "../../generator/eval/pose.h"
#include "../../generator/load/choreo.h"

#include "fixture.h"
#include "scene_fixture.h"

#define LIGHTS "tests/unit/fixtures/lights.yaml"
#define LIGHTS_EDGE "tests/unit/fixtures/lights_edge.yaml"

/* The whole text of frame `frame` of `file`, NUL-terminated (test_free it). */
static char *file_frame_text(const char *file, long frame)
{
	scene_fixture *f = scene_fixture_new(file, NULL);
	assert_non_null(f);
	char *out = scene_text(f, frame, false);
	scene_fixture_free(f);
	return out;
}

static char *frame_text(long frame)
{
	return file_frame_text(LIGHTS, frame);
}

/* The light_source lines of frame `frame` of `file`, one string, NUL-terminated. */
static char *file_light_lines(const char *file, long frame)
{
	char *text = file_frame_text(file, frame);
	char *out = test_calloc(1, strlen(text) + 1);
	for (char *line = text; *line;) {
		char *end = strchr(line, '\n');
		assert_non_null(end);
		if (strncmp(line, "light_source", 12) == 0)
			strncat(out, line, (size_t)(end - line + 1));
		line = end + 1;
	}
	test_free(text);
	return out;
}

static char *light_lines(long frame)
{
	return file_light_lines(LIGHTS, frame);
}

static pov_scene *read_frame(long frame)
{
	char *text = frame_text(frame);
	diag_list *d = diag_new();
	assert_non_null(d);
	pov_scene *s = pov_scene_read("lights.pov", text, strlen(text), d);
	if (!s)
		diag_print(d, stderr);
	assert_non_null(s);
	diag_free(d);
	test_free(text);
	return s;
}

static void spotlight_defaults_and_keys(void **state)
{
	(void)state;
	char *s = light_lines(2);
	assert_string_equal(
		s, "light_source { <0, 4, -2> color rgb <1, 1, 1> spotlight radius 30 "
		   "falloff 45 tightness 0 point_at <0, 0, 0> }\n"
		   "light_source { <1, 4, 0> color rgb <1, 1, 1> spotlight radius 27 "
		   "falloff 28.148148 tightness 15 point_at <2, 0, 0> }\n"
		   "light_source { <-2, 3, -2> color rgb <1, 1, 1> spotlight radius 30 "
		   "falloff 45 tightness 0 point_at <0, 1, 0> area_light <3, 0, 0>, "
		   "<0, 0, 2>, 3, 4 adaptive 1 jitter }\n");
	test_free(s);
}

static void radius_never_passes_falloff(void **state)
{
	(void)state;
	char *s = light_lines(3);
	assert_non_null(strstr(s, "spotlight radius 31 falloff 31 tightness 20 "
				  "point_at <3, 0, 0> }"));
	test_free(s);
}

static void falloff_never_written_as_90(void **state)
{
	(void)state;
	char *s = file_light_lines(LIGHTS_EDGE, 8);
	assert_string_equal(
		s, "light_source { <0, 4, -2> color rgb <1, 1, 1> spotlight radius 10 "
		   "falloff 89.999999 tightness 0 point_at <0, 0, 0> }\n"
		   "light_source { <1, 4, 0> color rgb <1, 1, 1> spotlight radius 10 "
		   "falloff 89.999999 tightness 0 point_at <0, 0, 0> }\n");
	test_free(s);
	s = file_light_lines(LIGHTS_EDGE, 9);
	assert_non_null(strstr(s, "radius 10 falloff 89.952 tightness 0"));
	test_free(s);
}

static void diff_reads_spot_and_area_lights(void **state)
{
	(void)state;
	pov_scene *a = read_frame(2), *b = read_frame(3);
	assert_int_equal(a->light_count, 3);
	assert_near(a->lights[1].falloff, 28.148148, 1e-9);
	assert_near(a->lights[2].width, 3, 1e-9);
	assert_near(a->lights[2].samples[1], 4, 1e-9);
	assert_near(pov_light_change(&a->lights[0], &b->lights[0]), 0, 1e-9);
	assert_near(pov_light_change(&a->lights[1], &b->lights[1]), 5, 1e-9);
	assert_near(pov_light_change(&a->lights[2], &b->lights[2]), 0.5, 1e-9);
	pov_scene_free(a);
	pov_scene_free(b);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(spotlight_defaults_and_keys),
		cmocka_unit_test(radius_never_passes_falloff),
		cmocka_unit_test(falloff_never_written_as_90),
		cmocka_unit_test(diff_reads_spot_and_area_lights),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
