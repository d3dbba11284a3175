/*
 * interpolate: spline (choreo(5) "TIMING"): between keys a field follows the cubic
 * Hermite curve through the keys' values, tangent m_i = (v_{i+1} - v_{i-1}) /
 * (f_{i+1} - f_{i-1}), one-sided at the ends; on [f_i, f_{i+1}] with h the
 * segment's frames and s the arriving key's eased u:
 *   h00 = 2s^3 - 3s^2 + 1, h10 = s^3 - 2s^2 + s, h01 = -2s^3 + 3s^2,
 *   h11 = s^3 - s^2;  v = h00 v_i + h10 h m_i + h01 v_{i+1} + h11 h m_{i+1}.
 * Tracked keys: each key's point at the frame being made, neighbours too;
 * the curve held inside its field's range.
 * Through the loader: `interpolate` on a camera, a light and a path; a
 * layer's weight stays linear. Every number is worked out in the comments.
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
#include "../../generator/eval/track.h"
#include "../../generator/load/choreo.h"
#include "../../generator/model.h"

#include "fixture.h"

#define TOL 1e-12

/*
 * Three keys (0, 0), (10, 10), (20, 0) on x; y and z are x times 2 and -1.
 * Tangents: m0 = (10 - 0) / 10 = 1 (one-sided), m1 = (0 - 0) / 20 = 0,
 * m2 = (0 - 10) / 10 = -1 (one-sided).
 */
static const track_key three_keys[] = {
	{0, {0, 0}, {0, 0, 0}, NULL},
	{10, {0, 0}, {10, 20, -10}, NULL},
	{20, {0, 0}, {0, 0, 0}, NULL},
};
static const track three = {three_keys, 3, true, -1e9, 1e9};

/*
 * Frame 5, s = 1/2: h10 = 1/8, h01 = 1/2, h11 = -1/8; v = 1/8 10 1 + 1/2 10
 * + 0 = 6.25 (linear: 5). Frame 2.5, s = 1/4: h10 = 1/64 - 1/8 + 1/4 =
 * 0.140625, h01 = -1/32 + 3/16 = 0.15625: v = 1.40625 + 1.5625 = 2.96875.
 * Frame 15 mirrors frame 5: h01 = 1/2 on v_2 = 0, h00 = 1/2 on 10, h11 h m2 =
 * -1/8 10 (-1): 5 + 1.25 = 6.25.
 */
static void through_three_keys(void **state)
{
	(void)state;
	assert_vec_near(track_at(&three, 5), 6.25, 12.5, -6.25, TOL);
	assert_vec_near(track_at(&three, 2.5), 2.96875, 5.9375, -2.96875, TOL);
	assert_vec_near(track_at(&three, 15), 6.25, 12.5, -6.25, TOL);
	assert_vec_near(track_at(&three, 17.5), 2.96875, 5.9375, -2.96875, TOL);
	/* at the keys, before the first and after the last: the values */
	assert_vec_near(track_at(&three, 10), 10, 20, -10, 0);
	assert_vec_near(track_at(&three, -3), 0, 0, 0, 0);
	assert_vec_near(track_at(&three, 25), 0, 0, 0, 0);
	/* no kink at the middle key: the slope is m1 = 0 from both sides */
	double e = 1e-4;
	double left = (track_at(&three, 10).x - track_at(&three, 10 - e).x) / e;
	double right = (track_at(&three, 10 + e).x - track_at(&three, 10).x) / e;
	assert_near(left, 0, 1e-3);
	assert_near(right, 0, 1e-3);
}

/*
 * Unequal spacing: (0, 0), (4, 8), (12, 0): m0 = 8 / 4 = 2, m1 = (0 - 0) /
 * 12 = 0, m2 = -8 / 8 = -1. Frame 8 is s = 1/2 of h = 8: h00 8 + h11 8 m2 =
 * 4 + (-1/8) 8 (-1) = 5. Frame 2, s = 1/2 of h = 4: h10 4 m0 + h01 8 =
 * 1/8 4 2 + 4 = 5.
 */
static void unequal_spacing(void **state)
{
	(void)state;
	static const track_key keys[] = {
		{0, {0, 0}, {0, 0, 0}, NULL},
		{4, {0, 0}, {8, 0, 0}, NULL},
		{12, {0, 0}, {0, 0, 0}, NULL},
	};
	const track t = {keys, 3, true, -1e9, 1e9};
	assert_near(track_at(&t, 8).x, 5, TOL);
	assert_near(track_at(&t, 2).x, 5, TOL);
}

/*
 * The ends' tangents are one-sided: with two keys (0, 0) and (10, 10), m0 =
 * m1 = 1 and the curve is the straight line itself: 10 (h10 + h01 + h11) =
 * 10 s.
 */
static void ends_tangents(void **state)
{
	(void)state;
	static const track_key keys[] = {
		{0, {0, 0}, {0, 0, 0}, NULL},
		{10, {0, 0}, {10, 0, 0}, NULL},
	};
	const track t = {keys, 2, true, -1e9, 1e9};
	for (double f = 0; f <= 10; f += 0.5)
		assert_near(track_at(&t, f).x, f, TOL);
}

/*
 * The arriving key's ease applies to s: key 10 with ease 1 at u = 1/4 gives
 * s = 3/16 - 2/64 = 0.15625; s^2 = 0.0244140625, s^3 = 0.003814697265625;
 * h10 = 0.111236572265625, h01 = 0.06561279296875, h11 on m1 = 0: v = 10 h10
 * + 10 h01 = 1.76849365234375.
 */
static void ease_applies_to_s(void **state)
{
	(void)state;
	static const track_key keys[] = {
		{0, {0, 0}, {0, 0, 0}, NULL},
		{10, {1, 1}, {10, 0, 0}, NULL},
		{20, {0, 0}, {0, 0, 0}, NULL},
	};
	const track t = {keys, 3, true, -1e9, 1e9};
	assert_near(track_at(&t, 2.5).x, 1.76849365234375, TOL);
	assert_near(track_at(&t, 5).x, 6.25, TOL); /* s(1/2) = 1/2 */
}

/* A key's point moved by the callback (a tracked key): key 2 at 10 instead of
 * 0 changes the tangent at key 1 to (10 - 0) / 20 = 1/2, so frame 5 is 6.25 +
 * h11 h m1 = 6.25 - 1/8 10 1/2 = 5.625; and the linear track does not ask
 * for the neighbour. */
static vec3 moved_point(const track_key *key, const void *context)
{
	const track_key *moved = context;
	return key == moved ? vec3_make(10, 0, 0) : key->value;
}

static void tracked_neighbour(void **state)
{
	(void)state;
	assert_near(track_points_at(&three, 5, moved_point, &three_keys[2]).x, 5.625,
		    TOL);
	const track straight = {three_keys, 3, false, -1e9, 1e9};
	assert_near(track_points_at(&straight, 5, moved_point, &three_keys[2]).x, 5, TOL);
}

/* Still segments: equal values and, with a spline, zero tangents. */
static void still_segments(void **state)
{
	(void)state;
	static const track_key keys[] = {
		{0, {0, 0}, {90, 0, 0}, NULL},	 {10, {0, 0}, {90, 0, 0}, NULL},
		{20, {0, 0}, {140, 0, 0}, NULL}, {30, {0, 0}, {140, 0, 0}, NULL},
		{40, {0, 0}, {140, 0, 0}, NULL},
	};
	const track lines = {keys, 5, false, -1e9, 1e9},
		    curve = {keys, 5, true, -1e9, 1e9};
	assert_true(track_segment_still(&lines, 0));
	assert_false(track_segment_still(&lines, 1));
	assert_true(track_segment_still(&lines, 2));
	/* m1 = (140 - 90) / 20: segment 0 moves, and so does segment 2 (m2 != 0) */
	assert_false(track_segment_still(&curve, 0));
	assert_false(track_segment_still(&curve, 2));
	assert_true(track_segment_still(&curve, 3));
	assert_true(track_at(&curve, 5).x < 90); /* swings back before it turns */
}

/*
 * A curve is held inside its field's range: (0, 0), (10, 10), (20, 10) on
 * [0, 10]: m1 = (10 - 0) / 20 = 1/2, m2 = 0 (one-sided), so on [10, 20] the
 * curve is 10 + h10 10 1/2 = 10.625 at s = 1/2 (h10 = 1/8): held at 10. The
 * same track on a wider range gives the curve itself.
 */
static void held_inside_the_range(void **state)
{
	(void)state;
	static const track_key keys[] = {
		{0, {0, 0}, {0, 0, 0}, NULL},
		{10, {0, 0}, {10, 0, 0}, NULL},
		{20, {0, 0}, {10, 0, 0}, NULL},
	};
	const track held = {keys, 3, true, 0, 10}, wide = {keys, 3, true, -1e9, 1e9};
	assert_near(track_at(&wide, 15).x, 10.625, TOL);
	assert_near(track_at(&held, 15).x, 10, 0);
	assert_near(track_at(&held, 5).x, track_at(&wide, 5).x,
		    0); /* inside: untouched */
}

/* ---- through the loader ---- */

FIXTURE_GROUP("tests/unit/fixtures/splines.yaml")

/* The camera's location keys (0, [0,1,-5]), (10, [10,1,-5]), (20, [0,1,-5])
 * are three_keys on x plus [0, 1, -5]: frame 5 at x 6.25. Its fov, given
 * by the keys too, curves; the light's location curves; a linear light not. */
static void loaded_splines(void **state)
{
	(void)state;
	assert_true(m->camera.location.spline);
	assert_true(m->camera.look_at.spline);
	pose_frame(p, 5);
	assert_vec_near(p->camera.location, 6.25, 1, -5, TOL);
	assert_true(m->lights[0].location.spline);
	assert_near(p->lights[0].location.x, 6.25, TOL);
	assert_false(m->lights[1].location.spline);
	assert_near(p->lights[1].location.x, 5, TOL);
	const character *c = &m->characters[0];
	assert_true(c->heading.spline);
	assert_near(track_at(&c->heading, 5).x, 6.25, TOL);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(through_three_keys),
		cmocka_unit_test(unequal_spacing),
		cmocka_unit_test(ends_tangents),
		cmocka_unit_test(ease_applies_to_s),
		cmocka_unit_test(tracked_neighbour),
		cmocka_unit_test(still_segments),
		cmocka_unit_test(held_inside_the_range),
		cmocka_unit_test(loaded_splines),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
