/*
 * mean (tools/mean): motion blur's per-channel mean of 16-bit samples
 * rounded to 8 bits, out = floor(255 S / (65535 N) + 1/2), worked by hand.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "../../tools/mean/mean.h"

/* One sample: a 16-bit value to 8 bits, v / 257 rounded. */
static void one_sample_rounds_to_nearest(void **state)
{
	(void)state;
	assert_int_equal(mean_of_sum(0, 1), 0);
	assert_int_equal(mean_of_sum(65535, 1), 255);
	assert_int_equal(mean_of_sum(257 * 100, 1), 100); /* an 8-bit value, exact */
	/* half a level is 128.5: 128 rounds down, 129 up */
	assert_int_equal(mean_of_sum(128, 1), 0);
	assert_int_equal(mean_of_sum(129, 1), 1);
}

/* Two samples: 0 and 65535 are 127.5 levels, a half, rounded up to 128;
 * 0 and 65534 are 127.498, 127. */
static void halves_round_up(void **state)
{
	(void)state;
	assert_int_equal(mean_of_sum(65535, 2), 128);
	assert_int_equal(mean_of_sum(65534, 2), 127);
}

/* The mean is of the 16-bit values, not of the samples rounded first: three
 * samples of 128 (0.498 of a level each) are 0.498, 0; 100, 100 and 190 are
 * 0, 0 and 1 rounded one by one (a mean of 0.33: 0), but their mean 130 is
 * 0.506 of a level: 1. */
static void mean_before_rounding(void **state)
{
	(void)state;
	assert_int_equal(mean_of_sum(3 * 128, 3), 0);
	assert_int_equal(mean_of_sum(100 + 100 + 190, 3), 1);
	/* 64 samples at full scale: the largest sum */
	assert_int_equal(mean_of_sum(64u * 65535, 64), 255);
}

static void rows(void **state)
{
	(void)state;
	/* big-endian 16-bit: 0x0101 = 257, 0xffff, 0x0080 = 128 */
	const unsigned char a[] = {0x01, 0x01, 0xff, 0xff, 0x00, 0x80};
	const unsigned char b[] = {0x01, 0x01, 0x00, 0x00, 0x00, 0x81};
	uint32_t sums[3] = {0};
	uint8_t out[3];
	mean_add_row16(sums, a, 3);
	mean_add_row16(sums, b, 3);
	assert_int_equal(sums[0], 514);
	assert_int_equal(sums[1], 65535);
	assert_int_equal(sums[2], 257);
	mean_row(out, sums, 3, 2);
	assert_int_equal(out[0], 1);   /* 257: exactly level 1 */
	assert_int_equal(out[1], 128); /* 127.5 up */
	assert_int_equal(out[2], 1);   /* a mean of 128.5, half a level: up */
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(one_sample_rounds_to_nearest),
		cmocka_unit_test(halves_round_up),
		cmocka_unit_test(mean_before_rounding),
		cmocka_unit_test(rows),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
