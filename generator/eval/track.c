#include "track.h"

#include "action.h"

vec3 track_at(const track *t, double frame)
{
	const track_key *keys = t->keys;
	if (frame <= keys[0].frame)
		return keys[0].value;
	if (frame >= keys[t->count - 1].frame)
		return keys[t->count - 1].value;
	size_t lo = 0, hi = t->count - 1; /* keys[lo] <= frame < keys[hi] */
	while (hi - lo > 1) {
		size_t mid = lo + (hi - lo) / 2;
		if (keys[mid].frame <= frame)
			lo = mid;
		else
			hi = mid;
	}
	double u = (frame - keys[lo].frame) / (keys[hi].frame - keys[lo].frame);
	return vec3_lerp(keys[lo].value, keys[hi].value,
			 ease_apply(u, keys[hi].ease));
}
