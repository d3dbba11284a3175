/*
 * bvh: a Biovision Hierarchy motion capture file read into memory (choreo(1)
 * "CHOREO IMPORT").
 *
 * bvh_read() reads a file, bvh_parse() the same bytes from memory (`path`
 * only names them in messages). Both return an owned take, freed by bvh_free()
 * (which takes NULL), or NULL after recording at least one diagnostic with its
 * 1-based line and column. Nothing is returned from a file that did not read
 * to its end: a take is whole or absent.
 *
 * What is read: HIERARCHY, exactly one ROOT, JOINT and End Site blocks in
 * braces, OFFSET, CHANNELS of 3 or 6 distinct channels in any order, MOTION,
 * `Frames:`, `Frame Time:` and one row of numbers per frame. Line ends are LF,
 * CRLF or CR, mixed at will; blank lines in the motion are not rows; keywords
 * are matched without regard to case. The take keeps the file's own values:
 * right-handed, y up, in the file's units (the import converts).
 */
#ifndef CHOREO_LOAD_BVH_H
#define CHOREO_LOAD_BVH_H

#include <assert.h>
#include <stddef.h>

#include "../base/diag.h"
#include "../base/limits.h"

/* Joints are bones (MAX_FIGURE_BONES, chains MAX_CHAIN_DEPTH deep), and a
 * bone's SubActions are a list (MAX_LIST_ITEMS frames): base/limits.h. */

/* A channel: position or rotation about an axis (0 x, 1 y, 2 z). */
typedef struct {
	int axis;
	int rotation; /* 1 rotation, 0 position */
} bvh_channel;

typedef struct {
	const char *name; /* as written; NULL for an End Site */
	int parent;	  /* index into the take's nodes; -1 for the ROOT */
	int depth;	  /* 0 for the ROOT */
	double offset[3];
	int channel_count; /* 0 (End Site), 3 or 6 */
	bvh_channel channels[6];
	size_t first_column; /* where its channels start in a frame's row */
	int line, column;    /* of its ROOT, JOINT or End word */
} bvh_node;

typedef struct {
	bvh_node *nodes; /* file order: depth first, parents first */
	size_t node_count;
	size_t column_count; /* numbers in a row: the sum of the channels */
	long frame_count;
	double frame_time; /* seconds, positive */
	double *motion;	   /* frame_count rows of column_count numbers */
	int frame_time_line, frame_time_column;
} bvh;

/* Every number is at most BVH_MAX_MAGNITUDE in size, a length once multiplied
 * by length_scale (the import's --scale), so that whatever the import writes
 * (an angle unwrapped over every frame, a position channel minus its OFFSET)
 * stays within the MAX_MAGNITUDE that choreo reads. */
#define BVH_MAX_MAGNITUDE (MAX_MAGNITUDE / 2)

bvh *bvh_read(const char *path, double length_scale, diag_list *d);
bvh *bvh_parse(const char *path, const char *text, size_t length, double length_scale,
	       diag_list *d);
void bvh_free(bvh *b);

/* The value of frame f's column c. */
static inline double bvh_value(const bvh *b, long f, size_t c)
{
	assert(f >= 0 && f < b->frame_count && c < b->column_count);
	return b->motion[(size_t)f * b->column_count + c];
}

#endif
