/*
 * ease: how a segment of a SubAction or of a track moves in time.
 *
 * Pure. u in [0, 1] is how far into the segment, u' how far the values have
 * gone. One formula for SubActions and keys alike (choreo(5) "TIMING"):
 * an easing [in, out] is the cubic Bezier in time with control values 0,
 * (1 - in) / 3, (2 + out) / 3, 1:
 *
 *     u' = (1-u)^2 u (1 - in) + (1-u) u^2 (2 + out) + u^3
 *
 * With in = out = e this is exactly (1 - e) u + e (3u^2 - 2u^3), and that is
 * how it is computed then, so that a single `ease: e` keeps its numbers.
 * in = 0 leaves linearly, in = 1 eases in; out likewise at the arrival. u' is
 * nondecreasing; u = 0 gives 0 and u = 1 gives 1.
 */
#ifndef CHOREO_EVAL_EASE_H
#define CHOREO_EVAL_EASE_H

#include "../model.h"

double ease_apply(easing e, double u);

#endif
