#include "check.h"

#include <assert.h>

#include "../eval/track.h"

bool check_camera_aim(const model *m, diag_list *d)
{
	const camera *c = &m->camera;
	assert(c->place_count >= 1 && c->places);
	for (size_t i = 0; i < c->place_count; i++) {
		double frame = c->places[i].frame;
		vec3 location, look_at, sky;
		if (!track_exact_at(&c->location, frame, &location) ||
		    !track_exact_at(&c->look_at, frame, &look_at) ||
		    !track_exact_at(&c->sky, frame, &sky))
			continue;
		const char *why = camera_degeneracy(location, look_at, sky);
		if (why) {
			diag_error(d, c->places[i].at, "the camera cannot aim: %s", why);
			return false;
		}
	}
	return true;
}

model *check_load(const char *path, const load_options *options, diag_list *d)
{
	model *m = choreo_load(path, options, d);
	if (m && !check_camera_aim(m, d)) {
		model_free(m);
		return NULL;
	}
	return m;
}
