/*
 * Check renderings: the box over a whole choreography, the ordinal cameras,
 * and the words that label a view. A camera gives the sides of the box as
 * seen from its side, with a tenth of margin; the scene text fits them to the
 * image it is rendered at (so no aspect enters here).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "near.h"

#include "../../generator/eval/view.h"
#include "../../generator/load/choreo.h"

#include "fixture.h"

static const box unit_box = {{-1, 0, 2}, {3, 2, 4}, false}; /* 4 x 2 x 2 */

static void side_names(void **state)
{
	(void)state;
	view_side v;
	assert_true(view_side_named("front", &v));
	assert_int_equal(v, VIEW_FRONT);
	assert_true(view_side_named("bottom", &v));
	assert_int_equal(v, VIEW_BOTTOM);
	assert_false(view_side_named("Front", &v));
	assert_false(view_side_named("side", &v));
}

/* choreo(1) "OPTIONS": front from -z, back +z, left -x, right +x, top +y, bottom -y. */
static void cameras_look_from_their_side(void **state)
{
	(void)state;
	static const struct {
		view_side side;
		double dx, dy, dz;
	} sides[] = {{VIEW_FRONT, 0, 0, -1}, {VIEW_BACK, 0, 0, 1},
		     {VIEW_LEFT, -1, 0, 0},  {VIEW_RIGHT, 1, 0, 0},
		     {VIEW_TOP, 0, 1, 0},    {VIEW_BOTTOM, 0, -1, 0}};
	for (size_t i = 0; i < 6; i++) {
		ortho_camera c = view_camera(sides[i].side, unit_box);
		assert_vec_near(c.look_at, 1, 1, 3, 1e-12);
		vec3 d = vec3_sub(c.location, c.look_at);
		double n = vec3_length(d);
		assert_true(n > vec3_length(vec3_make(4, 2, 2))); /* outside the box */
		assert_vec_near(vec3_scale(d, 1 / n), sides[i].dx, sides[i].dy,
				sides[i].dz, 1e-12);
		bool vertical = sides[i].dy != 0;
		assert_vec_near(c.sky, 0, vertical ? 0 : 1, vertical ? 1 : 0, 0);
	}
}

/* Each side sees two of the box's sides, each with a tenth of margin. */
static void cameras_frame_the_box(void **state)
{
	(void)state;
	/* front and back: x across (4), y upward (2) */
	ortho_camera c = view_camera(VIEW_FRONT, unit_box);
	assert_near(c.across, 4.4, 1e-12);
	assert_near(c.upward, 2.2, 1e-12);
	c = view_camera(VIEW_BACK, unit_box);
	assert_near(c.across, 4.4, 1e-12);
	/* left and right: z across (2), y upward (2) */
	c = view_camera(VIEW_LEFT, unit_box);
	assert_near(c.across, 2.2, 1e-12);
	assert_near(c.upward, 2.2, 1e-12);
	/* top and bottom: x across (4), z up the picture (2), sky +z */
	c = view_camera(VIEW_TOP, unit_box);
	assert_near(c.across, 4.4, 1e-12);
	assert_near(c.upward, 2.2, 1e-12);
	c = view_camera(VIEW_BOTTOM, unit_box);
	assert_near(c.upward, 2.2, 1e-12);
}

/* Two box diagonals and one unit out from the centre. */
static void cameras_stand_off_the_box(void **state)
{
	(void)state;
	double d = 2 * sqrt(16 + 4 + 4) + 1;
	ortho_camera c = view_camera(VIEW_RIGHT, unit_box);
	assert_vec_near(c.location, 1 + d, 1, 3, 1e-12);
	c = view_camera(VIEW_BOTTOM, unit_box);
	assert_vec_near(c.location, 1, 1 - d, 3, 1e-12);
}

static void empty_box_still_has_a_camera(void **state)
{
	(void)state;
	box none = {{0, 0, 0}, {0, 0, 0}, true}; /* no bone: a unit box */
	ortho_camera c = view_camera(VIEW_FRONT, none);
	assert_near(c.across, 1.1, 1e-12);
	assert_near(c.upward, 1.1, 1e-12);
	assert_vec_near(c.look_at, 0, 0, 0, 0);
}

/* A box flat in the view still shows: its other side sets the image's size
 * (the scene text's max() takes it), and a point shows a unit square. */
static void flat_boxes_still_show(void **state)
{
	(void)state;
	box flat = {{0, 0, 0}, {2, 0, 1}, false};
	ortho_camera c = view_camera(VIEW_FRONT, flat);
	assert_near(c.across, 2.2, 1e-12);
	assert_near(c.upward, 0, 0);
	box point = {{1, 1, 1}, {1, 1, 1}, false};
	c = view_camera(VIEW_LEFT, point);
	assert_near(c.across, 1, 1e-12);
	assert_near(c.upward, 1, 1e-12);
}

/* The words a check rendering's sheet shows: the world's axes, not a figure's
 * front. */
static void views_say_where_they_look(void **state)
{
	(void)state;
	assert_string_equal(view_side_name(VIEW_FRONT), "front");
	assert_string_equal(view_side_name(VIEW_BOTTOM), "bottom");
	assert_string_equal(view_looks_along(VIEW_FRONT), "from -z, looking along +z");
	assert_string_equal(view_looks_along(VIEW_BACK), "from +z, looking along -z");
	assert_string_equal(view_looks_along(VIEW_LEFT), "from -x, looking along +x");
	assert_string_equal(view_looks_along(VIEW_RIGHT), "from +x, looking along -x");
	assert_string_equal(view_looks_along(VIEW_TOP), "from +y, looking down -y");
	assert_string_equal(view_looks_along(VIEW_BOTTOM), "from -y, looking up +y");
	/* the names read back to their sides */
	for (int i = 0; i < 6; i++) {
		view_side v;
		assert_true(view_side_named(view_side_name((view_side)i), &v));
		assert_int_equal(v, i);
	}
}

/* Every pivot and end of every frame is inside, and the box is tight. */
static void bounds_hold_every_frame(void **state)
{
	(void)state;
	model *m = fixture_model("choreos/arm.yaml", NULL);
	pose *p = pose_new(m);
	box b = view_bounds(p);
	assert_false(b.empty);
	double touch_lo_x = 1e9, touch_hi_y = -1e9;
	for (long f = 0; f < m->frames; f++) {
		pose_frame(p, (double)f);
		for (size_t i = 0; i < m->drawn_count; i++) {
			const affine *s = &p->shapes[i];
			vec3 ends[2] = {affine_apply(*s, vec3_make(0, 0, 0)),
					affine_apply(*s, vec3_make(0, 1, 0))};
			for (int e = 0; e < 2; e++) {
				assert_true(ends[e].x >= b.lo.x && ends[e].x <= b.hi.x);
				assert_true(ends[e].y >= b.lo.y && ends[e].y <= b.hi.y);
				assert_true(ends[e].z >= b.lo.z && ends[e].z <= b.hi.z);
				if (ends[e].x < touch_lo_x)
					touch_lo_x = ends[e].x;
				if (ends[e].y > touch_hi_y)
					touch_hi_y = ends[e].y;
			}
		}
	}
	/* widened by the radii (0.06 and 0.05) and no more */
	assert_true(touch_lo_x - b.lo.x <= 0.06 + 1e-9);
	assert_true(b.hi.y - touch_hi_y <= 0.06 + 1e-9);
	/* the forearm ends at <1.5, 1.4, 0> from frame 20 on: radius 0.05 */
	assert_near(b.hi.y, 1.45, 1e-9);
	assert_near(b.hi.x, 2.06, 1e-9); /* the shoulder, radius 0.06 */
	fixture_free(m, p);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(side_names),
		cmocka_unit_test(cameras_look_from_their_side),
		cmocka_unit_test(cameras_frame_the_box),
		cmocka_unit_test(cameras_stand_off_the_box),
		cmocka_unit_test(empty_box_still_has_a_camera),
		cmocka_unit_test(flat_boxes_still_show),
		cmocka_unit_test(views_say_where_they_look),
		cmocka_unit_test(bounds_hold_every_frame),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
