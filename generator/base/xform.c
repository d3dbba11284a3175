#include "xform.h"

#include <math.h>
#include <stddef.h>

static const double pi = 3.14159265358979323846;

vec3 vec3_make(double x, double y, double z)
{
	vec3 v = {x, y, z};
	return v;
}

vec3 vec3_add(vec3 a, vec3 b)
{
	return vec3_make(a.x + b.x, a.y + b.y, a.z + b.z);
}

vec3 vec3_sub(vec3 a, vec3 b)
{
	return vec3_make(a.x - b.x, a.y - b.y, a.z - b.z);
}

vec3 vec3_scale(vec3 a, double s)
{
	return vec3_make(a.x * s, a.y * s, a.z * s);
}

vec3 vec3_lerp(vec3 a, vec3 b, double u)
{
	return vec3_make(a.x + (b.x - a.x) * u, a.y + (b.y - a.y) * u,
			 a.z + (b.z - a.z) * u);
}

double vec3_dot(vec3 a, vec3 b)
{
	return a.x * b.x + a.y * b.y + a.z * b.z;
}

vec3 vec3_cross(vec3 a, vec3 b)
{
	return vec3_make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z,
			 a.x * b.y - a.y * b.x);
}

const char *camera_degeneracy(vec3 location, vec3 look_at, vec3 sky)
{
	vec3 view = vec3_sub(look_at, location);
	if (fabs(view.x) < 1e-6 && fabs(view.y) < 1e-6 && fabs(view.z) < 1e-6)
		return "its location is its look_at";
	double sky_length = vec3_length(sky);
	if (!(sky_length >= 1e-6))
		return "its sky has no length";
	double sine = vec3_length(vec3_cross(view, sky)) /
		      (vec3_length(view) * sky_length);
	if (!(sine >= 1e-9))
		return "its sky is parallel to the view from location to look_at";
	return NULL;
}

double vec3_length(vec3 a)
{
	return sqrt(vec3_dot(a, a));
}

affine affine_identity(void)
{
	affine a = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}}};
	return a;
}

affine affine_scale(vec3 s)
{
	affine a = {{{s.x, 0, 0}, {0, s.y, 0}, {0, 0, s.z}, {0, 0, 0}}};
	return a;
}

affine affine_translate(vec3 t)
{
	affine a = affine_identity();
	a.m[3][0] = t.x;
	a.m[3][1] = t.y;
	a.m[3][2] = t.z;
	return a;
}

double atan_degrees(double x)
{
	return atan(x) * (180 / pi);
}

/* Exact values at multiples of 90 degrees keep text free of 6.1e-17 noise.
 * A whole number of quarters below 2^52 is one a long long holds exactly, and
 * its remainder by 4 has the sign of the quarters, as fmod's. */
static void cos_sin(double degrees, double *c, double *s)
{
	if (degrees == 0) { /* the usual roll, and what the quarters give it */
		*c = 1;
		*s = 0;
		return;
	}
	double quarters = degrees / 90.0;
	if (fabs(quarters) < 0x1p52 && quarters == (double)(long long)quarters) {
		static const double cosines[4] = {1, 0, -1, 0};
		long long q = (long long)quarters % 4;
		q = q < 0 ? q + 4 : q;
		*c = cosines[q];
		*s = cosines[(q + 3) % 4];
		return;
	}
	double r = degrees * (pi / 180.0);
	*c = cos(r);
	*s = sin(r);
}

/* The matrices below are POV-Ray's own (Compute_Rotation_Transform). */
affine affine_rotate_x(double degrees)
{
	double c, s;
	cos_sin(degrees, &c, &s);
	affine a = {{{1, 0, 0}, {0, c, s}, {0, -s, c}, {0, 0, 0}}};
	return a;
}

affine affine_rotate_y(double degrees)
{
	double c, s;
	cos_sin(degrees, &c, &s);
	affine a = {{{c, 0, -s}, {0, 1, 0}, {s, 0, c}, {0, 0, 0}}};
	return a;
}

affine affine_rotate_z(double degrees)
{
	double c, s;
	cos_sin(degrees, &c, &s);
	affine a = {{{c, s, 0}, {-s, c, 0}, {0, 0, 1}, {0, 0, 0}}};
	return a;
}

affine affine_rotate_xyz(vec3 degrees)
{
	return affine_then(
		affine_then(affine_rotate_x(degrees.x), affine_rotate_y(degrees.y)),
		affine_rotate_z(degrees.z));
}

/*
 * rotate_y(roll), then rotate_x(tilt), then rotate_z(swivel), multiplied out:
 * each entry is the sum of the products that are not zero in the general
 * product, in its order, so every number is the general product's (a zero
 * may differ in its sign, which no text shows and no later product turns
 * into another number).
 */
affine affine_roll_tilt_swivel(double roll, double tilt, double swivel)
{
	if (roll == 0 && tilt == 0 && swivel == 0)
		return affine_identity();
	double cr, sr, ct, st, cw, sw;
	cos_sin(roll, &cr, &sr);
	cos_sin(tilt, &ct, &st);
	cos_sin(swivel, &cw, &sw);
	const double rolled[3][3] = {/* rotate_y(roll), then rotate_x(tilt) */
				     {cr, sr * st, -(sr * ct)},
				     {0, ct, st},
				     {sr, -(cr * st), cr * ct}};
	affine a = affine_identity();
	for (int r = 0; r < 3; r++) {
		a.m[r][0] = rolled[r][0] * cw - rolled[r][1] * sw;
		a.m[r][1] = rolled[r][0] * sw + rolled[r][1] * cw;
		a.m[r][2] = rolled[r][2];
	}
	return a;
}

/*
 * Rodrigues' rotation taking the unit vector a = +y to b: with v = a x b and
 * c = a . b, R = I + [v]x + [v]x^2 / (1 + c) in column form; the row form used
 * here is its transpose.
 */
affine affine_align_y(vec3 d)
{
	vec3 b = vec3_scale(d, 1.0 / vec3_length(d));
	double off_axis = b.x * b.x + b.z * b.z; /* |v|^2 = (1 - c)(1 + c) */
	if (off_axis == 0)
		return b.y > 0 ? affine_identity() : affine_rotate_z(180);
	vec3 v = vec3_cross(vec3_make(0, 1, 0), b);
	/* 1 / (1 + c), without its cancellation when c is near -1 */
	double k = b.y >= 0 ? 1.0 / (1.0 + b.y) : (1.0 - b.y) / off_axis;
	double col[3][3] = {
		{1 - k * (v.y * v.y + v.z * v.z), -v.z + k * v.x * v.y,
		 v.y + k * v.x * v.z},
		{v.z + k * v.x * v.y, 1 - k * (v.x * v.x + v.z * v.z),
		 -v.x + k * v.y * v.z},
		{-v.y + k * v.x * v.z, v.x + k * v.y * v.z,
		 1 - k * (v.x * v.x + v.y * v.y)},
	};
	affine a = affine_identity();
	for (int r = 0; r < 3; r++)
		for (int c = 0; c < 3; c++)
			a.m[r][c] = col[c][r];
	return a;
}

quat quat_identity(void)
{
	quat q = {1, 0, 0, 0};
	return q;
}

/* Hamilton's product b a: a point turned by a, then by b. */
quat quat_then(quat a, quat b)
{
	quat q = {
		b.w * a.w - b.x * a.x - b.y * a.y - b.z * a.z,
		b.w * a.x + b.x * a.w + b.y * a.z - b.z * a.y,
		b.w * a.y - b.x * a.z + b.y * a.w + b.z * a.x,
		b.w * a.z + b.x * a.y - b.y * a.x + b.z * a.w,
	};
	return q;
}

static quat quat_about(double degrees, int axis)
{
	double c, s;
	cos_sin(degrees / 2, &c, &s);
	quat q = {c, 0, 0, 0};
	if (axis == 0)
		q.x = s;
	else if (axis == 1)
		q.y = s;
	else
		q.z = s;
	return q;
}

quat quat_roll_tilt_swivel(double roll, double tilt, double swivel)
{
	return quat_then(quat_then(quat_about(roll, 1), quat_about(tilt, 0)),
			 quat_about(swivel, 2));
}

double quat_dot(quat a, quat b)
{
	return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

quat quat_negate(quat q)
{
	quat n = {-q.w, -q.x, -q.y, -q.z};
	return n;
}

quat quat_mirror_x(quat q)
{
	quat m = {q.w, q.x, -q.y, -q.z};
	return m;
}

static quat quat_normalize(quat q)
{
	double n = sqrt(quat_dot(q, q));
	quat u = {q.w / n, q.x / n, q.y / n, q.z / n};
	return u;
}

/* The column-vector matrix of q, transposed into rows (images of the axes). */
affine quat_to_affine(quat q)
{
	q = quat_normalize(q);
	double w = q.w, x = q.x, y = q.y, z = q.z;
	affine a = {{
		{1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)},
		{2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)},
		{2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)},
		{0, 0, 0},
	}};
	return a;
}

quat quat_slerp(quat a, quat b, double u)
{
	quat d = {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
	quat s = {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
	/* the angle between a and b, accurate near 0 and near pi */
	double angle = 2 * atan2(sqrt(quat_dot(d, d)), sqrt(quat_dot(s, s)));
	double wa, wb;
	if (angle < 1e-9) {
		wa = 1 - u;
		wb = u;
	} else {
		double sine = sin(angle);
		wa = sin((1 - u) * angle) / sine;
		wb = sin(u * angle) / sine;
	}
	quat q = {wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y,
		  wa * a.z + wb * b.z};
	return quat_normalize(q);
}

bool affine_within(const affine *a, double limit)
{
	bool all = true;
	for (int r = 0; r < 4; r++)
		for (int c = 0; c < 3; c++)
			all &= fabs(a->m[r][c]) <= limit;
	return all;
}

double affine_first_beyond(const affine *a, double limit)
{
	for (int r = 0; r < 4; r++)
		for (int c = 0; c < 3; c++)
			if (!(fabs(a->m[r][c]) <= limit))
				return a->m[r][c];
	return 0;
}

bool affine_invert(affine a, affine *out)
{
	const double(*m)[3] = a.m;
	double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
	double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
	double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
	double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
	double rows = 1;
	for (int r = 0; r < 3; r++)
		rows *= sqrt(m[r][0] * m[r][0] + m[r][1] * m[r][1] + m[r][2] * m[r][2]);
	if (!isfinite(det) || !(fabs(det) >= 1e-12 * rows) || rows == 0)
		return false;
	affine inv;
	inv.m[0][0] = c00 / det;
	inv.m[1][0] = c01 / det;
	inv.m[2][0] = c02 / det;
	inv.m[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
	inv.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
	inv.m[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
	inv.m[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
	inv.m[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
	inv.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
	for (int c = 0; c < 3; c++)
		inv.m[3][c] = -(m[3][0] * inv.m[0][c] + m[3][1] * inv.m[1][c] +
				m[3][2] * inv.m[2][c]);
	*out = inv;
	return true;
}
