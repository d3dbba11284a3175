/*
 * props: a choreography's `props:` (choreo(5) "A prop") read and resolved.
 *
 * Internal to load/. load_props reads the list into m->props, from l->out:
 * each prop's name (unique), its look (a shape and a color or texture,
 * checked as a bone's), its own place (`at`, `rotate`, `scale`, or `keys:`
 * of them) and its `attach:` entries, whose frames strictly increase. The
 * characters and bones the entries name are resolved by resolve_props once
 * every character is loaded; without `bone` an entry rides the character's
 * path frame.
 */
#ifndef CHOREO_LOAD_PROPS_H
#define CHOREO_LOAD_PROPS_H

#include "loader.h"
#include "tracking.h"

bool load_props(loader *l, const ynode *list, model *m);
bool resolve_props(resolver *r, const ynode *list, model *m);

#endif
