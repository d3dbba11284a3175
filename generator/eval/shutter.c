#include "shutter.h"

#include <assert.h>

double shutter_sample_time(const model *m, long frame, int sample)
{
	assert(m->blur_samples >= 2 && sample >= 0 && sample < m->blur_samples);
	double spread = (double)sample / (m->blur_samples - 1) - 0.5;
	double t = (double)frame + m->blur_shutter * spread;
	double last = (double)(m->frames - 1);
	return t < 0 ? 0 : t > last ? last : t;
}
