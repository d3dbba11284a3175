/*
 * near.h: tolerance checks for the unit tests (cmocka's float check is
 * single precision). Include after <cmocka.h>.
 *
 * assert_near(actual, expected, tol) fails when |actual - expected| > tol or
 * when either is NaN, and prints both values with 17 digits.
 */
#ifndef CHOREO_TEST_NEAR_H
#define CHOREO_TEST_NEAR_H

#include <math.h>

static inline void near_check(double actual, double expected, double tol,
			      const char *what, const char *file, int line)
{
	if (!(fabs(actual - expected) <= tol)) {
		print_error("%s = %.17g, expected %.17g (tolerance %g)\n", what, actual,
			    expected, tol);
		_fail(file, line);
	}
}

#define assert_near(actual, expected, tol) \
	near_check((actual), (expected), (tol), #actual, __FILE__, __LINE__)

/* Three components of a vec3-like value (anything with .x .y .z). */
#define assert_vec_near(v, ex, ey, ez, tol)                                  \
	do {                                                                 \
		near_check((v).x, (ex), (tol), #v ".x", __FILE__, __LINE__); \
		near_check((v).y, (ey), (tol), #v ".y", __FILE__, __LINE__); \
		near_check((v).z, (ez), (tol), #v ".z", __FILE__, __LINE__); \
	} while (0)

#endif
