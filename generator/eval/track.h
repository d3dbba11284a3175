/*
 * track evaluation: a keyed field at a frame (SPEC section 3, "Keys").
 *
 * Before the first key the first value, after the last the last; in between
 * linear, eased by the arriving key's ease. Pure, O(log keys).
 */
#ifndef CHOREO_EVAL_TRACK_H
#define CHOREO_EVAL_TRACK_H

#include "../model.h"

vec3 track_at(const track *t, double frame);

#endif
