/*
 * ease: how a segment of a SubAction or of a track moves in time.
 *
 * Pure. u in [0, 1] is how far into the segment, u' how far the values have
 * gone. One formula for SubActions and keys alike (SPEC section 3):
 *
 *     u' = (1 - e) u + e (3u^2 - 2u^3)     e = 0 linear .. 1 eased in and out
 *
 * u = 0 gives 0 and u = 1 gives 1 for every e. An easing holds both ends
 * (model.h); the files give one number today, so in equals out.
 */
#ifndef CHOREO_EVAL_EASE_H
#define CHOREO_EVAL_EASE_H

#include "../model.h"

double ease_apply(easing e, double u);

#endif
