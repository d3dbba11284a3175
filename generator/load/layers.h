/*
 * layers: a character's `layers:` read into character->layers (choreo(5) "A layer").
 *
 * Internal to load/. Called once the character's bones, scripts and follow
 * chain are built. Each layer names a figure of the character (default its
 * own), roles of that figure's class as its mask (default every bone), a
 * mode, a start frame, a script (load_script: every entry form and option)
 * and a weight, fixed or keyed (linear). `unused(context, name)` tells a
 * figure that substitution, turned off, left out of the character: a layer
 * over it is left unused, not an error, as its scripts are. Allocates from
 * l->out; false after recording why at the offending node.
 */
#ifndef CHOREO_LAYERS_H
#define CHOREO_LAYERS_H

#include "loader.h"

typedef bool (*figure_left_out)(void *context, const char *figure_name);

/* `list` may be NULL (no layers). */
bool load_layers(loader *l, const ynode *list, character *c, figure_left_out unused,
		 void *context);

#endif
