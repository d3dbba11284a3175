/*
 * plan: a BVH take turned into what `choreo import` writes (choreo(1) "CHOREO IMPORT"),
 * in memory, before anything is written.
 *
 * import_plan_make() borrows the take for the plan's life and returns an
 * owned plan (import_plan_free() takes NULL), or NULL after recording why at
 * the take's positions (limits past choreo(5) "LIMITS", numbers past 1e9 once scaled).
 * It converts to POV-Ray's space: z of every OFFSET and position negated, X
 * and Y rotation angles negated, Z kept, lengths times the scale. Bones are in
 * depth-first order, parents first; a joint's link bones to its further
 * children come right after it.
 */
#ifndef CHOREO_IMPORT_PLAN_H
#define CHOREO_IMPORT_PLAN_H

#include <assert.h>
#include <stdbool.h>

#include "../base/diag.h"
#include "../base/limits.h"
#include "../base/xform.h"
#include "bvh.h"

/*
 * A name made from `raw` (choreo(1) "CHOREO IMPORT"): each character outside the name
 * rule becomes `_` (a UTF-8 sequence is one character), `_` goes before a leading
 * digit or `-`, and the whole is cut to 63 characters. out holds 64 bytes.
 */
void import_make_name(const char *raw, char out[MAX_NAME_LENGTH + 1]);

/* One rotation triple of a bone (choreo(5) "A rotation"): per slot roll (y), tilt (x),
 * swivel (z), the row column that drives it, or -1 when it has none. */
typedef struct {
	int column[3];
} import_triple;

typedef struct {
	char name[MAX_NAME_LENGTH + 1];
	int parent;	       /* bone index, -1 for the ROOT */
	int node;	       /* the take's node; -1 for a link bone */
	int link_to;	       /* a link bone's child node in the take; -1 for a joint */
	bool ends_in_end_site; /* its extent is an End Site's OFFSET */
	vec3 position, extent;
	int triple_count; /* 0 to 3, in the order they apply */
	import_triple triples[3];
	int translate_column[3]; /* x, y, z: column, or -1 (no channel: 0) */
} import_bone;

typedef struct {
	const char *path; /* the take's file, for messages */
	const bvh *take;
	double scale;
	import_bone *bones;
	int bone_count;
	/* Per frame and column, the value written: a rotation channel's angle
	 * converted and unwrapped; a position channel's translate (the channel
	 * converted, minus the converted OFFSET). */
	double *values;
	vec3 lo, hi;	       /* the box of every pivot and end over every frame */
	vec3 rest_lo, rest_hi; /* the same in the rest pose (every channel 0) */
} import_plan;

import_plan *import_plan_make(const char *path, const bvh *take, double scale,
			      diag_list *d);
/* The same, with no bone named as one of the `taken` names (the figures of
 * the library the import writes into, its own among them: choreo would put
 * that figure in the bone's place): such a bone gets the smallest free
 * suffix, as a second bone of a name does. */
import_plan *import_plan_make_avoiding(const char *path, const bvh *take, double scale,
				       const char *const *taken, size_t taken_count,
				       diag_list *d);
void import_plan_free(import_plan *p);

/* A converted value of frame f's column c. */
static inline double import_value(const import_plan *p, long f, int c)
{
	assert(f >= 0 && f < p->take->frame_count);
	assert(c >= 0 && (size_t)c < p->take->column_count);
	return p->values[(size_t)f * p->take->column_count + (size_t)c];
}

/* The bone's local frame at captured frame f (frame -1: the rest pose). */
affine import_bone_local(const import_plan *p, const import_bone *b, long f);

/* The bone index of `name`, or -1. */
int import_bone_named(const import_plan *p, const char *name);

/*
 * The default contacts of --in-place: of the bones whose extent ends in an End
 * Site, the one with the lowest end in the rest pose on each side of the
 * ROOT's pivot (x below it, then above it). False when a side has none.
 */
bool import_default_contacts(const import_plan *p, int *left, int *right);

#endif
