/*
 * track evaluation: a keyed field at a frame (choreo(5) "Animated values").
 *
 * Before the first key the first value, after the last the last; in between
 * linear, eased by the arriving key's ease, or with t->spline the cubic
 * Hermite curve of choreo(5) "TIMING" through the keys' values: on [f_i, f_{i+1}], with
 * h = f_{i+1} - f_i and s the arriving key's eased u,
 *
 *     (2s^3 - 3s^2 + 1) v_i + (s^3 - 2s^2 + s) h m_i
 *         + (-2s^3 + 3s^2) v_{i+1} + (s^3 - s^2) h m_{i+1},
 *
 * the tangent m_i = (v_{i+1} - v_{i-1}) / (f_{i+1} - f_{i-1}), one-sided at
 * the first and last key, each component held inside [t->lo, t->hi] (a
 * curve can swing past its keys: a light's falloff past 90, a colour below
 * 0). Pure, O(log keys).
 *
 * track_points_at is the same rule over each key's point at the frame being
 * made (choreo(5) "A tracking target": a key may track a character): `point` gives it,
 * for the key and `context`, and is asked only for the keys the frame needs (with a
 * spline, the neighbours' too: up to four).
 */
#ifndef CHOREO_EVAL_TRACK_H
#define CHOREO_EVAL_TRACK_H

#include "../model.h"

vec3 track_at(const track *t, double frame);

typedef vec3 (*key_point)(const track_key *key, const void *context);
vec3 track_points_at(const track *t, double frame, key_point point, const void *context);

/*
 * A tracked key's point (choreo(5) "A tracking target") read from posed bones: the world
 * frames of every character's bones in order and each character's path position. The
 * target's bone end (its path position for bone -1) plus the key's offset;
 * the key's value itself when it tracks nothing. A key_point for
 * track_points_at, with a tracked_world as its context.
 */
typedef struct {
	const model *model;
	const affine *world;
	const vec3 *positions;
} tracked_world;

vec3 tracked_point(const track_key *key, const void *tracked_world);

/*
 * Whether a track of plain values (no tracked key) keeps one value over the
 * segment from key i to key i + 1: equal values and, with a spline, zero
 * tangents at both ends (i + 1 < t->count).
 */
bool track_segment_still(const track *t, size_t i);

/* Whether the keys give t's value at `frame` exactly (at a key, before the
 * first, after the last) and it tracks nothing there; then *out is it. */
bool track_exact_at(const track *t, double frame, vec3 *out);

#endif
