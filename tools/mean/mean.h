/*
 * mean: the per-channel mean of N images, as motion blur averages its
 * samples (choreo-render(1) "MOTION BLUR"), in integers, so that it is exact and the same
 * everywhere.
 *
 * The samples come as 16-bit values v_1 .. v_N of a channel (an 8-bit image
 * counts as v * 257, which is exact: 255 * 257 = 65535), summed into S; the
 * 8-bit result is the real mean scaled to 255, rounded to nearest, a half
 * rounded up:
 *   out = floor(255 S / (65535 N) + 1/2) = (510 S + 65535 N) div (131070 N)
 * For N = 1 it is the 16-bit value rounded to 8 bits, (510 v + 65535) div
 * 131070. S fits 32 bits for N <= MEAN_MAX_IMAGES; the products are taken in
 * 64.
 */
#ifndef CHOREO_MEAN_H
#define CHOREO_MEAN_H

#include <stddef.h>
#include <stdint.h>

enum { MEAN_MAX_IMAGES = 65536 };

/* The 8-bit mean of one channel from the sum of its n 16-bit values. */
static inline uint8_t mean_of_sum(uint32_t sum, unsigned n)
{
	return (uint8_t)((510u * (uint64_t)sum + 65535u * (uint64_t)n) /
			 (131070u * (uint64_t)n));
}

/* Adds one row of big-endian 16-bit samples (PNG's order: count values, two
 * bytes each) into sums. */
void mean_add_row16(uint32_t *sums, const unsigned char *row, size_t count);

/* out[i] = mean_of_sum(sums[i], n) for count values. */
void mean_row(uint8_t *out, const uint32_t *sums, size_t count, unsigned n);

#endif
