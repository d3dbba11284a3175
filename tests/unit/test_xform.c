/*
 * xform: POV-Ray's rotations, the bone rotation triple, the alignment rotation,
 * composition order and point application.
 *
 * Expected values are POV-Ray 3.7's own: `vrotate` and `vtransform` printed
 * with #debug to 15 decimals (and recomputed independently with the left-handed
 * formulas below: rotate <a,0,0> takes +y to <0, cos a, sin a>, rotate <0,a,0>
 * takes +z to <sin a, 0, cos a>, rotate <0,0,a> takes +x to <cos a, sin a, 0>).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "near.h"

#include "../../generator/base/xform.h"

#define TOL 1e-12

static const double pi = 3.14159265358979323846;

/* A reference point mapping written out by hand (row vector times rows). */
static vec3 ref_apply(const double m[4][3], vec3 p)
{
	vec3 r;
	r.x = p.x * m[0][0] + p.y * m[1][0] + p.z * m[2][0] + m[3][0];
	r.y = p.x * m[0][1] + p.y * m[1][1] + p.z * m[2][1] + m[3][1];
	r.z = p.x * m[0][2] + p.y * m[1][2] + p.z * m[2][2] + m[3][2];
	return r;
}

static void assert_row(const affine *a, int r, double x, double y, double z, double tol)
{
	assert_near(a->m[r][0], x, tol);
	assert_near(a->m[r][1], y, tol);
	assert_near(a->m[r][2], z, tol);
}

static void assert_no_translation(const affine *a)
{
	assert_row(a, 3, 0, 0, 0, 0);
}

/* ---- rotate_x/y/z: the images of the axes ---- */

/* A component of an axis's image under a rotation by 30 degrees. */
enum { O, I, C, S, MINUS_S }; /* 0, 1, cos 30, sin 30, -sin 30 */

typedef struct {
	affine (*rotate)(double degrees);
	int images[3][3]; /* of x, y and z, which are the matrix's rows */
	int first;	  /* the axis POV-Ray's vrotate was asked of */
	vec3 povray;	  /* its image, printed to 15 decimals */
} axis_case;

static axis_case axis_cases[] = {
	{affine_rotate_x,
	 {{I, O, O}, {O, C, S}, {O, MINUS_S, C}},
	 1,
	 {0, 0.866025403784439, 0.5}},
	{affine_rotate_y,
	 {{C, O, MINUS_S}, {O, I, O}, {S, O, C}},
	 2,
	 {0.5, 0, 0.866025403784439}},
	{affine_rotate_z,
	 {{C, S, O}, {MINUS_S, C, O}, {O, O, I}},
	 0,
	 {0.866025403784439, 0.5, 0}},
};

/* The state: the axis_case of the test's name (axis_test below). */
static void axis_images(void **state)
{
	const axis_case *t = *state;
	double c = cos(30 * pi / 180), s = sin(30 * pi / 180);
	const double value[] = {[O] = 0, [I] = 1, [C] = c, [S] = s, [MINUS_S] = -s};
	const vec3 axes[3] = {vec3_make(1, 0, 0), vec3_make(0, 1, 0), vec3_make(0, 0, 1)};
	affine r = t->rotate(30);
	vec3 first = affine_apply(r, axes[t->first]);
	assert_vec_near(first, t->povray.x, t->povray.y, t->povray.z, TOL);
	for (int a = 0; a < 3; a++) {
		const int *want = t->images[a];
		vec3 image = affine_apply(r, axes[a]);
		assert_vec_near(image, value[want[0]], value[want[1]], value[want[2]],
				TOL);
		assert_row(&r, a, value[want[0]], value[want[1]], value[want[2]], TOL);
	}
	assert_no_translation(&r);
}

#define axis_test(test_name, row)                             \
	{                                                     \
		.name = #test_name, .test_func = axis_images, \
		.initial_state = &axis_cases[row]             \
	}

/* POV-Ray: vrotate(<0.2,-1.1,0.7>, ...) for odd angles, past a turn, negative. */
static void rotations_match_povray_vrotate(void **state)
{
	(void)state;
	vec3 p = vec3_make(0.2, -1.1, 0.7);
	vec3 a = affine_apply(affine_rotate_x(-73.5), p);
	vec3 b = affine_apply(affine_rotate_y(400), p);
	vec3 c = affine_apply(affine_rotate_z(-200), p);
	assert_vec_near(a, 0.200000000000000, 0.358756935233420, 1.253512449647759, TOL);
	assert_vec_near(b, 0.603160215404373, -1.100000000000000, 0.407673588245977, TOL);
	assert_vec_near(c, 0.188283633501054, 1.102065911529633, 0.700000000000000, TOL);
	/* rotate <10,20,30>: x first, then y, then z */
	vec3 d = affine_apply(affine_rotate_xyz(vec3_make(10, 20, 30)),
			      vec3_make(1, 2, 3));
	assert_vec_near(d, 1.067425379398987, 2.289059482620617, 2.760581414202371, TOL);
}

/* Quarter turns: exact images, no 6e-17 residue beyond the tolerance. */
static void quarter_turns(void **state)
{
	(void)state;
	vec3 x90 = affine_apply(affine_rotate_x(90), vec3_make(0, 1, 0));
	vec3 y90 = affine_apply(affine_rotate_y(90), vec3_make(0, 0, 1));
	vec3 z90 = affine_apply(affine_rotate_z(90), vec3_make(1, 0, 0));
	vec3 z180 = affine_apply(affine_rotate_z(180), vec3_make(1, 2, 3));
	vec3 xm90 = affine_apply(affine_rotate_x(-90), vec3_make(0, 1, 0));
	vec3 y270 = affine_apply(affine_rotate_y(270), vec3_make(0, 0, 1));
	vec3 z450 = affine_apply(affine_rotate_z(450), vec3_make(1, 0, 0));
	assert_vec_near(x90, 0, 0, 1, 1e-15);
	assert_vec_near(y90, 1, 0, 0, 1e-15);
	assert_vec_near(z90, 0, 1, 0, 1e-15);
	assert_vec_near(z180, -1, -2, 3, 1e-15);
	assert_vec_near(xm90, 0, 0, -1, 1e-15);
	assert_vec_near(y270, -1, 0, 0, 1e-15);
	assert_vec_near(z450, 0, 1, 0, 1e-15);
}

/* ---- roll, tilt, swivel ---- */

/*
 * By hand, (90, 90, 90): roll about y takes x to -z, tilt about x takes -z to
 * +y, swivel about z takes +y to -x. So x -> -x, y -> z (roll keeps it, tilt
 * takes it to z, swivel keeps z), z -> y (roll: z -> x, tilt keeps x, swivel:
 * x -> y). Any other order of the three gives a different map.
 */
static void roll_tilt_swivel_order_quarter_turns(void **state)
{
	(void)state;
	affine r = affine_roll_tilt_swivel(90, 90, 90);
	assert_row(&r, 0, -1, 0, 0, 1e-15);
	assert_row(&r, 1, 0, 0, 1, 1e-15);
	assert_row(&r, 2, 0, 1, 0, 1e-15);
	assert_no_translation(&r);
}

static void roll_tilt_swivel_matches_povray(void **state)
{
	(void)state;
	/* transform { rotate <0,20,0> rotate <35,0,0> rotate <0,0,50> } */
	vec3 a = affine_apply(affine_roll_tilt_swivel(20, 35, 50), vec3_make(1, 2, 3));
	assert_vec_near(a, 1.096930070884997, 1.645674743586204, 3.176239767069028, TOL);
	/* transform { rotate <0,-120,0> rotate <15,0,0> rotate <0,0,-75> } */
	vec3 b = affine_apply(affine_roll_tilt_swivel(-120, 15, -75), vec3_make(1, 2, 3));
	assert_vec_near(b, 1.222677926161029, 3.534980069627409, -0.094734345490753, TOL);
}

/* Each channel alone is the plain rotation about its axis. */
static void roll_tilt_swivel_single_channels(void **state)
{
	(void)state;
	double c = cos(40 * pi / 180), s = sin(40 * pi / 180);
	vec3 roll = affine_apply(affine_roll_tilt_swivel(40, 0, 0), vec3_make(0, 0, 1));
	vec3 tilt = affine_apply(affine_roll_tilt_swivel(0, 40, 0), vec3_make(0, 1, 0));
	vec3 swivel = affine_apply(affine_roll_tilt_swivel(0, 0, 40), vec3_make(1, 0, 0));
	assert_vec_near(roll, s, 0, c, TOL);
	assert_vec_near(tilt, 0, c, s, TOL);
	assert_vec_near(swivel, c, s, 0, TOL);
	/* a hanging limb (-y) tilted +90 swings to -z (the lift of choreos/arm.yaml) */
	vec3 hang = affine_apply(affine_roll_tilt_swivel(0, 90, 0), vec3_make(0, -1, 0));
	assert_vec_near(hang, 0, 0, -1, 1e-15);
}

/* ---- align_y ---- */

static double det3(const affine *a)
{
	const double(*m)[3] = a->m;
	return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
	       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
	       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/*
 * R is a rotation (orthonormal rows, det +1, no translation) that takes +y to
 * d/|d| and keeps the axis y x d fixed: the rotation in the plane of y and d,
 * the smallest one.
 */
static void check_alignment(vec3 d, double tol)
{
	affine r = affine_align_y(d);
	double len = sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
	vec3 b = vec3_make(d.x / len, d.y / len, d.z / len);
	for (int i = 0; i < 3; i++) {
		for (int j = 0; j < 3; j++) {
			double dot = r.m[i][0] * r.m[j][0] + r.m[i][1] * r.m[j][1] +
				     r.m[i][2] * r.m[j][2];
			assert_near(dot, i == j ? 1.0 : 0.0, tol);
		}
	}
	assert_near(det3(&r), 1.0, tol);
	assert_no_translation(&r);
	vec3 y = affine_apply(r, vec3_make(0, 1, 0));
	assert_vec_near(y, b.x, b.y, b.z, tol);
	/* y x b = (b.z, 0, -b.x) */
	double n = sqrt(b.z * b.z + b.x * b.x);
	if (n > 1e-3) {
		vec3 axis = vec3_make(b.z / n, 0, -b.x / n);
		vec3 kept = affine_apply(r, axis);
		assert_vec_near(kept, axis.x, axis.y, axis.z, tol);
	}
}

static void align_y_plus_y_is_identity(void **state)
{
	(void)state;
	affine r = affine_align_y(vec3_make(0, 2.5, 0));
	assert_row(&r, 0, 1, 0, 0, TOL);
	assert_row(&r, 1, 0, 1, 0, TOL);
	assert_row(&r, 2, 0, 0, 1, TOL);
	assert_no_translation(&r);
}

/* choreo(5) "A bone" (shape): when the direction is -y, 180 degrees about z. */
static void align_y_minus_y_is_half_turn_about_z(void **state)
{
	(void)state;
	affine r = affine_align_y(vec3_make(0, -0.4, 0));
	assert_row(&r, 0, -1, 0, 0, TOL);
	assert_row(&r, 1, 0, -1, 0, TOL);
	assert_row(&r, 2, 0, 0, 1, TOL);
	assert_no_translation(&r);
	check_alignment(vec3_make(0, -1, 0), TOL);
}

/* Quarter turns by hand: onto +x it is rotate <0,0,-90>, onto +z rotate <90,0,0>. */
static void align_y_axes(void **state)
{
	(void)state;
	affine x = affine_align_y(vec3_make(3, 0, 0));
	assert_row(&x, 0, 0, -1, 0, TOL);
	assert_row(&x, 1, 1, 0, 0, TOL);
	assert_row(&x, 2, 0, 0, 1, TOL);
	affine z = affine_align_y(vec3_make(0, 0, 0.18));
	assert_row(&z, 0, 1, 0, 0, TOL);
	assert_row(&z, 1, 0, 0, 1, TOL);
	assert_row(&z, 2, 0, -1, 0, TOL);
	affine mz = affine_align_y(vec3_make(0, 0, -1));
	assert_row(&mz, 0, 1, 0, 0, TOL);
	assert_row(&mz, 1, 0, 0, -1, TOL);
	assert_row(&mz, 2, 0, 1, 0, TOL);
	affine mx = affine_align_y(vec3_make(-1, 0, 0));
	assert_row(&mx, 0, 0, 1, 0, TOL);
	assert_row(&mx, 1, -1, 0, 0, TOL);
	assert_row(&mx, 2, 0, 0, 1, TOL);
}

/* 45 degrees toward +x: rotate <0,0,-45>, by hand. */
static void align_y_diagonal(void **state)
{
	(void)state;
	double h = sqrt(0.5);
	affine r = affine_align_y(vec3_make(1, 1, 0));
	assert_row(&r, 0, h, -h, 0, TOL);
	assert_row(&r, 1, h, h, 0, TOL);
	assert_row(&r, 2, 0, 0, 1, TOL);
	check_alignment(vec3_make(1, 2, -3), TOL);
	check_alignment(vec3_make(-0.034, 0.003, -0.008), TOL);
	check_alignment(vec3_make(0, -0.055, 0.085), TOL);
}

static uint64_t rng_state = 0x9e3779b97f4a7c15u;

static double rnd(void) /* uniform in [-1, 1) */
{
	rng_state ^= rng_state << 13;
	rng_state ^= rng_state >> 7;
	rng_state ^= rng_state << 17;
	return (double)(rng_state >> 11) / 4503599627370496.0 - 1.0;
}

static void align_y_random_directions(void **state)
{
	(void)state;
	for (int i = 0; i < 20000; i++) {
		vec3 d = vec3_make(rnd(), rnd(), rnd());
		if (d.x * d.x + d.y * d.y + d.z * d.z < 1e-6)
			continue;
		double scale = i % 3 == 0 ? 1e-3 : i % 3 == 1 ? 1 : 1e3;
		/* 1e-9, not 1e-12: directions near -y are align_y_nearly_minus_y's */
		check_alignment(vec3_make(d.x * scale, d.y * scale, d.z * scale), 1e-9);
	}
}

/* Just off +y: no special case, still exact. */
static void align_y_nearly_plus_y(void **state)
{
	(void)state;
	check_alignment(vec3_make(1e-9, 1, 0), TOL);
	check_alignment(vec3_make(0, 1, -1e-12), TOL);
	check_alignment(vec3_make(1e-5, 1, 1e-5), TOL);
}

/*
 * Just off -y: the result must still be a rotation carrying +y onto d. A
 * formula that divides by 1 + cos(angle) loses every digit here.
 */
static void align_y_nearly_minus_y(void **state)
{
	(void)state;
	check_alignment(vec3_make(1e-3, -1, 0), 1e-9);
	check_alignment(vec3_make(1e-5, -1, 0), 1e-9);
	check_alignment(vec3_make(0, -1, 1e-6), 1e-9);
	check_alignment(vec3_make(1e-7, -1, 1e-7), 1e-9);
}

/* ---- composition and application ---- */

static void then_applies_first_argument_first(void **state)
{
	(void)state;
	affine t = affine_translate(vec3_make(1, 0, 0));
	affine r = affine_rotate_z(90);
	/* translate, then rotate: the origin goes to <1,0,0>, then to <0,1,0> */
	vec3 a = affine_apply(affine_then(t, r), vec3_make(0, 0, 0));
	/* rotate, then translate: the origin stays, then goes to <1,0,0> */
	vec3 b = affine_apply(affine_then(r, t), vec3_make(0, 0, 0));
	assert_vec_near(a, 0, 1, 0, TOL);
	assert_vec_near(b, 1, 0, 0, TOL);
	/* scale then translate vs translate then scale */
	affine s = affine_scale(vec3_make(2, 3, 4));
	affine u = affine_translate(vec3_make(1, 1, 1));
	vec3 c = affine_apply(affine_then(s, u), vec3_make(1, 1, 1));
	vec3 e = affine_apply(affine_then(u, s), vec3_make(1, 1, 1));
	assert_vec_near(c, 3, 4, 5, TOL);
	assert_vec_near(e, 4, 6, 8, TOL);
	/* rotations: x 90 then z 90 takes +y to +z, then keeps it */
	vec3 f = affine_apply(affine_then(affine_rotate_x(90), affine_rotate_z(90)),
			      vec3_make(0, 1, 0));
	vec3 g = affine_apply(affine_then(affine_rotate_z(90), affine_rotate_x(90)),
			      vec3_make(0, 1, 0));
	assert_vec_near(f, 0, 0, 1, 1e-15);
	assert_vec_near(g, -1, 0, 0, 1e-15);
}

/* then(A, B) equals applying A, then B, for general affines written by hand. */
static void then_general_matrices(void **state)
{
	(void)state;
	affine a = {{{1, 2, 3}, {4, 5, 6}, {7, 8, 10}, {-1, 0.5, 2}}};
	affine b = {{{0.5, 0, -1}, {2, 1, 0}, {0, -3, 1}, {4, 5, 6}}};
	affine ab = affine_then(a, b);
	/* row 0 of A times B: (1,2,3) * B = (0.5+4+0, 0+2-9, -1+0+3) */
	assert_row(&ab, 0, 4.5, -7, 2, TOL);
	/* (4,5,6) * B = (2+10, 5-18, -4+6) */
	assert_row(&ab, 1, 12, -13, 2, TOL);
	/* (7,8,10) * B = (3.5+16, 8-30, -7+10) */
	assert_row(&ab, 2, 19.5, -22, 3, TOL);
	/* (-1,0.5,2) * B + (4,5,6) = (-0.5+1+4, 0.5-6+5, 1+2+6) */
	assert_row(&ab, 3, 4.5, -0.5, 9, TOL);
	vec3 p = vec3_make(0.3, -2, 5);
	vec3 two_steps = ref_apply(b.m, ref_apply(a.m, p));
	vec3 once = affine_apply(ab, p);
	assert_vec_near(once, two_steps.x, two_steps.y, two_steps.z, 1e-11);
	/* identity on either side changes nothing */
	affine ia = affine_then(affine_identity(), a);
	affine ai = affine_then(a, affine_identity());
	for (int r = 0; r < 4; r++) {
		assert_row(&ia, r, a.m[r][0], a.m[r][1], a.m[r][2], 0);
		assert_row(&ai, r, a.m[r][0], a.m[r][1], a.m[r][2], 0);
	}
}

static void apply_rows_and_translation(void **state)
{
	(void)state;
	affine m = {{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}}};
	/* (1,1,2): x = 1 + 4 + 14 + 10, y = 2 + 5 + 16 + 11, z = 3 + 6 + 18 + 12 */
	vec3 p = affine_apply(m, vec3_make(1, 1, 2));
	assert_vec_near(p, 29, 34, 39, 0);
	vec3 o = affine_apply(m, vec3_make(0, 0, 0));
	assert_vec_near(o, 10, 11, 12, 0);
	vec3 s = affine_apply(affine_scale(vec3_make(2, -3, 0.5)), vec3_make(1, 1, 1));
	assert_vec_near(s, 2, -3, 0.5, 0);
	vec3 t = affine_apply(affine_translate(vec3_make(2, -3, 0.5)),
			      vec3_make(1, 1, 1));
	assert_vec_near(t, 3, -2, 1.5, 0);
}

/* ---- quaternions ---- */

static void assert_affine_near(affine a, affine b, double tol)
{
	for (int r = 0; r < 4; r++)
		assert_row(&a, r, b.m[r][0], b.m[r][1], b.m[r][2], tol);
}

static void quat_quarter_turn_about_x(void **state)
{
	(void)state;
	/* rotate <90,0,0>: (cos 45, sin 45, 0, 0); y goes to z, z to -y */
	quat q = quat_roll_tilt_swivel(0, 90, 0);
	assert_near(q.w, sqrt(0.5), TOL);
	assert_near(q.x, sqrt(0.5), TOL);
	assert_near(q.y, 0, TOL);
	assert_near(q.z, 0, TOL);
	affine m = quat_to_affine(q);
	assert_row(&m, 0, 1, 0, 0, TOL);
	assert_row(&m, 1, 0, 0, 1, TOL);
	assert_row(&m, 2, 0, -1, 0, TOL);
	assert_no_translation(&m);
}

static void quat_single_axes(void **state)
{
	(void)state;
	/* roll 30 about y: x goes to <cos 30, 0, -sin 30> (rotate_y's row) */
	double c = cos(30 * pi / 180), s = sin(30 * pi / 180);
	affine r = quat_to_affine(quat_roll_tilt_swivel(30, 0, 0));
	assert_row(&r, 0, c, 0, -s, TOL);
	affine w = quat_to_affine(quat_roll_tilt_swivel(0, 0, 30));
	assert_row(&w, 0, c, s, 0, TOL);
	assert_row(&w, 1, -s, c, 0, TOL);
}

static void quat_matches_roll_tilt_swivel(void **state)
{
	(void)state;
	static const double triples[][3] = {
		{30, 40, 50}, {-120, 75, 10},  {179, -179, 90},
		{0, 0, 0},    {360, 45, -270}, {12.5, -0.25, 300},
	};
	for (size_t i = 0; i < sizeof(triples) / sizeof(triples[0]); i++) {
		const double *t = triples[i];
		assert_affine_near(
			quat_to_affine(quat_roll_tilt_swivel(t[0], t[1], t[2])),
			affine_roll_tilt_swivel(t[0], t[1], t[2]), TOL);
	}
}

static void quat_then_is_first_argument_first(void **state)
{
	(void)state;
	quat a = quat_roll_tilt_swivel(20, -35, 70);
	quat b = quat_roll_tilt_swivel(-110, 15, 5);
	affine ab = affine_then(affine_roll_tilt_swivel(20, -35, 70),
				affine_roll_tilt_swivel(-110, 15, 5));
	assert_affine_near(quat_to_affine(quat_then(a, b)), ab, TOL);
	/* tilt 90 then swivel 90: y goes to z (tilt), z stays (swivel) */
	affine m = quat_to_affine(quat_then(quat_roll_tilt_swivel(0, 90, 0),
					    quat_roll_tilt_swivel(0, 0, 90)));
	vec3 y = affine_apply(m, vec3_make(0, 1, 0));
	assert_vec_near(y, 0, 0, 1, TOL);
	/* x: tilt keeps it, swivel 90 takes it to y */
	vec3 x = affine_apply(m, vec3_make(1, 0, 0));
	assert_vec_near(x, 0, 1, 0, TOL);
}

static void quat_mirror_reflects_through_x0(void **state)
{
	(void)state;
	/* M R M with M = diag(-1, 1, 1): entry (i, j) times s_i s_j */
	affine r = affine_roll_tilt_swivel(30, 40, 50);
	affine want = r;
	const double sign[3] = {-1, 1, 1};
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			want.m[i][j] = sign[i] * sign[j] * r.m[i][j];
	quat m = quat_mirror_x(quat_roll_tilt_swivel(30, 40, 50));
	assert_affine_near(quat_to_affine(m), want, TOL);
	/* the same as roll and swivel negated, tilt kept */
	assert_affine_near(want, affine_roll_tilt_swivel(-30, 40, -50), TOL);
}

static void quat_slerp_ends_and_constant_speed(void **state)
{
	(void)state;
	quat a = quat_identity(), b = quat_roll_tilt_swivel(0, 90, 0);
	assert_affine_near(quat_to_affine(quat_slerp(a, b, 0)), affine_identity(), TOL);
	assert_affine_near(quat_to_affine(quat_slerp(a, b, 1)), affine_rotate_x(90), TOL);
	/* a third of the way is tilt 30: y goes to <0, cos 30, sin 30> */
	vec3 y = affine_apply(quat_to_affine(quat_slerp(a, b, 1.0 / 3)),
			      vec3_make(0, 1, 0));
	assert_vec_near(y, 0, 0.866025403784439, 0.5, TOL);
}

static void quat_slerp_170_to_minus_170_turns_20(void **state)
{
	(void)state;
	quat a = quat_roll_tilt_swivel(170, 0, 0);
	quat b = quat_roll_tilt_swivel(-170, 0, 0);
	assert_true(quat_dot(a, b) < 0); /* the shorter arc is through -b */
	b = quat_negate(b);
	/* a quarter of the way is roll 175, half is roll 180 */
	vec3 x = affine_apply(quat_to_affine(quat_slerp(a, b, 0.25)), vec3_make(1, 0, 0));
	assert_vec_near(x, -0.9961946980917455, 0, -0.0871557427476582, TOL);
	vec3 h = affine_apply(quat_to_affine(quat_slerp(a, b, 0.5)), vec3_make(1, 0, 0));
	assert_vec_near(h, -1, 0, 0, TOL);
}

static void quat_slerp_tiny_angle_is_normalized_lerp(void **state)
{
	(void)state;
	quat a = quat_identity();
	quat b = quat_roll_tilt_swivel(0, 1e-8, 0); /* 1.7e-10 radians */
	quat q = quat_slerp(a, b, 0.5);
	assert_near(quat_dot(q, q), 1, 1e-15);
	assert_near(q.x, b.x / 2, 1e-20);
	quat same = quat_slerp(b, b, 0.3);
	assert_near(same.w, b.w, 1e-15);
	assert_near(same.x, b.x, 1e-20);
}

/* choreo(5) "The camera": on its look_at, with a zero sky or a sky along the view. */
static void degenerate_cameras(void **state)
{
	(void)state;
	vec3 up = vec3_make(0, 1, 0);
	assert_null(camera_degeneracy(vec3_make(0, 1, -4), vec3_make(0, 1, 0), up));
	assert_string_equal(camera_degeneracy(vec3_make(1, 2, 3), vec3_make(1, 2, 3), up),
			    "its location is its look_at");
	/* closer than the scene text's 6 decimals can tell apart */
	assert_non_null(
		camera_degeneracy(vec3_make(1, 2, 3), vec3_make(1, 2, 3.0000004), up));
	assert_null(camera_degeneracy(vec3_make(1, 2, 3), vec3_make(1, 2, 3.00001), up));
	assert_string_equal(camera_degeneracy(vec3_make(0, 5, 0), vec3_make(0, 0, 0), up),
			    "its sky is parallel to the view from location to look_at");
	assert_non_null(camera_degeneracy(vec3_make(0, 0, 0), vec3_make(0, -3, 0), up));
	assert_string_equal(camera_degeneracy(vec3_make(0, 1, -4), vec3_make(0, 1, 0),
					      vec3_make(0, 0, 0)),
			    "its sky has no length");
	/* a sky slightly off the view is sound */
	assert_null(camera_degeneracy(vec3_make(0, 5, 0), vec3_make(0, 0, 0.01), up));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		axis_test(rotate_x_takes_y_to_cos_sin, 0),
		axis_test(rotate_y_takes_z_to_sin_cos, 1),
		axis_test(rotate_z_takes_x_to_cos_sin, 2),
		cmocka_unit_test(rotations_match_povray_vrotate),
		cmocka_unit_test(quarter_turns),
		cmocka_unit_test(roll_tilt_swivel_order_quarter_turns),
		cmocka_unit_test(roll_tilt_swivel_matches_povray),
		cmocka_unit_test(roll_tilt_swivel_single_channels),
		cmocka_unit_test(align_y_plus_y_is_identity),
		cmocka_unit_test(align_y_minus_y_is_half_turn_about_z),
		cmocka_unit_test(align_y_axes),
		cmocka_unit_test(align_y_diagonal),
		cmocka_unit_test(align_y_random_directions),
		cmocka_unit_test(align_y_nearly_plus_y),
		cmocka_unit_test(align_y_nearly_minus_y),
		cmocka_unit_test(then_applies_first_argument_first),
		cmocka_unit_test(then_general_matrices),
		cmocka_unit_test(apply_rows_and_translation),
		cmocka_unit_test(quat_quarter_turn_about_x),
		cmocka_unit_test(quat_single_axes),
		cmocka_unit_test(quat_matches_roll_tilt_swivel),
		cmocka_unit_test(quat_then_is_first_argument_first),
		cmocka_unit_test(quat_mirror_reflects_through_x0),
		cmocka_unit_test(quat_slerp_ends_and_constant_speed),
		cmocka_unit_test(quat_slerp_170_to_minus_170_turns_20),
		cmocka_unit_test(quat_slerp_tiny_angle_is_normalized_lerp),
		cmocka_unit_test(degenerate_cameras),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
