/* Check renderings: the box over a whole choreography and the ordinal cameras. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "near.h"

#include "../../generator/eval/view.h"
#include "../../generator/load/choreo.h"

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

/* SPEC 5: front from -z, back +z, left -x, right +x, top +y, bottom -y. */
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
		ortho_camera c = view_camera(sides[i].side, unit_box, 4.0 / 3.0);
		assert_vec_near(c.look_at, 1, 1, 3, 1e-12);
		vec3 d = vec3_sub(c.location, c.look_at);
		double n = vec3_length(d);
		assert_true(n > vec3_length(vec3_make(4, 2, 2))); /* outside the box */
		assert_vec_near(vec3_scale(d, 1 / n), sides[i].dx, sides[i].dy,
				sides[i].dz, 1e-12);
		bool vertical = sides[i].dy != 0;
		assert_vec_near(c.sky, 0, vertical ? 0 : 1, vertical ? 1 : 0, 0);
		assert_near(c.width / c.height, 4.0 / 3.0, 1e-12);
	}
}

/* The box fits with a tenth of margin on its tighter side. */
static void cameras_frame_the_box(void **state)
{
	(void)state;
	/* front: 4 wide, 2 high; at 4:3 the width decides: 4 * 1.1 */
	ortho_camera front = view_camera(VIEW_FRONT, unit_box, 4.0 / 3.0);
	assert_near(front.width, 4.4, 1e-12);
	assert_near(front.height, 3.3, 1e-12);
	/* left: 2 across (z), 2 high: the height decides: 2 * 1.1 */
	ortho_camera left = view_camera(VIEW_LEFT, unit_box, 4.0 / 3.0);
	assert_near(left.height, 2.2, 1e-12);
	assert_near(left.width, 2.2 * 4 / 3, 1e-12);
	/* top: 4 across (x), 2 up the picture (z) */
	ortho_camera top = view_camera(VIEW_TOP, unit_box, 1.0);
	assert_near(top.width, 4.4, 1e-12);
}

static void empty_box_still_has_a_camera(void **state)
{
	(void)state;
	box none = {{0, 0, 0}, {0, 0, 0}, true};
	ortho_camera c = view_camera(VIEW_FRONT, none, 2.0);
	assert_true(c.height > 0);
	assert_near(c.width, 2 * c.height, 1e-12);
}

/* Every pivot and end of every frame is inside, and the box is tight. */
static void bounds_hold_every_frame(void **state)
{
	(void)state;
	load_options o = {NULL, 0, "shapes", false};
	diag_list *d = diag_new();
	model *m = choreo_load("choreos/arm.yaml", &o, d);
	assert_non_null(m);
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
	pose_free(p);
	model_free(m);
	diag_free(d);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(side_names),
		cmocka_unit_test(cameras_look_from_their_side),
		cmocka_unit_test(cameras_frame_the_box),
		cmocka_unit_test(empty_box_still_has_a_camera),
		cmocka_unit_test(bounds_hold_every_frame),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
