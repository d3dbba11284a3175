/*
 * shutter: the times of motion blur's samples (choreo(5) "motion_blur").
 *
 * Frame f of a model with N = m->blur_samples samples and shutter S is the
 * mean of N images at f + S (j / (N - 1) - 1/2), j = 0..N-1, each time
 * clamped to [0, F - 1] (F the model's frames): the shutter opens half its
 * time before the frame and closes half after. Pure; m->blur_samples >= 2.
 */
#ifndef CHOREO_EVAL_SHUTTER_H
#define CHOREO_EVAL_SHUTTER_H

#include "../model.h"

double shutter_sample_time(const model *m, long frame, int sample);

#endif
