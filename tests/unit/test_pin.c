/*
 * pins (choreo(5) "A pin"), the solvers and their application to world frames, against
 * numbers worked out by hand.
 *
 * The arm of most cases: the shoulder p0 at the origin, the elbow m at
 * (1, 0, 0), the hand e at (1, 1, 0): two bones of length 1 at a right angle.
 * Reaching T = (0, 1, 0), at distance d = 1 from the shoulder: cos α =
 * (1 + 1 - 1) / 2 = 1/2, α = 60 degrees, the triangle equilateral (the elbow
 * angle 60 degrees); the pole defaults to the elbow, so v = +x and the new
 * elbow is m' = (cos 60, sin 60) along (u, v) = (√3/2, 1/2, 0). A turns 30
 * degrees about +z (from +x to m'), then B another 30 degrees about +z (from
 * (-1/2, √3/2, 0), its direction after A's turn, to e' - m' = (-√3/2, 1/2, 0)).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "near.h"

#include "../../generator/eval/pin.h"

#define TOL 1e-12

static const double root3 = 1.7320508075688772;

static vec3 v3(double x, double y, double z)
{
	return vec3_make(x, y, z);
}

static vec3 turned(arc r, double w, vec3 p)
{
	return affine_apply(quat_to_affine(arc_part(r, w)), p);
}

static void right_angle_arm_reaches_at_distance_one(void **state)
{
	(void)state;
	two_bone_turns t;
	assert_true(pin_two_bone(v3(0, 0, 0), v3(1, 0, 0), v3(1, 1, 0), v3(0, 1, 0),
				 v3(1, 0, 0), &t));
	assert_vec_near(t.middle, root3 / 2, 0.5, 0, TOL);
	assert_vec_near(t.end, 0, 1, 0, TOL);
	assert_near(t.a.angle, 30, 1e-10);
	assert_vec_near(t.a.axis, 0, 0, 1, TOL);
	assert_near(t.b.angle, 30, 1e-10);
	assert_vec_near(t.b.axis, 0, 0, 1, TOL);
	/* the elbow angle: between m' - p0 reversed and e' - m', 60 degrees */
	vec3 upper = vec3_sub(v3(0, 0, 0), t.middle), fore = vec3_sub(t.end, t.middle);
	assert_near(vec3_dot(upper, fore), 0.5, TOL);
	/* the turns carry the bones there */
	vec3 elbow = turned(t.a, 1, v3(1, 0, 0));
	assert_vec_near(elbow, root3 / 2, 0.5, 0, TOL);
	vec3 hand = vec3_add(elbow, turned(t.b, 1, turned(t.a, 1, v3(0, 1, 0))));
	assert_vec_near(hand, 0, 1, 0, TOL);
}

static void out_of_reach_points_at_the_target(void **state)
{
	(void)state;
	two_bone_turns t;
	/* d = 5 clamped to l1 + l2 = 2: cos α = 1, the arm straight along +y */
	assert_true(pin_two_bone(v3(0, 0, 0), v3(1, 0, 0), v3(1, 1, 0), v3(0, 5, 0),
				 v3(1, 0, 0), &t));
	assert_vec_near(t.middle, 0, 1, 0, TOL);
	assert_vec_near(t.end, 0, 2, 0, TOL);
	assert_near(t.a.angle, 90, 1e-10);
	assert_near(t.b.angle, 90, 1e-10);
	/* too close: d = 0.1 clamped to |l1 - l2| = 0.5 (l2 = 0.5), folded */
	assert_true(pin_two_bone(v3(0, 0, 0), v3(1, 0, 0), v3(1, 0.5, 0), v3(0, 0.1, 0),
				 v3(1, 0, 0), &t));
	assert_vec_near(t.middle, 0, 1, 0, TOL);
	assert_vec_near(t.end, 0, 0.5, 0, TOL);
}

static void the_pole_picks_the_side(void **state)
{
	(void)state;
	two_bone_turns t;
	/* the pole at -x: v = -x, the elbow bends to that side */
	assert_true(pin_two_bone(v3(0, 0, 0), v3(1, 0, 0), v3(1, 1, 0), v3(0, 1, 0),
				 v3(-1, 0.5, 0), &t));
	assert_vec_near(t.middle, -root3 / 2, 0.5, 0, TOL);
	assert_vec_near(t.end, 0, 1, 0, TOL);
	/* a pole on the line to the target falls back to the elbow's side */
	assert_true(pin_two_bone(v3(0, 0, 0), v3(1, 0, 0), v3(1, 1, 0), v3(0, 1, 0),
				 v3(0, 7, 0), &t));
	assert_vec_near(t.middle, root3 / 2, 0.5, 0, TOL);
	/* the pole out of the arm's plane: the elbow goes to +z */
	assert_true(pin_two_bone(v3(0, 0, 0), v3(1, 0, 0), v3(1, 1, 0), v3(0, 1, 0),
				 v3(0, 3, 2), &t));
	assert_vec_near(t.middle, 0, 0.5, root3 / 2, TOL);
}

static void degenerate_cases_do_nothing(void **state)
{
	(void)state;
	two_bone_turns t;
	/* the target on the shoulder */
	assert_false(pin_two_bone(v3(0, 0, 0), v3(1, 0, 0), v3(1, 1, 0), v3(0, 0, 1e-10),
				  v3(1, 0, 0), &t));
	/* a bone of zero length */
	assert_false(pin_two_bone(v3(0, 0, 0), v3(0, 0, 0), v3(1, 1, 0), v3(0, 1, 0),
				  v3(1, 0, 0), &t));
	assert_false(pin_two_bone(v3(0, 0, 0), v3(1, 0, 0), v3(1, 0, 1e-10), v3(0, 1, 0),
				  v3(1, 0, 0), &t));
	/* a straight arm along the target's line, the pole on it too */
	assert_false(pin_two_bone(v3(0, 0, 0), v3(0, 1, 0), v3(0, 2, 0), v3(0, 1.5, 0),
				  v3(0, 1, 0), &t));
	arc r;
	assert_false(pin_aim(v3(0, 0, 1), v3(1, 1, 1), v3(1, 1, 1 + 1e-10), &r));
	assert_false(pin_aim(v3(0, 0, 1e-10), v3(0, 0, 0), v3(1, 0, 0), &r));
}

static void shortest_arcs(void **state)
{
	(void)state;
	arc r = arc_between(v3(1, 0, 0), v3(0, 1, 0));
	assert_vec_near(r.axis, 0, 0, 1, TOL);
	assert_near(r.angle, 90, 1e-10);
	vec3 p = turned(r, 1, v3(1, 0, 0));
	assert_vec_near(p, 0, 1, 0, TOL);
	/* within 1e-12: no turn */
	r = arc_between(v3(0, 1, 0), v3(1e-13, 1, 0));
	assert_near(r.angle, 0, 0);
	/* opposite: 180 degrees about a × x, or a × z along ±x */
	r = arc_between(v3(0, 1, 0), v3(0, -1, 0));
	assert_vec_near(r.axis, 0, 0, -1, TOL);
	assert_near(r.angle, 180, 0);
	r = arc_between(v3(-1, 0, 0), v3(1, 0, 0));
	assert_vec_near(r.axis, 0, 1, 0, TOL);
	p = turned(r, 1, v3(-1, 0, 0));
	assert_vec_near(p, 1, 0, 0, TOL);
	/* half of it: 90 degrees about the same axis */
	p = turned(r, 0.5, v3(-1, 0, 0));
	assert_vec_near(p, 0, 0, 1, TOL);
}

static void aim_turns_the_axis_to_the_target(void **state)
{
	(void)state;
	arc r;
	/* +z toward (1, 0, 1) from the origin: 45 degrees about +y */
	assert_true(pin_aim(v3(0, 0, 2), v3(0, 0, 0), v3(1, 0, 1), &r));
	assert_vec_near(r.axis, 0, 1, 0, TOL);
	assert_near(r.angle, 45, 1e-10);
	vec3 p = turned(r, 1, v3(0, 0, 1));
	assert_vec_near(p, sqrt(0.5), 0, sqrt(0.5), TOL);
}

/*
 * The arm as a character: A (pivot origin, extent +x), B (extent +y), and a
 * hand C hanging from B's end (extent +x 0.2), world frames at rest.
 */
static bone arm_bones[3];
static character_bone arm_character_bones[3];
static track_key target_key, weight_key, pole_key;
static pin arm_pin;
static character arm;
static affine world[3];

static void arm_at_rest(vec3 target, double weight, bool keep)
{
	vec3 extents[3] = {{1, 0, 0}, {0, 1, 0}, {0.2, 0, 0}};
	for (int i = 0; i < 3; i++) {
		arm_bones[i] = (bone){.name = "b", .parent = i - 1, .extent = extents[i]};
		arm_bones[i].to_bone = affine_identity();
		arm_character_bones[i] = (character_bone){&arm_bones[i], i - 1, 0, true};
	}
	world[0] = affine_identity();
	world[1] = affine_translate(v3(1, 0, 0));
	world[2] = affine_translate(v3(1, 1, 0));
	target_key = (track_key){0, {0, 0}, target, NULL};
	weight_key = (track_key){0, {0, 0}, {weight, 0, 0}, NULL};
	arm_pin = (pin){
		.bone = 1, .bone_end = 3, .parent = 0, .parent_end = 3, .keep = keep};
	arm_pin.target = (track){.keys = &target_key, .count = 1};
	arm_pin.weight = (track){.keys = &weight_key, .count = 1};
	arm_pin.pole = (track){.keys = &pole_key, .count = 1};
	arm = (character){.name = "arm",
			  .bones = arm_character_bones,
			  .bone_count = 3,
			  .drawn_count = 3,
			  .pins = &arm_pin,
			  .pin_count = 1};
}

static vec3 end_of(int i)
{
	return affine_apply(world[i], arm_bones[i].extent);
}

static void pin_applied_to_world_frames(void **state)
{
	(void)state;
	arm_at_rest(v3(0, 1, 0), 1, false);
	tracked_world tw = {NULL, world, NULL};
	pin_character(&arm, 0, world, &tw);
	vec3 hand = end_of(1), elbow = end_of(0);
	assert_vec_near(elbow, root3 / 2, 0.5, 0, TOL);
	assert_vec_near(hand, 0, 1, 0, TOL);
	/* C rides along: its +x turned 60 degrees, its end 0.2 along (1/2, √3/2) */
	vec3 c_end = end_of(2);
	assert_vec_near(c_end, 0.1, 1 + 0.1 * root3, 0, TOL);
}

static void keep_gives_the_children_their_rotation_back(void **state)
{
	(void)state;
	arm_at_rest(v3(0, 1, 0), 1, true);
	tracked_world tw = {NULL, world, NULL};
	pin_character(&arm, 0, world, &tw);
	/* C's pivot at B's new end, its frame as before: +x still +x */
	assert_vec_near(end_of(1), 0, 1, 0, TOL);
	assert_near(world[2].m[3][0], 0, TOL);
	assert_near(world[2].m[3][1], 1, TOL);
	assert_vec_near(end_of(2), 0.2, 1, 0, TOL);
	assert_near(world[2].m[0][0], 1, TOL);
	assert_near(world[2].m[1][1], 1, TOL);
}

static void weight_zero_and_half(void **state)
{
	(void)state;
	arm_at_rest(v3(0, 1, 0), 0, true);
	tracked_world tw = {NULL, world, NULL};
	pin_character(&arm, 0, world, &tw);
	assert_vec_near(end_of(1), 1, 1, 0, 0);
	assert_vec_near(end_of(0), 1, 0, 0, 0);
	/* w = 1/2: A by 15 degrees, then B by 15 degrees about its new pivot:
	 * B's direction +y turned 30 degrees, (-1/2, √3/2) */
	arm_at_rest(v3(0, 1, 0), 0.5, false);
	pin_character(&arm, 0, world, &tw);
	double c = cos(15 * 3.14159265358979323846 / 180);
	double s = sin(15 * 3.14159265358979323846 / 180);
	assert_vec_near(end_of(0), c, s, 0, TOL);
	assert_vec_near(end_of(1), c - 0.5, s + root3 / 2, 0, TOL);
}

static void aim_pin_turns_the_bone_about_its_pivot(void **state)
{
	(void)state;
	arm_at_rest(v3(1, 2, 0), 1, false);
	/* aim B's +y at (1, 2, 0)... from its pivot (1, 0, 0): already there;
	 * aim its +x instead: 90 degrees about +z */
	arm_pin.aims = true;
	arm_pin.aim = v3(1, 0, 0);
	tracked_world tw = {NULL, world, NULL};
	pin_character(&arm, 0, world, &tw);
	assert_vec_near(end_of(0), 1, 0, 0, 0); /* A untouched */
	assert_near(world[1].m[3][0], 1, TOL);	/* the pivot stays */
	vec3 x_axis = vec3_sub(affine_apply(world[1], v3(1, 0, 0)), v3(1, 0, 0));
	assert_vec_near(x_axis, 0, 1, 0, TOL);
	/* the child carried: its pivot at B's end, (1, 0, 0) + (-1, 0, 0) */
	assert_near(world[2].m[3][0], 0, TOL);
	assert_near(world[2].m[3][1], 0, TOL);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(right_angle_arm_reaches_at_distance_one),
		cmocka_unit_test(out_of_reach_points_at_the_target),
		cmocka_unit_test(the_pole_picks_the_side),
		cmocka_unit_test(degenerate_cases_do_nothing),
		cmocka_unit_test(shortest_arcs),
		cmocka_unit_test(aim_turns_the_axis_to_the_target),
		cmocka_unit_test(pin_applied_to_world_frames),
		cmocka_unit_test(keep_gives_the_children_their_rotation_back),
		cmocka_unit_test(weight_zero_and_half),
		cmocka_unit_test(aim_pin_turns_the_bone_about_its_pivot),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
