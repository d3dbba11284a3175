/*
 * pin: a hand or a foot held to a target, a head that looks (choreo(5) "A pin").
 *
 * Two layers. The solvers are pure functions of world points: they say how
 * the pinned bones turn (an arc: a unit axis and an angle) or that the pin
 * does nothing at this frame, and need no model, so the unit tests check them
 * against numbers worked out by hand. pin_character() applies a character's
 * pins, in order, to its world frames as the skeleton left them, each on the
 * pose the ones before it left (the pose makes the shape frames after); a
 * target reads the bones of the world array as they stand (track.h's
 * tracked points, as the camera's keys do).
 *
 * Thresholds are those of choreo(5) "A pin": lengths below 1e-9 make a pin do nothing;
 * two unit directions closer than 1e-12 need no turn, opposite ones within 1e-12
 * turn 180 degrees about a × x (a × z when a is within 1e-12 of ±x).
 */
#ifndef CHOREO_EVAL_PIN_H
#define CHOREO_EVAL_PIN_H

#include <stdbool.h>

#include "../model.h"
#include "track.h"

/* A turn about a unit axis by an angle in degrees, in [0, 180]. */
typedef struct {
	vec3 axis;
	double angle;
} arc;

/* The shortest arc that takes unit a to unit b (choreo(5) "A pin"). */
arc arc_between(vec3 a, vec3 b);
/* The rotation of w of the arc's angle about its axis (w 1: the arc). */
quat arc_part(arc r, double w);

/*
 * A two-bone pin's turns: A (pivot p0) about p0, then B (pivot m, end e)
 * about its pivot as A's turn leaves it; `pole` is the point the middle
 * joint bends toward (the caller passes m for none). False: the pin does
 * nothing at this frame. `middle` and `end` (may be NULL) get m' and e'.
 */
typedef struct {
	arc a, b;
	vec3 middle, end;
} two_bone_turns;

bool pin_two_bone(vec3 p0, vec3 m, vec3 e, vec3 target, vec3 pole, two_bone_turns *out);

/* An aim: the bone's world axis (not normalized), its pivot and the target.
 * False (nothing) when the target is within 1e-9 of the pivot or the axis
 * is shorter than 1e-9. */
bool pin_aim(vec3 axis, vec3 pivot, vec3 target, arc *out);

/*
 * The world frames of bones [first, end) of a character turned by q about
 * `center`: each frame followed by that rotation.
 */
void turn_bones(affine *world, size_t first, size_t end, quat q, vec3 center);

/*
 * Applies character ch's pins at `frame` to its world frames (world, the
 * character's part of the pose's array). `tracked` reads the targets' points
 * from the pose's whole world array.
 */
void pin_character(const character *ch, double frame, affine *world,
		   const tracked_world *tracked);

#endif
