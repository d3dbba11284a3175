#include "track.h"

#include <assert.h>

#include "ease.h"
#include "search.h"

vec3 track_at(const track *t, double frame)
{
	const track_key *keys = t->keys;
	assert(t->count >= 1);
	if (frame <= keys[0].frame)
		return keys[0].value;
	if (frame >= keys[t->count - 1].frame)
		return keys[t->count - 1].value;
	/* strictly inside: keys[lo].frame <= frame < keys[hi].frame */
	size_t hi = search_at_or_before(&keys[0].frame, t->count, sizeof(keys[0]),
					frame);
	size_t lo = hi - 1;
	double u = (frame - keys[lo].frame) / (keys[hi].frame - keys[lo].frame);
	return vec3_lerp(keys[lo].value, keys[hi].value,
			 ease_apply(keys[hi].ease, u));
}
