/*
 * numfmt: the one number formatter of choreo's text output.
 *
 * numfmt(out, v) writes v as C's printf("%.6f") would in the C locale (correct
 * rounding of the exact binary value, ties to even), then drops trailing zeros
 * and a trailing point, and folds "-0" into "0". It never writes an exponent and
 * never depends on the locale. v must be finite. out must hold NUMFMT_MAX bytes;
 * the text is not terminated; the return value is its length.
 */
#ifndef CHOREO_NUMFMT_H
#define CHOREO_NUMFMT_H

#include <stddef.h>

/* sign, 309 integer digits, point, 6 decimals */
enum { NUMFMT_MAX = 320 };

size_t numfmt(char *out, double v);

/*
 * numread: the reverse, for readers of choreo's own text. Reads at s (n bytes
 * available, no terminator needed) a number in the grammar numfmt writes,
 * -?[0-9]+(\.[0-9]+)?: no '+', no exponent, no bare point, at most NUMFMT_MAX
 * characters. Returns the characters read, or 0 when no such number starts at
 * s or its value is not finite; *out gets the nearest double, whatever the
 * locale.
 */
size_t numread(const char *s, size_t n, double *out);

#endif
