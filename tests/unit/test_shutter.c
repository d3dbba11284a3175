/*
 * Motion blur's sample times (choreo(5) "motion_blur"): f + S (j / (N - 1) - 1/2),
 * clamped to [0, F - 1], worked out by hand.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "near.h"

#include "../../generator/eval/shutter.h"

static model blurred(int samples, double shutter, long frames)
{
	model m = {0};
	m.blur_samples = samples;
	m.blur_shutter = shutter;
	m.frames = frames;
	return m;
}

/* Five samples over half a frame: a quarter frame before to a quarter after. */
static void five_samples_half_open(void **state)
{
	(void)state;
	model m = blurred(5, 0.5, 100);
	const double want[] = {9.75, 9.875, 10, 10.125, 10.25};
	for (int j = 0; j < 5; j++)
		assert_near(shutter_sample_time(&m, 10, j), want[j], 1e-12);
}

/* Two samples, shutter open the whole frame: half a frame either side. */
static void two_samples_whole_frame(void **state)
{
	(void)state;
	model m = blurred(2, 1, 100);
	assert_near(shutter_sample_time(&m, 37, 0), 36.5, 1e-12);
	assert_near(shutter_sample_time(&m, 37, 1), 37.5, 1e-12);
}

/* Before frame 0 and past the last frame the times stop at the ends. */
static void clamped_to_the_frames(void **state)
{
	(void)state;
	model m = blurred(3, 1, 11);
	assert_near(shutter_sample_time(&m, 0, 0), 0, 0);
	assert_near(shutter_sample_time(&m, 0, 1), 0, 0);
	assert_near(shutter_sample_time(&m, 0, 2), 0.5, 1e-12);
	assert_near(shutter_sample_time(&m, 10, 0), 9.5, 1e-12);
	assert_near(shutter_sample_time(&m, 10, 2), 10, 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(five_samples_half_open),
		cmocka_unit_test(two_samples_whole_frame),
		cmocka_unit_test(clamped_to_the_frames),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
