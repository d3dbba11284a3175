/*
 * easing: reading `ease:` (choreo(5) "TIMING"), on SubActions and on keys.
 *
 * Internal to load/. `ease: e` is [e, e]; `ease: [in, out]` a pair; each
 * between 0 and 1. Records a diagnostic at the offending node and returns
 * false on bad input.
 */
#ifndef CHOREO_LOAD_EASING_H
#define CHOREO_LOAD_EASING_H

#include "loader.h"
#include "ynode.h"

bool read_easing(loader *l, const ynode *n, easing *out);

#endif
