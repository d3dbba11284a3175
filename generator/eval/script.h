/*
 * script evaluation: a frame to (action, action time), choreo(5) "TIMING"
 * and "A script entry" (mirror, phase, reverse, blend, clip), and a role's motion there.
 *
 * Pure and O(log entries): a binary search over the script's prefix sums, so
 * any frame of any script costs the same; the pose a blend starts from is the
 * end of the play before, found from the same prefix sums.
 */
#ifndef CHOREO_EVAL_SCRIPT_H
#define CHOREO_EVAL_SCRIPT_H

#include "../model.h"
#include "action.h"

/* One play of an action at one moment. */
typedef struct {
	const action *action; /* NULL: the figure at rest */
	double time;	      /* action time a, after phase and reverse */
	double k;	      /* translation factor */
	bool mirror;
} play_point;

typedef struct {
	const action *action; /* NULL: the figure stays at rest */
	size_t entry;	      /* index of the active entry, as written */
	double time;	      /* action time a, after phase and reverse */
	double k;	      /* translation factor */
	bool mirror;
	/* Inside a blend, the weight w of this play over `before`, the pose at
	 * the end of the play before (rest before the first); 1 outside one. */
	double weight;
	play_point before;
} script_point;

/* Past the last entry the last entry's action at its length L. */
script_point script_at(const script *s, double frame);

/* The play of script_point p itself, without its blend. */
play_point script_play(const script_point *p);

/*
 * A role's motion at a script point: its play (mirrored, the partner's values
 * reflected; its translation times the play's k) and, inside a blend, blended
 * from the play before (action.h's motion_blend).
 */
void script_point_motion(const script_point *sp, int role, motion *out);

#endif
