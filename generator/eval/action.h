/*
 * action evaluation: a bone role's channel values at an action time
 * (choreo(5) "TIMING"), and its whole motion (slerped rotations: choreo(5)
 * "ACTION FILES"; mirrored: "A script entry").
 *
 * Pure: reads the action, writes into the caller's arrays. Before the first
 * entry, and for a role the action does not list, every channel is at rest;
 * after the last entry the last targets stay.
 */
#ifndef CHOREO_EVAL_ACTION_H
#define CHOREO_EVAL_ACTION_H

#include "../model.h"

/* Every channel interpolated channel by channel (the `euler` way). */
void action_channels(const action *a, int role, double time, double out[CH_COUNT]);

/*
 * A bone's motion: its channels, and when `slerped` its action rotation as a
 * quaternion instead of the angle channels (which then are not used).
 */
typedef struct {
	double ch[CH_COUNT];
	bool slerped;
	quat rotation;
} motion;

/* The motion of `role` at action time `time`: channel by channel, or for a
 * slerp action between a SubAction's ends, its rotation slerped. */
void action_motion(const action *a, int role, double time, motion *out);

/* Every channel at rest. */
void motion_rest(motion *out);

/* The action rotation as a quaternion, slerped or from the angle channels. */
quat motion_rotation(const motion *m);

/* The motion reflected through x = 0: every roll and swivel and the
 * translation's x negated, tilt and scale kept; a quaternion (w,x,-y,-z). */
void motion_mirror(motion *m);

/*
 * (1 - w) before + w now, channel by channel; the rotation by slerp (the
 * shorter arc) when `slerp` or when either side holds a slerped rotation.
 * `out` may be `now`.
 */
void motion_blend(const motion *before, const motion *now, double w, bool slerp,
		  motion *out);

/*
 * `over` (a layer's motion) added onto `base` by the fraction w (choreo(5)
 * "A layer", add): the rotation base's, then slerp(1, over's, w) along the shorter arc
 * (a quaternion, so the result is slerped); the translation base + w over
 * (over's already times its k); each scale base times 1 + w (over - 1).
 * `out` may be `base`.
 */
void motion_add(const motion *base, const motion *over, double w, motion *out);

#endif
