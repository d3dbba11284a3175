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
double vec3_length(vec3 a);

affine affine_identity(void);
affine affine_scale(vec3 s);
affine affine_translate(vec3 t);
affine affine_rotate_x(double degrees);
affine affine_rotate_y(double degrees);
affine affine_rotate_z(double degrees);
/* POV-Ray's `rotate <x, y, z>`: about x, then y, then z. */
affine affine_rotate_xyz(vec3 degrees);
/* A bone's rotation triple: roll about y, then tilt about x, then swivel about z. */
affine affine_roll_tilt_swivel(double roll, double tilt, double swivel);
/* The smallest rotation that carries +y onto the direction of d (d nonzero);
 * 180 degrees about z when d points along -y. */
affine affine_align_y(vec3 d);
/* "a, then b". */
affine affine_then(affine a, affine b);
vec3 affine_apply(affine a, vec3 p);

#endif
