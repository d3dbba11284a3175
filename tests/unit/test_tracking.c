/*
 * A camera that tracks (choreo(5) "A tracking target"): tests/unit/fixtures/tracking.yaml
 * (the worked arm of choreos/arm.yaml) on a path from x = 2 (frame 0) to x = 4 (frame
 * 20), heading 90, playing its lift over 20 frames. Worked out by hand:
 *
 *  - frame 0: location is the path position <2,0,0> plus the offset
 *    <0,1,-3>; look_at the fixed <2,1,0>.
 *  - frame 10 (u = 1/2, key 20 has ease 0): the location key's point is
 *    taken at frame 10, <3,0,0> + <0,1,-3>, and meets the fixed <0,1,-4>
 *    half way: <1.5,1,-3.5>. The lift is at a = 5: upper tilt 45 and fore
 *    tilt 45 (eased 1/2 is 1/2). In the character frame the upper end is
 *    <0, 1 - 0.5 c, -0.5 c> (c = cos 45 = sqrt 1/2) and the fore, turned 90
 *    in all, adds <0, 0, -0.4>; heading 90 carries z to x, so the fore end is
 *    <3 - 0.4 - 0.5 c, 1 - 0.5 c, 0>. look_at: half way from <2,1,0> to that
 *    plus <0,0.1,0>.
 *  - frame 22: past the last location key, <0,1,-4>; look_at from the fore
 *    end + <0,0.1,0> = <3.5,1.5,0> (choreos/arm.yaml: the fore end at frame 20 is
 *    <1.5,1.4,0>, moved by the path's 2) to the patriarch's end <3.5,1,0>
 *    with ease 1 at u = 0.2: 3u^2 - 2u^3 = 0.104, y = 1.5 - 0.052.
 *  - frame 30 and after: the upper arm's end <3.5,1,0>.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include <cmocka.h>

#include "../../generator/base/diag.h"
#include "../../generator/eval/pose.h"
#include "../../generator/load/choreo.h"
#include "fixture.h"
#include "near.h"

#define TOL 1e-12

FIXTURE_GROUP("tests/unit/fixtures/tracking.yaml")

static const camera_pose *at(double frame)
{
	pose_frame(p, frame);
	return &p->camera;
}

static void targets_resolved(void **state)
{
	(void)state;
	const camera *c = &m->camera;
	assert_int_equal(c->location.count, 2);
	assert_non_null(c->location.keys[0].target);
	assert_int_equal(c->location.keys[0].target->bone, -1); /* the path position */
	assert_null(c->location.keys[1].target);
	assert_int_equal(c->look_at.count, 3);
	assert_null(c->look_at.keys[0].target);
	assert_int_equal(c->look_at.keys[1].target->bone, 1);	 /* fore */
	assert_int_equal(c->look_at.keys[2].target->bone, 0);	 /* the patriarch */
	assert_vec_near(c->look_at.keys[1].value, 0, 0.1, 0, 0); /* the offset */
}

/* The camera's location and look_at at `frame`. */
static void expect_camera(double frame, vec3 location, vec3 look_at)
{
	const camera_pose *c = at(frame);
	assert_vec_near(c->location, location.x, location.y, location.z, TOL);
	assert_vec_near(c->look_at, look_at.x, look_at.y, look_at.z, TOL);
}

static void first_key(void **state)
{
	(void)state;
	expect_camera(0, vec3_make(2, 1, -3), vec3_make(2, 1, 0));
}

static void each_point_taken_at_the_frame(void **state)
{
	(void)state;
	double h = 0.5 * sqrt(0.5);
	expect_camera(10, vec3_make(1.5, 1, -3.5),
		      vec3_make((2 + 2.6 - h) / 2, (1 + 1.1 - h) / 2, 0));
}

static void arriving_keys_ease(void **state)
{
	(void)state;
	expect_camera(22, vec3_make(0, 1, -4), vec3_make(3.5, 1.448, 0));
}

static void after_the_last_key(void **state)
{
	(void)state;
	expect_camera(30, vec3_make(0, 1, -4), vec3_make(3.5, 1, 0));
}

/* Pure in the frame: asking out of order gives the same camera. */
static void any_order(void **state)
{
	(void)state;
	camera_pose first = *at(10);
	at(29);
	camera_pose again = *at(10);
	assert_vec_near(again.look_at, first.look_at.x, first.look_at.y, first.look_at.z,
			0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(targets_resolved, setup, teardown),
		cmocka_unit_test_setup_teardown(first_key, setup, teardown),
		cmocka_unit_test_setup_teardown(each_point_taken_at_the_frame, setup,
						teardown),
		cmocka_unit_test_setup_teardown(arriving_keys_ease, setup, teardown),
		cmocka_unit_test_setup_teardown(after_the_last_key, setup, teardown),
		cmocka_unit_test_setup_teardown(any_order, setup, teardown),
	};
	return cmocka_run_group_tests_name("tracking", tests, NULL, NULL);
}
