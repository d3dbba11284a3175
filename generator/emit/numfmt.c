#include "numfmt.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

typedef unsigned __int128 u128;

static size_t write_u64(char *out, uint64_t n)
{
	char digits[20];
	size_t len = 0;
	do {
		digits[len++] = (char)('0' + n % 10);
		n /= 10;
	} while (n);
	for (size_t i = 0; i < len; i++)
		out[i] = digits[len - 1 - i];
	return len;
}

/* Appends ".dddddd" without its trailing zeros; nothing for 0. */
static size_t write_fraction(char *out, uint32_t micros)
{
	if (micros == 0)
		return 0;
	char digits[6];
	for (int i = 5; i >= 0; i--) {
		digits[i] = (char)('0' + micros % 10);
		micros /= 10;
	}
	size_t len = 6;
	while (digits[len - 1] == '0')
		len--;
	out[0] = '.';
	memcpy(out + 1, digits, len);
	return len + 1;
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

size_t numfmt(char *out, double v)
{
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
	if (micros == 0) {
		out[0] = '0';
		return 1;
	}
	size_t len = 0;
	if (negative)
		out[len++] = '-';
	len += write_u64(out + len, (uint64_t)(micros / 1000000u));
	len += write_fraction(out + len, (uint32_t)(micros % 1000000u));
	return len;
}
