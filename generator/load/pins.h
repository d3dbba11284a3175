/*
 * pins: a character's `pins:` (choreo(5) "A pin") read and resolved.
 *
 * Internal to load/. load_pins reads the list of one character (its fields
 * and keyed tracks, `aim` and `keep`) into out->pins, from l->out; the names
 * (each pin's `bone`, and a target or pole that tracks a character) are
 * resolved by resolve_pins once every character is loaded, since a target
 * may name a character listed later. Errors, each at its node: an unknown
 * key, character, figure or bone; a two-bone pin on a bone without a parent
 * in its own figure; a weight outside [0, 1]; an `aim` of zero length.
 * `keep` is read for every pin and used by the two-bone ones only.
 */
#ifndef CHOREO_LOAD_PINS_H
#define CHOREO_LOAD_PINS_H

#include "loader.h"
#include "tracking.h"

bool load_pins(loader *l, const ynode *list, character *out);
/* `characters`: the choreography's `characters:` list, whose items are the
 * model's characters in order. */
bool resolve_pins(loader *l, resolver *r, const ynode *characters, model *m);

#endif
