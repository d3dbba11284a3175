#include "pin.h"

#include <math.h>

/* The thresholds of choreo(5) "A pin" */
#define TOO_SHORT 1e-9
#define SAME_DIRECTION 1e-12

static const double pi = 3.14159265358979323846;

static vec3 unit(vec3 v)
{
	return vec3_scale(v, 1 / vec3_length(v));
}

/* The part of v perpendicular to the unit u. */
static vec3 perpendicular(vec3 v, vec3 u)
{
	return vec3_sub(v, vec3_scale(u, vec3_dot(v, u)));
}

static bool within(vec3 a, vec3 b, double tolerance)
{
	return vec3_length(vec3_sub(a, b)) < tolerance;
}

arc arc_between(vec3 a, vec3 b)
{
	arc r = {{0, 1, 0}, 0};
	if (within(a, b, SAME_DIRECTION))
		return r;
	if (within(a, vec3_scale(b, -1), SAME_DIRECTION)) {
		vec3 x = {1, 0, 0}, z = {0, 0, 1};
		bool along_x = within(a, x, SAME_DIRECTION) ||
			       within(a, vec3_scale(x, -1), SAME_DIRECTION);
		r.axis = unit(vec3_cross(a, along_x ? z : x));
		r.angle = 180;
		return r;
	}
	vec3 n = vec3_cross(a, b);
	r.axis = unit(n);
	r.angle = atan2(vec3_length(n), vec3_dot(a, b)) * 180 / pi;
	return r;
}

quat arc_part(arc r, double w)
{
	double half = w * r.angle * pi / 360;
	double s = sin(half);
	quat q = {cos(half), s * r.axis.x, s * r.axis.y, s * r.axis.z};
	return q;
}

bool pin_two_bone(vec3 p0, vec3 m, vec3 e, vec3 target, vec3 pole, two_bone_turns *out)
{
	double l1 = vec3_length(vec3_sub(m, p0));
	double l2 = vec3_length(vec3_sub(e, m));
	double reach = vec3_length(vec3_sub(target, p0));
	if (l1 < TOO_SHORT || l2 < TOO_SHORT || reach < TOO_SHORT)
		return false;
	vec3 u = vec3_scale(vec3_sub(target, p0), 1 / reach);
	double d = fmin(fmax(reach, fabs(l1 - l2)), l1 + l2);
	vec3 v = perpendicular(vec3_sub(pole, p0), u);
	if (vec3_length(v) < TOO_SHORT)
		v = perpendicular(vec3_sub(m, p0), u);
	if (vec3_length(v) < TOO_SHORT)
		return false;
	v = unit(v);
	double c = (l1 * l1 + d * d - l2 * l2) / (2 * l1 * d);
	c = fmin(fmax(c, -1), 1);
	double s = sqrt(1 - c * c);
	out->middle = vec3_add(
		p0, vec3_scale(vec3_add(vec3_scale(u, c), vec3_scale(v, s)), l1));
	out->end = vec3_add(p0, vec3_scale(u, d));
	out->a = arc_between(unit(vec3_sub(m, p0)), unit(vec3_sub(out->middle, p0)));
	affine qa = quat_to_affine(arc_part(out->a, 1)); /* no translation */
	vec3 forearm = affine_apply(qa, vec3_sub(e, m));
	out->b = arc_between(unit(forearm), unit(vec3_sub(out->end, out->middle)));
	return true;
}

bool pin_aim(vec3 axis, vec3 pivot, vec3 target, arc *out)
{
	vec3 to = vec3_sub(target, pivot);
	if (vec3_length(to) < TOO_SHORT || vec3_length(axis) < TOO_SHORT)
		return false;
	*out = arc_between(unit(axis), unit(to));
	return true;
}

void turn_bones(affine *world, size_t first, size_t end, quat q, vec3 center)
{
	affine turn = quat_to_affine(q);
	vec3 moved = affine_apply(turn, center);
	turn.m[3][0] = center.x - moved.x;
	turn.m[3][1] = center.y - moved.y;
	turn.m[3][2] = center.z - moved.z;
	for (size_t i = first; i < end; i++)
		world[i] = affine_then(world[i], turn);
}

static vec3 pivot_of(const affine *a)
{
	return vec3_make(a->m[3][0], a->m[3][1], a->m[3][2]);
}

/* The linear part of a frame applied to a direction. */
static vec3 direction_of(const affine *a, vec3 d)
{
	return vec3_sub(affine_apply(*a, d), pivot_of(a));
}

static quat quat_inverse(quat q)
{
	quat r = {q.w, -q.x, -q.y, -q.z};
	return r;
}

/* With keep: each child of B, and its descendants, given back the world
 * rotation it had before `turned` (its pivot stays where B carries it). */
static void keep_children(const character *ch, affine *world, const pin *pn, quat turned)
{
	quat back = quat_inverse(turned);
	size_t i = pn->bone + 1;
	while (i < pn->bone_end) {
		size_t next = i + 1;
		while (next < pn->bone_end && ch->bones[next].parent != (int)pn->bone)
			next++;
		turn_bones(world, i, next, back, pivot_of(&world[i]));
		i = next;
	}
}

static void two_bone(const character *ch, affine *world, const pin *pn, vec3 target,
		     const vec3 *pole, double w)
{
	const affine *a = &world[pn->parent], *b = &world[pn->bone];
	vec3 p0 = pivot_of(a), m = pivot_of(b);
	vec3 e = affine_apply(*b, ch->bones[pn->bone].bone->extent);
	two_bone_turns t;
	if (!pin_two_bone(p0, m, e, target, pole ? *pole : m, &t))
		return;
	quat qa = arc_part(t.a, w), qb = arc_part(t.b, w);
	turn_bones(world, pn->parent, pn->parent_end, qa, p0);
	turn_bones(world, pn->bone, pn->bone_end, qb, pivot_of(&world[pn->bone]));
	if (pn->keep)
		keep_children(ch, world, pn, quat_then(qa, qb));
}

static void aim(affine *world, const pin *pn, vec3 target, double w)
{
	const affine *b = &world[pn->bone];
	arc r;
	if (!pin_aim(direction_of(b, pn->aim), pivot_of(b), target, &r))
		return;
	turn_bones(world, pn->bone, pn->bone_end, arc_part(r, w), pivot_of(b));
}

void pin_character(const character *ch, double frame, affine *world,
		   const tracked_world *tracked)
{
	for (size_t i = 0; i < ch->pin_count; i++) {
		const pin *pn = &ch->pins[i];
		vec3 target = track_points_at(&pn->target, frame, tracked_point, tracked);
		double w = track_at(&pn->weight, frame).x;
		if (pn->aims) {
			aim(world, pn, target, w);
			continue;
		}
		vec3 pole;
		if (pn->has_pole)
			pole = track_points_at(&pn->pole, frame, tracked_point, tracked);
		two_bone(ch, world, pn, target, pn->has_pole ? &pole : NULL, w);
	}
}
