#include "check.h"

#include <assert.h>

#include "../base/numfmt.h"
#include "../eval/track.h"

/* v as the scene text writes it: each coordinate rounded to 6 decimals. */
static vec3 as_written(vec3 v)
{
	double c[3] = {v.x, v.y, v.z};
	for (int i = 0; i < 3; i++) {
		char text[NUMFMT_MAX];
		size_t n = numfmt(text, c[i]);
		size_t read = numread(text, n, &c[i]);
		assert(read == n); /* numread reads what numfmt writes */
		(void)read;
	}
	return vec3_make(c[0], c[1], c[2]);
}

/* Why a camera cannot aim, in doubles or as its text is written; NULL: it can. */
static const char *aim_degeneracy(vec3 location, vec3 look_at, vec3 sky)
{
	const char *why = camera_degeneracy(location, look_at, sky);
	return why ? why
		   : camera_degeneracy(as_written(location), as_written(look_at),
				       as_written(sky));
}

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
		const char *why = aim_degeneracy(location, look_at, sky);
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
