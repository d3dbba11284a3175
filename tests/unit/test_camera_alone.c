/*
 * pose_camera_alone (eval/pose.h), which check/ poses every frame to be
 * written with, against pose_frame's camera: the same numbers, bit for bit,
 * at every frame of choreographies whose camera tracks a character (the
 * demo: its path and a bone; tracking.yaml: bones of two characters) and
 * one whose tracked character pins (pin_order.yaml), and at a frame between
 * frames.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "../../generator/base/diag.h"
#include "../../generator/eval/pose.h"
#include "../../generator/load/choreo.h"
#include "../../generator/model.h"

#include "fixture.h"

static bool tracks(const track *t)
{
	for (size_t i = 0; i < t->count; i++)
		if (t->keys[i].target)
			return true;
	return false;
}

static void same_camera(const char *path, bool pinned)
{
	model *m = fixture_model(path, NULL);
	assert_true(tracks(&m->camera.location) || tracks(&m->camera.look_at));
	pose *whole = pose_new(m), *alone = pose_new(m);
	assert_non_null(whole);
	assert_non_null(alone);
	assert_int_equal(alone->camera_reads_pins, pinned);
	for (long f = 0; f < m->frames; f++) {
		double times[] = {(double)f, (double)f + 0.375};
		for (int k = 0; k < 2; k++) {
			pose_frame(whole, times[k]);
			pose_camera_alone(alone, times[k]);
			if (memcmp(&whole->camera, &alone->camera, sizeof(camera_pose)) !=
			    0)
				fail_msg("%s: the cameras differ at %g", path, times[k]);
		}
	}
	pose_free(whole);
	pose_free(alone);
	model_free(m);
}

static void test_demo(void **state)
{
	(void)state;
	same_camera("choreos/walk.yaml", false);
}

static void test_tracking_fixture(void **state)
{
	(void)state;
	same_camera("tests/unit/fixtures/tracking.yaml", false);
}

static void test_pinned(void **state)
{
	(void)state;
	same_camera("tests/unit/fixtures/pin_order.yaml", true);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_demo),
		cmocka_unit_test(test_tracking_fixture),
		cmocka_unit_test(test_pinned),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
