#include "model.h"

const double channel_rest[CH_COUNT] = {0, 0, 0, 0, 0, 0, 1, 1, 1};

void model_free(model *m)
{
	if (m)
		arena_free(m->arena);
}
