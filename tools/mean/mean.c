#include "mean.h"

void mean_add_row16(uint32_t *sums, const unsigned char *row, size_t count)
{
	for (size_t i = 0; i < count; i++)
		sums[i] += (uint32_t)row[2 * i] << 8 | row[2 * i + 1];
}

void mean_row(uint8_t *out, const uint32_t *sums, size_t count, unsigned n)
{
	for (size_t i = 0; i < count; i++)
		out[i] = mean_of_sum(sums[i], n);
}
