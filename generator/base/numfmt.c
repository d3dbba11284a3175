#include "numfmt.h"

#include <assert.h>

#include <locale.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef unsigned __int128 u128;

/* "00" "01" ... "99": two digits at a time. */
static const char pairs[201] =
	"00010203040506070809101112131415161718192021222324252627282930313233"
	"34353637383940414243444546474849505152535455565758596061626364656667"
	"68697071727374757677787980818283848586878889909192939495969798990";

static size_t write_u64(char *out, uint64_t n)
{
	if (n < 10) { /* most numbers of a scene */
		out[0] = (char)('0' + n);
		return 1;
	}
	if (n < 100) {
		memcpy(out, pairs + 2 * n, 2);
		return 2;
	}
	char digits[20];
	size_t at = sizeof(digits);
	while (n >= 100) {
		at -= 2;
		memcpy(digits + at, pairs + 2 * (n % 100), 2);
		n /= 100;
	}
	if (n >= 10) {
		at -= 2;
		memcpy(digits + at, pairs + 2 * n, 2);
	} else {
		digits[--at] = (char)('0' + n);
	}
	memcpy(out, digits + at, sizeof(digits) - at);
	return sizeof(digits) - at;
}

/* Two digits of the table as the low 16 bits of a word, the first digit in
 * the lowest byte. */
static uint64_t pair_at(uint32_t n)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
	uint16_t two;
	memcpy(&two, pairs + 2 * n, 2);
	return two;
#else
	return (uint64_t)(unsigned char)pairs[2 * n] |
	       (uint64_t)(unsigned char)pairs[2 * n + 1] << 8;
#endif
}

/*
 * Appends ".dddddd" without its trailing zeros, nothing for 0, from its
 * three pairs of digits. The point and the pairs of the table are gathered
 * in one word ('.' in its lowest byte, then the digits, then a '0'); the
 * last byte kept is the word's highest digit that is not '0', and none is
 * kept when there is none. Writes 8 bytes whatever the length, without a
 * branch: the caller's room allows it.
 */
static inline size_t write_pairs(char *out, uint32_t first, uint32_t second,
				 uint32_t third)
{
	uint64_t digits = '.' | pair_at(first) << 8 | pair_at(second) << 24 |
			  pair_at(third) << 40 | (uint64_t)'0' << 56;
	uint64_t nonzero = digits ^ 0x303030303030302Eu; /* 0 where '0' (and '.') */
	size_t last = (size_t)(63 - __builtin_clzll(nonzero | 1)) / 8;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
	memcpy(out, &digits, 8);
#else
	for (int i = 0; i < 8; i++)
		out[i] = (char)(digits >> 8 * i);
#endif
	return last + (last != 0);
}

/* The fraction of `micros` millionths (below 10^6), as write_pairs. */
static size_t write_fraction(char *out, uint32_t micros)
{
	return write_pairs(out, micros / 10000, micros / 100 % 100, micros % 100);
}

/* mantissa * 2^-shift * 10^6 rounded to an integer, ties to even. */
static u128 round_micros(uint64_t mantissa, int shift)
{
	u128 scaled = (u128)mantissa * 1000000u;
	if (shift >= 74) /* scaled < 2^73 <= half of 2^shift */
		return 0;
	u128 quotient = scaled >> shift;
	u128 rest = scaled & (((u128)1 << shift) - 1);
	u128 half = (u128)1 << (shift - 1);
	if (rest > half || (rest == half && (quotient & 1)))
		quotient++;
	return quotient;
}

/*
 * |v| * 10^6 rounded, from the double product when that is sure: the product
 * is within |p| 2^-52 of the exact value, so unless its fraction is that close
 * to one half, both round the same way. False sends the caller to the exact
 * path (near midpoints, and for |v| >= 2^52 / 10^6).
 */
static bool round_micros_fast(double magnitude, uint64_t *out)
{
	double p = magnitude * 1e6;
	if (!(p < 0x1p52))
		return false;
	uint64_t whole = (uint64_t)(int64_t)p; /* floor: 0 <= p < 2^52 */
	double fraction = p - (double)whole;   /* exact */
	if (fabs(fraction - 0.5) <= p * 0x1p-50 + 0x1p-60)
		return false;
	*out = whole + (fraction > 0.5);
	return true;
}

/* micros / 10^6 with its sign; 0 (whatever the sign) is "0". Out of
 * numfmt's body (a whole part of 100 or more, and the exact path), so that
 * the fast path saves no registers for it. */
__attribute__((noinline)) static size_t write_micros_long(char *out, bool negative,
							  uint64_t micros)
{
	size_t len = 0;
	if (negative && micros != 0)
		out[len++] = '-';
	len += write_u64(out + len, micros / 1000000u);
	len += write_fraction(out + len, (uint32_t)(micros % 1000000u));
	return len;
}

/* The same, below 100 (a scene's usual number) in 32 bits and without a
 * branch on the sign or the length: the whole part is two digits of the
 * table, the first left out below 10, over a '-' kept only when negative;
 * the pairs come from the four digits on either side of the hundredths. */
static inline size_t write_micros(char *out, bool negative, uint64_t micros)
{
	if (micros >= 100000000u)
		return write_micros_long(out, negative, micros);
	uint32_t high = (uint32_t)micros / 10000, low = (uint32_t)micros % 10000;
	uint32_t whole = high / 100;
	out[0] = '-';
	size_t len = negative && micros != 0;
	size_t one = whole < 10;
	memcpy(out + len, pairs + 2 * whole + one, 2);
	len += 2 - one;
	return len + write_pairs(out + len, high % 100, low / 100, low % 100);
}

/* The exact path: near a midpoint, and for |v| >= 2^52 / 10^6. Out of
 * numfmt's body, as write_micros_long. */
__attribute__((noinline)) static size_t numfmt_exact(char *out, double v)
{
	assert(isfinite(v)); /* the writers refuse what is not, before */
	uint64_t bits;
	memcpy(&bits, &v, sizeof(bits));
	int negative = (int)(bits >> 63);
	int biased = (int)((bits >> 52) & 0x7ff);
	uint64_t mantissa = bits & ((UINT64_C(1) << 52) - 1);
	if (biased >= 1075) { /* |v| >= 2^52: an integer, printed in full */
		int n = snprintf(out, NUMFMT_MAX, "%.0f", v);
		return n > 0 ? (size_t)n : 0;
	}
	if (biased)
		mantissa |= UINT64_C(1) << 52;
	else
		biased = 1;
	u128 micros = round_micros(mantissa, 1075 - biased);
	if (micros >> 64 == 0)
		return write_micros_long(out, negative, (uint64_t)micros);
	size_t len = 0; /* beyond 2^64 micros: integer part past 64 bits */
	if (negative)
		out[len++] = '-';
	len += write_u64(out + len, (uint64_t)(micros / 1000000u));
	len += write_fraction(out + len, (uint32_t)(micros % 1000000u));
	return len;
}

size_t numfmt(char *out, double v)
{
	uint64_t micros;
	if (!round_micros_fast(fabs(v), &micros)) /* and every v not finite */
		return numfmt_exact(out, v);
	return write_micros(out, v < 0, micros);
}

static size_t digits_at(const char *s, size_t n)
{
	size_t i = 0;
	while (i < n && s[i] >= '0' && s[i] <= '9')
		i++;
	return i;
}

size_t numread(const char *s, size_t n, double *out)
{
	size_t len = n && s[0] == '-';
	size_t whole = digits_at(s + len, n - len);
	if (whole == 0)
		return 0;
	len += whole;
	size_t point = len;
	if (len < n && s[len] == '.') {
		size_t fraction = digits_at(s + len + 1, n - len - 1);
		if (fraction == 0)
			return 0;
		len += 1 + fraction;
	}
	if (len > NUMFMT_MAX)
		return 0;
	/* strtod's decimal point is the locale's: give it that one. */
	const char *decimal = localeconv()->decimal_point;
	size_t decimal_length = strlen(decimal);
	char text[NUMFMT_MAX + 16];
	if (decimal_length > 8)
		return 0;
	memcpy(text, s, point);
	size_t at = point;
	if (point < len) {
		memcpy(text + at, decimal, decimal_length);
		at += decimal_length;
		memcpy(text + at, s + point + 1, len - point - 1);
		at += len - point - 1;
	}
	text[at] = '\0';
	double v = strtod(text, NULL);
	if (!isfinite(v))
		return 0;
	*out = v;
	return len;
}
