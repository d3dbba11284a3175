/*
 * tracking: the names of a tracking camera resolved (choreo(5) "A tracking target").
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

/* The sorted tables of one model's characters, from l->scratch; NULL when
 * out of memory (reported). */
typedef struct resolver resolver;
resolver *resolver_new(loader *l, const model *m);

bool resolve_camera_tracking(resolver *r, const ynode *camera_node, model *m);

/* The keys of `field` of a keyed thing (owner: the mapping with `keys:` or the
 * fields themselves), as read_tracks read them: each tracking key's target
 * filled. Without `bone`, to_patriarch aims at the patriarch's end; else the
 * target is the path position. */
bool resolve_field(resolver *r, const ynode *owner, const char *field, const track *t,
		   bool to_patriarch);
/* One mapping with `character` and an optional `bone` into t, as above. */
bool resolve_target(resolver *r, const ynode *n, bool to_patriarch, track_target *t);
/* A bone `FIGURE/BONE` or `BONE` (of its own figure) of character c. */
bool resolve_bone(resolver *r, size_t c, const ynode *n, long *out);

#endif
