#include "model.h"

const double channel_rest[CH_COUNT] = {0, 0, 0, 0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0};

quat channels_rotation(const double ch[CH_COUNT])
{
	quat q = quat_identity();
	for (int t = 0; t < ROTATIONS_MAX; t++)
		q = quat_then(q, quat_roll_tilt_swivel(ch[channel_angle(t, 0)],
						       ch[channel_angle(t, 1)],
						       ch[channel_angle(t, 2)]));
	return q;
}

void model_free(model *m)
{
	if (m)
		arena_free(m->arena);
}
