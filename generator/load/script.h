/*
 * script: one figure's script read into prefix sums (choreo(5) "TIMING").
 *
 * Internal to load/. load_script() reads a script list, each entry NAME,
 * [NAME, FRAMES], [NAME, FRAMES, HOLD] or a mapping with `action`, `frames`,
 * `hold`, `repeat`, `mirror`, `phase`, `reverse`, `blend` and `clip`
 * (choreo(5) "A script entry");
 * loads each action for the figure's class; and fills `out` (model.h's
 * script: per entry its action, F, F + H, repeat, start C_k, translation
 * factor k and play options) with arrays from l->out. Repeats are not
 * expanded.
 * False after recording why at the offending node.
 */
#ifndef CHOREO_LOAD_SCRIPT_H
#define CHOREO_LOAD_SCRIPT_H

#include "loader.h"

bool load_script(loader *l, const ynode *list, const figure *f, script *out);

#endif
