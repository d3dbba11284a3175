/*
 * script evaluation: a frame to (action, action time), SPEC section 3.
 *
 * Pure and O(log entries): a binary search over the script's prefix sums, so
 * any frame of any script costs the same.
 */
#ifndef CHOREO_EVAL_SCRIPT_H
#define CHOREO_EVAL_SCRIPT_H

#include "../model.h"

typedef struct {
	const action *action; /* NULL: the figure stays at rest */
	size_t entry;         /* index of the active entry, as written */
	double time;          /* action time a */
	double k;             /* translation factor */
} script_point;

/* Past the last entry the last entry's action at its length L. */
script_point script_at(const script *s, double frame);

#endif
