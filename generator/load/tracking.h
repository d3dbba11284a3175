/*
 * tracking: the names of a tracking camera resolved (SPEC 11).
 *
 * Internal to load/. read_tracks reads `location: {character, bone, offset}`
 * and `look_at: {...}` into keys whose target is still blank; once the
 * characters are loaded, resolve_camera_tracking fills every target of the
 * camera, reporting at its node an unknown character, figure or bone (with a
 * did-you-mean) or a bone that is not `FIGURE/BONE` or `BONE`. Lookups go
 * through sorted tables built once, so that many keys cost n log n.
 *
 * Without `bone`, look_at aims at the end of the character's patriarch and
 * location rides with its path position. `FIGURE/BONE` names a bone of a
 * figure of the character (a substitute, or its own figure); a figure that
 * substitution would have joined while it is off for the character stands
 * for the bone named like it, whose end is the target then.
 */
#ifndef CHOREO_TRACKING_H
#define CHOREO_TRACKING_H

#include "loader.h"

bool resolve_camera_tracking(loader *l, const ynode *camera_node, model *m);

#endif
