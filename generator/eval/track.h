/*
 * track evaluation: a keyed field at a frame (SPEC section 3, "Keys").
 *
 * Before the first key the first value, after the last the last; in between
 * linear, eased by the arriving key's ease. Pure, O(log keys).
 *
 * track_points_at is the same rule over each key's point at the frame being
 * made (SPEC 11: a key may track a character): `point` gives it, for the key
 * and `context`, and is asked only for the keys the frame needs.
 */
#ifndef CHOREO_EVAL_TRACK_H
#define CHOREO_EVAL_TRACK_H

#include "../model.h"

vec3 track_at(const track *t, double frame);

typedef vec3 (*key_point)(const track_key *key, const void *context);
vec3 track_points_at(const track *t, double frame, key_point point,
		     const void *context);

/* Whether the keys give t's value at `frame` exactly (at a key, before the
 * first, after the last) and it tracks nothing there; then *out is it. */
bool track_exact_at(const track *t, double frame, vec3 *out);

#endif
