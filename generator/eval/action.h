/*
 * action evaluation: a bone role's channel values at an action time (SPEC 3).
 *
 * Pure: reads the action, writes CH_COUNT values into `out` (caller's array).
 * Before the first entry, and for a role the action does not list, every
 * channel is at rest; after the last entry the last targets stay.
 */
#ifndef CHOREO_EVAL_ACTION_H
#define CHOREO_EVAL_ACTION_H

#include "../model.h"

void action_channels(const action *a, int role, double time,
		     double out[CH_COUNT]);

#endif
