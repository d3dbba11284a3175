/*
 * choreo(5) "A SubAction" (rotations) and "ACTION FILES" (slerp) through choreo_load()
 * and pose_frame(): SubActions with two and three rotation triples, kept angles of a
 * later triple, a rest `rotate:` list, and `interpolate: slerp` (the shorter arc, eased
 * u, the target at the end, a multi-rotation slerp against its channel-by-channel twin).
 *
 * Fixture: tests/unit/fixtures/rotations.yaml. Every expected value is worked
 * out by hand below from POV-Ray's rotations: rotate_y(a) takes x to
 * <cos a, 0, -sin a> and z to <sin a, 0, cos a>; rotate_x(a) takes y to
 * <0, cos a, sin a>; rotate_z(a) takes x to <cos a, sin a, 0> and y to
 * <-sin a, cos a, 0>.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "near.h"

#include "../../generator/base/diag.h"
#include "../../generator/eval/pose.h"
#include "../../generator/load/choreo.h"
#include "../../generator/model.h"

#include "fixture.h"

#define TOL 1e-12

static const double r2 = 0.70710678118654752440; /* sin 45 = cos 45 */
static const double pi = 3.14159265358979323846;

FIXTURE_GROUP("tests/unit/fixtures/rotations.yaml")

/* The world matrix of the first bone of the character named `name`. */
static affine bone_world(const char *name)
{
	return p->world[fixture_first_bone(m, name)];
}

static void assert_rows(affine a, const double want[3][3], double tol)
{
	for (int r = 0; r < 3; r++)
		for (int c = 0; c < 3; c++)
			assert_near(a.m[r][c], want[r][c], tol);
}

static vec3 end_at(const char *name, double frame, vec3 extent)
{
	pose_frame(p, frame);
	return affine_apply(bone_world(name), extent);
}

/*
 * [{swivel: 90}, {roll: 90}] in 10 frames. Halfway, swivel 45 then roll 45:
 * x -> <c, s, 0> -> c <c, 0, -s> + s <0, 1, 0> = <1/2, r2, -1/2>;
 * y -> <-s, c, 0> -> <-1/2, r2, 1/2>; z -> <s, 0, c> = <r2, 0, r2>.
 * The bone's end, -y, is <1/2, -r2, -1/2>. The path ends at <0, 0, -1>, where
 * one triple (tilt -90) also ends, but tilt -90 passes <0, -r2, -r2> halfway:
 * the arm swings out sideways, then round, which no one triple moving
 * linearly does.
 */
static void two_triples_halfway(void **state)
{
	(void)state;
	pose_frame(p, 5);
	const double want[3][3] = {{0.5, r2, -0.5}, {-0.5, r2, 0.5}, {r2, 0, r2}};
	assert_rows(bone_world("shoulder"), want, TOL);
	vec3 end = end_at("shoulder", 10, vec3_make(0, -1, 0));
	assert_vec_near(end, 0, 0, -1, TOL);
	vec3 start = end_at("shoulder", 0, vec3_make(0, -1, 0));
	assert_vec_near(start, 0, -1, 0, TOL);
}

/* The second triple's roll goes from 90 to 0 while the first's swivel 90
 * stays: swivel 90 takes the end -y to +x; at frame 5 roll 45 takes it on
 * to <c, 0, -s>. */
static void later_triple_keeps_the_first(void **state)
{
	(void)state;
	vec3 halfway = end_at("kept", 5, vec3_make(0, -1, 0));
	assert_vec_near(halfway, r2, 0, -r2, TOL);
	vec3 end = end_at("kept", 10, vec3_make(0, -1, 0));
	assert_vec_near(end, 1, 0, 0, TOL);
}

/* tilt 90, roll 90, swivel 90: x stays, then goes to -z, stays; y goes to z,
 * then to x, then to y; z goes to -y, stays, then goes to +x (swivel 90
 * takes y to -x). */
static void three_triples(void **state)
{
	(void)state;
	pose_frame(p, 0);
	const double want[3][3] = {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}};
	assert_rows(bone_world("three"), want, TOL);
}

/* rotate: [{swivel: 90}, {roll: 90}]: x -> y -> y, y -> -x -> z,
 * z -> z -> x; the end -y is <0, 0, -1>. */
static void rest_rotate_list(void **state)
{
	(void)state;
	pose_frame(p, 3);
	const double want[3][3] = {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}};
	assert_rows(bone_world("rest_list"), want, TOL);
}

/* roll 170 to -170 in 4 frames: roll 175 at frame 1 (x goes to
 * <cos 175, 0, -sin 175>), 180 at 2, 185 at 3; -170 exactly at 4. */
static void slerp_takes_the_shorter_arc(void **state)
{
	(void)state;
	vec3 x = vec3_make(1, 0, 0);
	vec3 f0 = end_at("slerp_roll", 0, x);
	assert_vec_near(f0, cos(170 * pi / 180), 0, -sin(170 * pi / 180), TOL);
	vec3 f1 = end_at("slerp_roll", 1, x);
	assert_vec_near(f1, -0.99619469809174553, 0, -0.08715574274765817, TOL);
	vec3 f2 = end_at("slerp_roll", 2, x);
	assert_vec_near(f2, -1, 0, 0, TOL);
	vec3 f3 = end_at("slerp_roll", 3, x);
	assert_vec_near(f3, -0.99619469809174553, 0, 0.08715574274765817, TOL);
	pose_frame(p, 4);
	affine at_end = bone_world("slerp_roll");
	affine target = affine_rotate_y(-170);
	for (int r = 0; r < 4; r++)
		for (int c = 0; c < 3; c++)
			assert_true(at_end.m[r][c] == target.m[r][c]);
}

/* Fully eased, u = 1/4 gives u' = 0.15625: roll 170 + 20 u' = 173.125. */
static void slerp_at_the_eased_u(void **state)
{
	(void)state;
	double a = 173.125 * pi / 180;
	vec3 f1 = end_at("slerp_eased", 1, vec3_make(1, 0, 0));
	assert_vec_near(f1, cos(a), 0, -sin(a), TOL);
}

/*
 * From swivel 90 then roll 90 (x -> y, y -> z, z -> x: 120 degrees about
 * n = <1,1,1>/sqrt 3) to rest. Halfway by slerp: 60 degrees about n, so by
 * Rodrigues x -> x/2 + (n x x) sqrt(3)/2 + n (n.x) / 2 = <2/3, 2/3, -1/3>.
 * Channel by channel, halfway is swivel 45 then roll 45: <1/2, r2, -1/2>.
 */
static void slerp_of_two_triples(void **state)
{
	(void)state;
	vec3 x = vec3_make(1, 0, 0);
	vec3 start = end_at("slerp_two", 0, x);
	assert_vec_near(start, 0, 1, 0, TOL);
	vec3 slerped = end_at("slerp_two", 1, x);
	assert_vec_near(slerped, 2.0 / 3, 2.0 / 3, -1.0 / 3, TOL);
	vec3 euler = end_at("euler_two", 1, x);
	assert_vec_near(euler, 0.5, r2, -0.5, TOL);
	vec3 end = end_at("slerp_two", 2, x);
	assert_vec_near(end, 1, 0, 0, 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(two_triples_halfway),
		cmocka_unit_test(later_triple_keeps_the_first),
		cmocka_unit_test(three_triples),
		cmocka_unit_test(rest_rotate_list),
		cmocka_unit_test(slerp_takes_the_shorter_arc),
		cmocka_unit_test(slerp_at_the_eased_u),
		cmocka_unit_test(slerp_of_two_triples),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
