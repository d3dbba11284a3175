#include "view.h"

#include <assert.h>
#include <math.h>
#include <string.h>

static const char *const names[] = {"front", "back", "left", "right", "top", "bottom"};

bool view_side_named(const char *name, view_side *out)
{
	for (int i = 0; i < 6; i++) {
		if (strcmp(name, names[i]) == 0) {
			*out = (view_side)i;
			assert(*out <= VIEW_BOTTOM);
			return true;
		}
	}
	return false;
}

static void grow(box *b, vec3 p, double margin)
{
	vec3 lo = vec3_sub(p, vec3_make(margin, margin, margin));
	vec3 hi = vec3_add(p, vec3_make(margin, margin, margin));
	if (b->empty) {
		b->lo = lo;
		b->hi = hi;
		b->empty = false;
		return;
	}
	b->lo = vec3_make(fmin(b->lo.x, lo.x), fmin(b->lo.y, lo.y), fmin(b->lo.z, lo.z));
	b->hi = vec3_make(fmax(b->hi.x, hi.x), fmax(b->hi.y, hi.y), fmax(b->hi.z, hi.z));
}

/* Shape space is the unit segment of radius 1: its ends, widened by the
 * longer of the images of the x and z unit vectors. */
static void grow_by_shape(box *b, const affine *s)
{
	vec3 pivot = vec3_make(s->m[3][0], s->m[3][1], s->m[3][2]);
	vec3 end = affine_apply(*s, vec3_make(0, 1, 0));
	double rx = vec3_length(vec3_make(s->m[0][0], s->m[0][1], s->m[0][2]));
	double rz = vec3_length(vec3_make(s->m[2][0], s->m[2][1], s->m[2][2]));
	double r = fmax(rx, rz);
	grow(b, pivot, r);
	grow(b, end, r);
}

/* A prop's origin, widened by the longest image of its unit axes (its
 * shape's own size is not known here). */
static void grow_by_prop(box *b, const affine *a)
{
	double r = 0;
	for (int row = 0; row < 3; row++)
		r = fmax(r, vec3_length(
				    vec3_make(a->m[row][0], a->m[row][1], a->m[row][2])));
	grow(b, vec3_make(a->m[3][0], a->m[3][1], a->m[3][2]), r);
}

box view_bounds(pose *p)
{
	box b = {{0, 0, 0}, {0, 0, 0}, true};
	for (long f = 0; f < p->model->frames; f++) {
		pose_frame(p, (double)f);
		for (size_t i = 0; i < p->model->drawn_count; i++)
			grow_by_shape(&b, &p->shapes[i]);
		for (size_t i = 0; i < p->model->prop_count; i++)
			grow_by_prop(&b, &p->props[i]);
	}
	return b;
}

const char *view_side_name(view_side side)
{
	assert(side >= VIEW_FRONT && side <= VIEW_BOTTOM);
	return names[side];
}

const char *view_looks_along(view_side side)
{
	static const char *const along[] = {
		"from -z, looking along +z", "from +z, looking along -z",
		"from -x, looking along +x", "from +x, looking along -x",
		"from +y, looking down -y",  "from -y, looking up +y"};
	assert(side >= VIEW_FRONT && side <= VIEW_BOTTOM);
	return along[side];
}

/* The camera sits 2 box diagonals out; 10% of margin around the box. */
ortho_camera view_camera(view_side side, box b)
{
	static const vec3 from[6] = {{0, 0, -1}, {0, 0, 1}, {-1, 0, 0},
				     {1, 0, 0},	 {0, 1, 0}, {0, -1, 0}};
	assert(side >= VIEW_FRONT && side <= VIEW_BOTTOM);
	assert(b.empty || (b.lo.x <= b.hi.x && b.lo.y <= b.hi.y && b.lo.z <= b.hi.z));
	vec3 size = b.empty ? vec3_make(1, 1, 1) : vec3_sub(b.hi, b.lo);
	vec3 center = b.empty ? vec3_make(0, 0, 0) : vec3_lerp(b.lo, b.hi, 0.5);
	double across, upward;
	switch (side) {
	case VIEW_FRONT:
	case VIEW_BACK:
		across = size.x;
		upward = size.y;
		break;
	case VIEW_LEFT:
	case VIEW_RIGHT:
		across = size.z;
		upward = size.y;
		break;
	default:
		across = size.x;
		upward = size.z;
		break;
	}
	ortho_camera c;
	double distance = 2 * vec3_length(size) + 1;
	c.look_at = center;
	c.location = vec3_add(center, vec3_scale(from[side], distance));
	c.sky = side == VIEW_TOP || side == VIEW_BOTTOM ? vec3_make(0, 0, 1)
							: vec3_make(0, 1, 0);
	/* a box flat in this view still shows: the other side sets the size;
	 * one that is a point shows a unit square */
	if (across <= 0 && upward <= 0)
		across = upward = 1 / 1.1;
	c.across = across * 1.1;
	c.upward = upward * 1.1;
	return c;
}
