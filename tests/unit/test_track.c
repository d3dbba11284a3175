/*
 * track evaluation (choreo(5) "Animated values"): before the first key the first value,
 * after the last the last, in between linear per field, eased by the arriving
 * key's ease: u' = (1-e) u + e (3u^2 - 2u^3).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "near.h"

#include "../../generator/eval/track.h"

#define TOL 1e-12

/*
 * Keys at 4, 10, 20, 24: the segment 4..10 linear (key 10 has ease 0), the
 * segment 10..20 fully eased (key 20 has ease 1), 20..24 half eased. The first
 * key's ease belongs to no segment and must not matter.
 */
static const track_key keys[] = {
	{4, {1, 1}, {0, 0, 0}, NULL},
	{10, {0, 0}, {12, 6, -6}, NULL},
	{20, {1, 1}, {12, 6, 34}, NULL},
	{24, {0.5, 0.5}, {-4, 6, 34}, NULL},
};
static const track four = {keys, 4, false, 0, 0};

static void before_the_first_key(void **state)
{
	(void)state;
	vec3 a = track_at(&four, 0);
	vec3 b = track_at(&four, -100);
	vec3 c = track_at(&four, 3.999);
	assert_vec_near(a, 0, 0, 0, 0);
	assert_vec_near(b, 0, 0, 0, 0);
	assert_vec_near(c, 0, 0, 0, 0);
}

static void exactly_at_keys(void **state)
{
	(void)state;
	for (size_t i = 0; i < 4; i++) {
		vec3 v = track_at(&four, keys[i].frame);
		assert_vec_near(v, keys[i].value.x, keys[i].value.y, keys[i].value.z,
				TOL);
	}
}

static void linear_segment(void **state)
{
	(void)state;
	/* 4..10, ease 0: at 7, u = 0.5; at 5.5, u = 0.25 */
	vec3 a = track_at(&four, 7);
	vec3 b = track_at(&four, 5.5);
	assert_vec_near(a, 6, 3, -3, TOL);
	assert_vec_near(b, 3, 1.5, -1.5, TOL);
}

static void eased_by_the_arriving_key(void **state)
{
	(void)state;
	/* 10..20, ease 1: z from -6 to 34; u = 0.25 -> 0.15625, 0.75 -> 0.84375 */
	vec3 a = track_at(&four, 12.5);
	vec3 b = track_at(&four, 15);
	vec3 c = track_at(&four, 17.5);
	assert_vec_near(a, 12, 6, -6 + 40 * 0.15625, TOL);
	assert_vec_near(b, 12, 6, 14, TOL);
	assert_vec_near(c, 12, 6, -6 + 40 * 0.84375, TOL);
	/* 20..24, ease 0.5: x from 12 to -4; u = 0.25 -> 0.203125 */
	vec3 d = track_at(&four, 21);
	assert_vec_near(d, 12 - 16 * 0.203125, 6, 34, TOL);
}

static void after_the_last_key(void **state)
{
	(void)state;
	vec3 a = track_at(&four, 24.001);
	vec3 b = track_at(&four, 1e9);
	assert_vec_near(a, -4, 6, 34, 0);
	assert_vec_near(b, -4, 6, 34, 0);
}

static void one_key(void **state)
{
	(void)state;
	const track_key k[] = {{7, {1, 1}, {1.5, -2, 3}, NULL}};
	const track t = {k, 1, false, 0, 0};
	const double frames[] = {-1, 0, 6.5, 7, 7.5, 1000};
	for (size_t i = 0; i < sizeof(frames) / sizeof(frames[0]); i++) {
		vec3 v = track_at(&t, frames[i]);
		assert_vec_near(v, 1.5, -2, 3, 0);
	}
}

/* Many keys: the search must find the right segment anywhere. */
static void many_keys(void **state)
{
	(void)state;
	enum { N = 1000 };
	static track_key many[N];
	for (int i = 0; i < N; i++) {
		many[i].frame = 3.0 * i;
		many[i].ease = i % 2 ? (easing){1, 1} : (easing){0, 0};
		many[i].value = vec3_make(i, -2.0 * i, i * i);
	}
	const track t = {many, N, false, 0, 0};
	for (int i = 0; i + 1 < N; i++) {
		/* a quarter into segment i..i+1; the arriving key i+1's ease */
		double u = (i + 1) % 2 ? 0.15625 : 0.25;
		vec3 v = track_at(&t, 3.0 * i + 0.75);
		double z0 = (double)i * i, z1 = (double)(i + 1) * (i + 1);
		assert_vec_near(v, i + u, -2.0 * (i + u), z0 + (z1 - z0) * u, 1e-9);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(before_the_first_key),
		cmocka_unit_test(exactly_at_keys),
		cmocka_unit_test(linear_segment),
		cmocka_unit_test(eased_by_the_arriving_key),
		cmocka_unit_test(after_the_last_key),
		cmocka_unit_test(one_key),
		cmocka_unit_test(many_keys),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
