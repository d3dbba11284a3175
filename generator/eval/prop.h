/*
 * prop: where a prop is at a frame (choreo(5) "A prop", "An attach entry").
 *
 * prop_place() is the prop's own place, `scale S rotate ROT translate at`
 * from its keyed fields. A prop's attach entries make it ride a bone (or a
 * character's path frame) from their frame on: W(f) = W_before(a), then the
 * inverse of the bone's world frame at a, then the bone's world frame at f.
 * The first two factors do not depend on f: prop_runs_new() works them out
 * once per entry (posing the model at each entry's frame through the
 * caller's pose_bodies, pins applied), so prop_at() finds the entry in force
 * by binary search and multiplies once: its cost grows with the log of the
 * number of entries, never with f. A bone frame that cannot be inverted at
 * an entry's frame (scaled to nothing) makes that entry hold the prop where
 * it was, as a letting go does.
 *
 * prop_runs_new() returns an owned object (NULL when memory runs out),
 * prop_runs_free() takes NULL. Everything else is pure; the tracked_world
 * views the pose's arrays, as the caller's pose_bodies fills them.
 */
#ifndef CHOREO_EVAL_PROP_H
#define CHOREO_EVAL_PROP_H

#include "../model.h"
#include "track.h"

affine prop_place(const prop *pr, double frame);

/* The frame an attach entry rides at the frame posed in `posed`: its bone's
 * world frame, or the character frame (rotate heading, translate the path
 * position) without a bone. */
affine attach_frame(const attach_entry *e, const tracked_world *posed, double frame);

typedef struct prop_runs prop_runs;
/* Poses the bodies (every character, pins applied) at `frame` into the
 * arrays `posed` views. */
typedef void (*pose_bodies_fn)(void *context, double frame);

prop_runs *prop_runs_new(const prop *pr, pose_bodies_fn pose_bodies, void *context,
			 const tracked_world *posed);
void prop_runs_free(prop_runs *r);

/* W(f): shape space to world, with the bodies posed at f in `posed`. */
affine prop_at(const prop *pr, const prop_runs *r, const tracked_world *posed,
	       double frame);

/* The attach entry in force at `frame` when the prop rides its target there
 * (prop_at then reads the target's frame from `posed`); NULL when the prop
 * stands at its own place or is held, which reads nothing posed. */
const attach_entry *prop_riding_at(const prop *pr, const prop_runs *r, double frame);

#endif
