/*
 * xform: 3-vectors, affine maps and POV-Ray's rotations, in doubles.
 *
 * CONVENTIONS (written once, used everywhere in choreo):
 *  - POV-Ray's space: left-handed, x right, y up, z away from a default camera.
 *  - Angles are in degrees at every interface; radians stay inside xform.c.
 *  - Row vectors: a point p maps to p * M. An affine is four rows: the images of
 *    the x, y and z basis vectors, then the translation. This is exactly the order
 *    of POV-Ray's `matrix <m00,m01,m02, m10,m11,m12, m20,m21,m22, m30,m31,m32>`.
 *  - Composition reads in the order transformations are applied, as in SDL:
 *    affine_then(A, B) is "A, then B" (p * A * B).
 *  - rotate_x/y/z(a) equal POV-Ray's `rotate` by a degrees about that axis.
 *
 * All functions are pure and take and return values; nothing allocates.
 */
#ifndef CHOREO_XFORM_H
#define CHOREO_XFORM_H

#include <stdbool.h>

typedef struct {
	double x, y, z;
} vec3;

typedef struct {
	double m[4][3];
} affine;

vec3 vec3_make(double x, double y, double z);
vec3 vec3_add(vec3 a, vec3 b);
vec3 vec3_sub(vec3 a, vec3 b);
vec3 vec3_scale(vec3 a, double s);
vec3 vec3_lerp(vec3 a, vec3 b, double u);
double vec3_dot(vec3 a, vec3 b);
vec3 vec3_cross(vec3 a, vec3 b);

/* What makes a camera degenerate for POV-Ray (choreo(5) "The camera"): its location on
 * its look_at (closer than 1e-6 in every coordinate: the scene text's 6 decimals
 * could print them alike), a sky of zero length, or a sky parallel to the
 * view (within 1e-9 of the sine). NULL when the camera is sound; else the
 * words, "its location is its look_at" ... */
const char *camera_degeneracy(vec3 location, vec3 look_at, vec3 sky);
double vec3_length(vec3 a);

/* atan(x) in degrees, in (-90, 90). */
double atan_degrees(double x);

affine affine_identity(void);
affine affine_scale(vec3 s);
affine affine_translate(vec3 t);
affine affine_rotate_x(double degrees);
affine affine_rotate_y(double degrees);
affine affine_rotate_z(double degrees);
/* POV-Ray's `rotate <x, y, z>`: about x, then y, then z. */
affine affine_rotate_xyz(vec3 degrees);
/* A bone's rotation triple: roll about y, then tilt about x, then swivel about z.
 * All three 0 give the identity exactly. */
affine affine_roll_tilt_swivel(double roll, double tilt, double swivel);
/* The inverse of an affine map: false, *out untouched, when its linear part
 * is singular (a determinant below 1e-12 of the product of its rows'
 * lengths, or not finite). */
bool affine_invert(affine a, affine *out);
/* Whether each of a's 12 numbers is at most `limit` in size (false for one
 * that is not a number), without a branch a number: the scene text's test,
 * run for every bone. */
bool affine_within(const affine *a, double limit);
/* The first of a's 12 numbers, row by row, that is not: 0 when none. */
double affine_first_beyond(const affine *a, double limit);
/* The smallest rotation that carries +y onto the direction of d (d nonzero);
 * 180 degrees about z when d points along -y. */
affine affine_align_y(vec3 d);

/*
 * Unit quaternions (w, x, y, z) for rotations, in POV-Ray's convention: the
 * quaternion of `rotate` by a degrees about the unit axis n is
 * (cos a/2, sin a/2 n), and quat_to_affine() gives the same matrix as the
 * affine_rotate_* functions (rows the images of the axes). quat_then(a, b) is
 * "a, then b", as affine_then.
 */
typedef struct {
	double w, x, y, z;
} quat;

quat quat_identity(void);
quat quat_then(quat a, quat b);
/* The quaternion of affine_roll_tilt_swivel(roll, tilt, swivel). */
quat quat_roll_tilt_swivel(double roll, double tilt, double swivel);
double quat_dot(quat a, quat b);
quat quat_negate(quat q);
/* The rotation reflected through the x = 0 plane: (w, x, -y, -z). */
quat quat_mirror_x(quat q);
/* The matrix of a unit quaternion (normalized first). */
affine quat_to_affine(quat q);
/*
 * From a (u = 0) to b (u = 1) along the great arc between them as given:
 * the caller picks the hemisphere (quat_dot(a, b) >= 0 is the shorter arc).
 * Below an angle of 1e-9 between them, linear and normalized.
 */
quat quat_slerp(quat a, quat b, double u);
/* Row a of a matrix carried through the linear part of b: out = a * B. */
static inline void affine_row_then(const double a[3], const affine *b, double out[3])
{
	out[0] = a[0] * b->m[0][0] + a[1] * b->m[1][0] + a[2] * b->m[2][0];
	out[1] = a[0] * b->m[0][1] + a[1] * b->m[1][1] + a[2] * b->m[2][1];
	out[2] = a[0] * b->m[0][2] + a[1] * b->m[1][2] + a[2] * b->m[2][2];
}

/* "a, then b". Inline, and written out row by row (without a loop or a
 * branch for the translation row): the per-bone path calls it several times
 * a bone. */
static inline affine affine_then(affine a, affine b)
{
	affine out;
	affine_row_then(a.m[0], &b, out.m[0]);
	affine_row_then(a.m[1], &b, out.m[1]);
	affine_row_then(a.m[2], &b, out.m[2]);
	affine_row_then(a.m[3], &b, out.m[3]);
	out.m[3][0] += b.m[3][0];
	out.m[3][1] += b.m[3][1];
	out.m[3][2] += b.m[3][2];
	return out;
}

static inline vec3 affine_apply(affine a, vec3 p)
{
	vec3 v = {
		p.x * a.m[0][0] + p.y * a.m[1][0] + p.z * a.m[2][0] + a.m[3][0],
		p.x * a.m[0][1] + p.y * a.m[1][1] + p.z * a.m[2][1] + a.m[3][1],
		p.x * a.m[0][2] + p.y * a.m[1][2] + p.z * a.m[2][2] + a.m[3][2],
	};
	return v;
}

#endif
