#include "track.h"

#include <assert.h>

#include "ease.h"
#include "search.h"

static vec3 key_value(const track_key *key, const void *context)
{
	(void)context;
	return key->value;
}

vec3 track_at(const track *t, double frame)
{
	return track_points_at(t, frame, key_value, NULL);
}

vec3 track_points_at(const track *t, double frame, key_point point,
		     const void *context)
{
	const track_key *keys = t->keys;
	assert(t->count >= 1);
	if (frame <= keys[0].frame)
		return point(&keys[0], context);
	if (frame >= keys[t->count - 1].frame)
		return point(&keys[t->count - 1], context);
	/* strictly inside: keys[lo].frame <= frame < keys[hi].frame */
	size_t hi = search_at_or_before(&keys[0].frame, t->count, sizeof(keys[0]),
					frame);
	assert(hi > 0 && hi < t->count); /* strictly inside the keys */
	size_t lo = hi - 1;
	assert(keys[lo].frame < keys[hi].frame);
	double u = (frame - keys[lo].frame) / (keys[hi].frame - keys[lo].frame);
	return vec3_lerp(point(&keys[lo], context), point(&keys[hi], context),
			 ease_apply(keys[hi].ease, u));
}

bool track_exact_at(const track *t, double frame, vec3 *out)
{
	assert(t->count >= 1);
	const track_key *keys = t->keys;
	size_t n = search_at_or_before(&keys[0].frame, t->count, sizeof(keys[0]),
				       frame);
	const track_key *k = &keys[n ? n - 1 : 0]; /* the key in force */
	if (k->target || (n > 0 && n < t->count && k->frame != frame))
		return false;
	*out = k->value;
	return true;
}
