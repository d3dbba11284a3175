/*
 * numfmt: every number of the scene text. The reference is C's "%.6f" (glibc
 * rounds the exact binary value, ties to even), trailing zeros and a trailing
 * point dropped, "-0" folded into "0". The hand-picked expectations were
 * written from the exact decimal values of the doubles, not from numfmt.
 */
#include <float.h>
#include <locale.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "../../generator/base/numfmt.h"

enum { GUARD = 16 };

/* The reference: "%.6f", trimmed, -0 folded. Returns the length. */
static size_t reference(char *out, size_t cap, double v)
{
	int n = snprintf(out, cap, "%.6f", v);
	assert_true(n > 0 && (size_t)n < cap);
	size_t len = (size_t)n;
	if (strchr(out, '.')) {
		while (out[len - 1] == '0')
			len--;
		if (out[len - 1] == '.')
			len--;
	}
	out[len] = '\0';
	if (strcmp(out, "-0") == 0) {
		strcpy(out, "0");
		len = 1;
	}
	return len;
}

/* numfmt's text, NUL-terminated by us; checks it stays within NUMFMT_MAX. */
static size_t format(char *text, double v)
{
	char buf[NUMFMT_MAX + GUARD];
	memset(buf, '#', sizeof(buf));
	size_t len = numfmt(buf, v);
	assert_true(len > 0 && len <= NUMFMT_MAX);
	for (size_t i = NUMFMT_MAX; i < sizeof(buf); i++)
		assert_int_equal(buf[i], '#');
	memcpy(text, buf, len);
	text[len] = '\0';
	return len;
}

static void check(double v, const char *expected)
{
	char got[NUMFMT_MAX + 1], ref[NUMFMT_MAX + 64];
	format(got, v);
	if (strcmp(got, expected) != 0) {
		print_error("numfmt(%.17g) = \"%s\", expected \"%s\"\n", v, got,
			    expected);
		fail();
	}
	reference(ref, sizeof(ref), v);
	if (strcmp(ref, expected) != 0) { /* the expectation itself is wrong */
		print_error("reference(%.17g) = \"%s\", expected \"%s\"\n", v, ref,
			    expected);
		fail();
	}
}

static void zeros_and_tiny_values(void **state)
{
	(void)state;
	check(0.0, "0");
	check(-0.0, "0");
	check(-0.0000004, "0");
	check(1e-7, "0");
	check(-1e-7, "0");
	check(5e-7, "0"); /* 4.99999999999999977e-07: below the midpoint */
	check(-5e-7, "0");
	check(nextafter(5e-7, 1), "0.000001");
	check(nextafter(-5e-7, -1), "-0.000001");
	check(DBL_MIN, "0");
	check(-DBL_MIN, "0");
	check(4.9406564584124654e-324, "0"); /* the smallest denormal */
	check(-4.9406564584124654e-324, "0");
	check(2.2250738585072009e-308, "0"); /* the largest denormal */
	check(1e-300, "0");
	check(9.5367431640625e-07, "0.000001"); /* 2^-20 */
	check(-9.5367431640625e-07, "-0.000001");
}

static void plain_values(void **state)
{
	(void)state;
	check(0.5, "0.5");
	check(-0.5, "-0.5");
	check(1, "1");
	check(-1, "-1");
	check(0.125, "0.125");
	check(0.3, "0.3");
	check(0.1 + 0.2, "0.3");
	check(1.0 / 3, "0.333333");
	check(2.0 / 3, "0.666667");
	check(-2.0 / 3, "-0.666667");
	check(123456.789, "123456.789");
	check(-123456.789, "-123456.789");
	check(9.9999999, "10");
	check(0.9999995, "1"); /* 0.99999950000000004... */
	check(nextafter(0.9999995, 0), "0.999999");
	check(999999.9999995, "999999.999999"); /* its double is just below */
	check(1234567.0000005, "1234567");
	check(1.0000005, "1.000001");
	check(10, "10");
	check(100, "100");
	check(-1000, "-1000");
}

/* Exact binary midpoints of the sixth decimal: ties go to the even digit. */
static void ties_to_even(void **state)
{
	(void)state;
	check(0.0078125, "0.007812"); /* 1/128 */
	check(0.0234375, "0.023438"); /* 3/128 */
	check(0.0390625, "0.039062"); /* 5/128 */
	check(0.0546875, "0.054688"); /* 7/128 */
	check(-0.0078125, "-0.007812");
	check(-0.0234375, "-0.023438");
	check(1000.0078125, "1000.007812");
	check(-12345.0234375, "-12345.023438");
	check(0.00390625, "0.003906"); /* 1/256: 0.00390625 is below the midpoint */
	/* a hair either side of a midpoint */
	check(nextafter(0.0078125, 0), "0.007812");
	check(nextafter(0.0078125, 1), "0.007813");
	check(nextafter(0.0234375, 0), "0.023437");
	check(nextafter(0.0234375, 1), "0.023438");
}

/* Values that print as x.5e-6 with %g but whose doubles sit just below or above. */
static void just_below_half_micro(void **state)
{
	(void)state;
	check(1.5e-6, "0.000002"); /* 1.50000000000000004e-06 */
	check(nextafter(1.5e-6, 0), "0.000001");
	check(2.5e-6, "0.000003"); /* 2.50000000000000020e-06 */
	check(nextafter(2.5e-6, 0), "0.000002");
	check(12.3456785, "12.345678"); /* 12.3456784999999999997 */
	check(12.3456775, "12.345678"); /* 12.3456775000000007 */
	check(3.0000005, "3.000001");
	check(nextafter(3.0000005, 0), "3"); /* 3.00000049999999963 */
}

static void large_values_in_full(void **state)
{
	(void)state;
	check(1e15, "1000000000000000");
	check(-1e15, "-1000000000000000");
	check(4503599627370496.0, "4503599627370496");	 /* 2^52 */
	check(4503599627370495.5, "4503599627370495.5"); /* 2^52 - 1/2 */
	check(-4503599627370495.5, "-4503599627370495.5");
	check(4503599627370497.0, "4503599627370497");
	check(9007199254740994.0, "9007199254740994"); /* 2^53 + 2 */
	check(1e9, "1000000000");
	check(1e300, "1000000000000000052504760255204420248704468581108159154915854115511"
		     "8024579889081957863713750804478640437044438328838781769425232353604"
		     "3057564479218478670698284838720092657580373783023379478809005936895"
		     "3234970799945081119038967640880074652742780142494579258788820056842"
		     "838115669472196386865459400540160");
	char text[NUMFMT_MAX + 1];
	size_t len = format(text, -DBL_MAX);
	assert_int_equal(len, 310); /* sign and 309 digits */
	assert_memory_equal(text, "-1797693134862315708", 20);
	assert_null(strchr(text, 'e'));
	assert_null(strchr(text, '.'));
	len = format(text, DBL_MAX);
	assert_int_equal(len, 309);
}

static uint64_t rng = 0x2545f4914f6cdd1du;

static uint64_t next64(void)
{
	rng ^= rng >> 12;
	rng ^= rng << 25;
	rng ^= rng >> 27;
	return rng * 0x2545f4914f6cdd1du;
}

static void compare(double v, unsigned long *mismatches)
{
	char got[NUMFMT_MAX + GUARD], ref[NUMFMT_MAX + 64];
	size_t len = numfmt(got, v);
	size_t rlen = reference(ref, sizeof(ref), v);
	if (len != rlen || memcmp(got, ref, len) != 0) {
		if (*mismatches < 5) {
			got[len < NUMFMT_MAX ? len : NUMFMT_MAX] = '\0';
			print_error(
				"numfmt(%a = %.17g) = \"%.40s\", reference \"%.40s\"\n",
				v, v, got, ref);
		}
		(*mismatches)++;
	}
}

/* Millions of random doubles to compare: CHOREO_NUMFMT_MILLIONS, default 10. */
static unsigned long millions(void)
{
	const char *s = getenv("CHOREO_NUMFMT_MILLIONS");
	unsigned long n = s ? strtoul(s, NULL, 10) : 10;
	return n ? n : 1;
}

/*
 * Per million doubles: random bit patterns (finite), uniform in [-1e6, 1e6],
 * random magnitudes 2^-40 .. 2^60 (where the rounding happens), and exact
 * multiples of 2^-7 .. 2^-10 (midpoints and their neighbours).
 */
static void random_doubles_match_printf(void **state)
{
	(void)state;
	unsigned long mismatches = 0, done = 0, scale = millions();
	while (done < 150000 * scale) { /* bit patterns; most are huge or tiny */
		uint64_t bits = next64();
		double v;
		memcpy(&v, &bits, sizeof(v));
		if (!isfinite(v))
			continue;
		compare(v, &mismatches);
		done++;
	}
	for (unsigned long i = 0; i < 400000 * scale; i++) {
		double u = (double)(next64() >> 11) / 9007199254740992.0;
		compare(u * 2e6 - 1e6, &mismatches);
	}
	for (unsigned long i = 0; i < 350000 * scale; i++) {
		double m = 1 + (double)(next64() >> 11) / 9007199254740992.0;
		int e = (int)(next64() % 101) - 40;
		double v = ldexp(m, e);
		compare(i & 1 ? -v : v, &mismatches);
	}
	for (unsigned long i = 0; i < 100000 * scale; i++) {
		int64_t n = (int64_t)(next64() % 2000000000) - 1000000000;
		int shift = 7 + (int)(next64() % 4);
		double v = ldexp((double)n, -shift);
		compare(i % 3 == 0   ? nextafter(v, 0)
			: i % 3 == 1 ? nextafter(v, 2e9)
				     : v,
			&mismatches);
	}
	if (mismatches) {
		print_error("%lu of %lu000000 doubles differ from %%.6f\n", mismatches,
			    scale);
		fail();
	}
}

/* Every fraction of six decimals, after integer parts of 1 to 10 digits
 * and both signs: the digits and the trailing zeros dropped. */
static void every_fraction_of_six_decimals(void **state)
{
	(void)state;
	unsigned long mismatches = 0;
	const double whole[] = {0, 7, 42, 123456789};
	for (uint32_t k = 0; k < 1000000; k++) {
		double w = whole[k % 4];
		/* k + 0.25 millionths: never near a midpoint, always rounds to k */
		double v = w + ((double)k + 0.25) / 1e6;
		compare(k & 1 ? -v : v, &mismatches);
	}
	if (mismatches) {
		print_error("%lu of 1000000 fractions differ from %%.6f\n", mismatches);
		fail();
	}
}

/* A locale with a decimal comma must not leak into the text. */
static void independent_of_locale(void **state)
{
	(void)state;
	const char *names[] = {"de_DE.UTF-8", "de_DE.utf8",  "fr_FR.UTF-8",
			       "fr_FR.utf8",  "ru_RU.UTF-8", NULL};
	const char *found = NULL;
	for (int i = 0; names[i] && !found; i++)
		found = setlocale(LC_NUMERIC, names[i]) ? names[i] : NULL;
	if (!found) {
		setlocale(LC_NUMERIC, "C");
		skip();
	}
	char text[NUMFMT_MAX + 1];
	format(text, 0.5);
	assert_string_equal(text, "0.5");
	format(text, -123456.789);
	assert_string_equal(text, "-123456.789");
	format(text, 4503599627370496.0);
	assert_string_equal(text, "4503599627370496");
	setlocale(LC_NUMERIC, "C");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(zeros_and_tiny_values),
		cmocka_unit_test(plain_values),
		cmocka_unit_test(ties_to_even),
		cmocka_unit_test(just_below_half_micro),
		cmocka_unit_test(large_values_in_full),
		cmocka_unit_test(every_fraction_of_six_decimals),
		cmocka_unit_test(random_doubles_match_printf),
		cmocka_unit_test(independent_of_locale),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
