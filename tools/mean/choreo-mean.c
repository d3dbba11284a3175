/*
 * choreo-mean: motion blur's last step (choreo-render(1) "MOTION BLUR"): the per-channel
 * mean of the PNGs of a frame's samples, written as one 8-bit PNG.
 *
 *   choreo-mean OUT.png SAMPLE.png...
 *
 * The samples are PNGs of one size and one colour type (grey or RGB, with or
 * without alpha; 8 or 16 bits, a palette expanded), as POV-Ray writes them
 * with +FN16; OUT has their colour type at 8 bits, each value mean.h's exact
 * rounding of the samples' mean. Memory: a 32-bit sum per value of one image
 * and one row, whatever the number of samples. OUT is written where it is
 * named (the caller writes it under a temporary name and renames it), and
 * removed when it could not be written whole.
 * Exit status: 0 written; 1 a sample is not a PNG, cannot be read, or
 * differs from the first in size or colour type; 2 the command line is
 * wrong; 3 OUT cannot be written, or memory ran out. Each error one line on
 * standard error, `choreo-mean: error: MESSAGE`.
 */
#include <png.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../generator/base/arena.h"
#include "mean.h"

enum { EXIT_INPUT = 1, EXIT_USAGE = 2, EXIT_OUTPUT = 3 };

static int error(int status, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int error(int status, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	fputs("choreo-mean: error: ", stderr);
	vfprintf(stderr, fmt, ap);
	fputs("\n", stderr);
	va_end(ap);
	return status;
}

/* What the samples share: the first one's. */
typedef struct {
	png_uint_32 width, height;
	int color_type; /* after the expansions: GRAY, GRAY_ALPHA, RGB, RGB_ALPHA */
	size_t values;	/* per row: width times channels */
	uint32_t *sums; /* values * height */
} frame;

/* libpng's last error, said after the file's name. */
static char png_message[256];

static void png_failed(png_structp png, png_const_charp message)
{
	snprintf(png_message, sizeof(png_message), "%s", message);
	png_longjmp(png, 1);
}

static void png_warned(png_structp png, png_const_charp message)
{
	(void)png;
	(void)message;
}

/* Reads one sample, row by row, into the sums; the first sets the frame. */
static int add_sample(frame *f, const char *path, bool first)
{
	FILE *in = fopen(path, "rb");
	if (!in)
		return error(EXIT_INPUT, "cannot read '%s'", path);
	unsigned char signature[8];
	if (fread(signature, 1, 8, in) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
		fclose(in);
		return error(EXIT_INPUT, "'%s' is not a PNG", path);
	}
	png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, png_failed,
						 png_warned);
	png_infop info = png ? png_create_info_struct(png) : NULL;
	unsigned char *volatile row = NULL;
	volatile int status = EXIT_INPUT;
	if (!info) {
		status = error(EXIT_OUTPUT, "out of memory");
		goto done;
	}
	if (setjmp(png_jmpbuf(png))) {
		error(EXIT_INPUT, "cannot read the PNG '%s': %s", path, png_message);
		goto done;
	}
	png_init_io(png, in);
	png_set_sig_bytes(png, 8);
	png_read_info(png, info);
	png_set_expand(png); /* a palette to RGB, grey below 8 bits to 8, tRNS to alpha */
	png_set_expand_16(png); /* 8 bits to 16: v * 257 */
	png_read_update_info(png, info);
	png_uint_32 width = png_get_image_width(png, info);
	png_uint_32 height = png_get_image_height(png, info);
	int type = png_get_color_type(png, info);
	size_t values = (size_t)width * png_get_channels(png, info);
	if (first) {
		f->width = width;
		f->height = height;
		f->color_type = type;
		f->values = values;
		f->sums = xcalloc(values * height, sizeof(uint32_t));
		if (!f->sums) {
			status = error(EXIT_OUTPUT, "out of memory");
			goto done;
		}
	} else if (width != f->width || height != f->height || type != f->color_type) {
		error(EXIT_INPUT,
		      "'%s' is %ux%u (colour type %d), not %ux%u (colour type %d) "
		      "as the first sample",
		      path, (unsigned)width, (unsigned)height, type, (unsigned)f->width,
		      (unsigned)f->height, f->color_type);
		goto done;
	}
	if (png_get_interlace_type(png, info) != PNG_INTERLACE_NONE) {
		error(EXIT_INPUT, "'%s' is interlaced", path);
		goto done;
	}
	row = xmalloc(2 * values);
	if (!row) {
		status = error(EXIT_OUTPUT, "out of memory");
		goto done;
	}
	for (png_uint_32 y = 0; y < height; y++) {
		png_read_row(png, row, NULL);
		mean_add_row16(f->sums + (size_t)y * values, row, values);
	}
	status = 0;
done:
	free(row);
	png_destroy_read_struct(&png, info ? &info : NULL, NULL);
	fclose(in);
	return status;
}

/* The mean of n samples, at 8 bits, into path. */
static int write_mean(const frame *f, unsigned n, const char *path)
{
	FILE *out = fopen(path, "wb");
	if (!out)
		return error(EXIT_OUTPUT, "cannot write '%s'", path);
	png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, png_failed,
						  png_warned);
	png_infop info = png ? png_create_info_struct(png) : NULL;
	uint8_t *row = xmalloc(f->values);
	volatile int status = EXIT_OUTPUT;
	if (!info || !row) {
		error(EXIT_OUTPUT, "out of memory");
		goto done;
	}
	if (setjmp(png_jmpbuf(png))) {
		error(EXIT_OUTPUT, "cannot write the PNG '%s': %s", path, png_message);
		goto done;
	}
	png_init_io(png, out);
	/* zlib's level 3: half the time of its default 6 for a tenth more bytes */
	png_set_compression_level(png, 3);
	png_set_IHDR(png, info, f->width, f->height, 8, f->color_type, PNG_INTERLACE_NONE,
		     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
	png_write_info(png, info);
	for (png_uint_32 y = 0; y < f->height; y++) {
		mean_row(row, f->sums + (size_t)y * f->values, f->values, n);
		png_write_row(png, row);
	}
	png_write_end(png, NULL);
	status = 0;
done:
	png_destroy_write_struct(&png, info ? &info : NULL);
	free(row);
	if (fclose(out) != 0 && status == 0)
		status = error(EXIT_OUTPUT, "cannot write '%s'", path);
	if (status != 0)
		remove(path);
	return status;
}

int main(int argc, char **argv)
{
	if (argc == 2 && (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0)) {
		puts("usage: choreo-mean OUT.png SAMPLE.png...\n"
		     "  writes the per-channel mean of the samples, rounded to 8 bits");
		return fflush(stdout) == 0 && !ferror(stdout) ? 0 : EXIT_OUTPUT;
	}
	if (argc < 3)
		return error(EXIT_USAGE, "usage: choreo-mean OUT.png SAMPLE.png...");
	if (argc - 2 > MEAN_MAX_IMAGES)
		return error(EXIT_USAGE, "more than %d samples", MEAN_MAX_IMAGES);
	frame f = {0};
	int status = 0;
	for (int i = 2; status == 0 && i < argc; i++)
		status = add_sample(&f, argv[i], i == 2);
	if (status == 0)
		status = write_mean(&f, (unsigned)(argc - 2), argv[1]);
	free(f.sums);
	return status;
}
