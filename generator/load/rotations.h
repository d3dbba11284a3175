/*
 * rotations: reading rotation triples (choreo(5) "A rotation"), for a figure's rest
 * `rotate:` and a SubAction's `rotations:`.
 *
 * Internal to load/. The readers record a diagnostic at the offending node and
 * return false on bad input. Angles a triple leaves out are left as they were
 * in `angles` (the caller fills in rest or kept values first); `given` (may be
 * NULL) marks the ones read.
 */
#ifndef CHOREO_LOAD_ROTATIONS_H
#define CHOREO_LOAD_ROTATIONS_H

#include "loader.h"
#include "ynode.h"

/* One mapping of roll, tilt and swivel; `what` names it in messages. */
bool read_rotation_triple(loader *l, const ynode *n, const char *what, double angles[3],
			  bool given[3]);
/* A list of 1 to ROTATIONS_MAX triples; `what` is the list's key. Sets
 * *count to the list's length. */
bool read_rotation_list(loader *l, const ynode *n, const char *what,
			double angles[ROTATIONS_MAX][3], bool given[ROTATIONS_MAX][3],
			int *count);
/* A `rotate:` value (a figure's rest, a prop's attach): one triple, or a
 * list of 1 to ROTATIONS_MAX applied in order; out gets every triple, zero
 * where the list is shorter. */
bool read_rotate(loader *l, const ynode *n, vec3 out[ROTATIONS_MAX]);

#endif
