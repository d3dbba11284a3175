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

/* The tangent at key i from the points of its neighbours (choreo(5) "TIMING"). */
static vec3 tangent(const track_key *keys, size_t count, size_t i, vec3 before, vec3 here,
		    vec3 after)
{
	size_t a = i > 0 ? i - 1 : i, b = i + 1 < count ? i + 1 : i;
	vec3 from = i > 0 ? before : here, to = i + 1 < count ? after : here;
	return vec3_scale(vec3_sub(to, from), 1 / (keys[b].frame - keys[a].frame));
}

/* The Hermite curve on [keys[lo], keys[lo + 1]] at the eased s. */
static vec3 spline_at(const track *t, size_t lo, double s, key_point point,
		      const void *context)
{
	const track_key *keys = t->keys;
	size_t hi = lo + 1;
	vec3 v0 = point(&keys[lo], context), v1 = point(&keys[hi], context);
	vec3 before = lo > 0 ? point(&keys[lo - 1], context) : v0;
	vec3 after = hi + 1 < t->count ? point(&keys[hi + 1], context) : v1;
	double h = keys[hi].frame - keys[lo].frame;
	vec3 m0 = tangent(keys, t->count, lo, before, v0, v1);
	vec3 m1 = tangent(keys, t->count, hi, v0, v1, after);
	double s2 = s * s, s3 = s2 * s;
	vec3 out = vec3_scale(v0, 2 * s3 - 3 * s2 + 1);
	out = vec3_add(out, vec3_scale(m0, (s3 - 2 * s2 + s) * h));
	out = vec3_add(out, vec3_scale(v1, -2 * s3 + 3 * s2));
	return vec3_add(out, vec3_scale(m1, (s3 - s2) * h));
}

static double within(double v, double lo, double hi)
{
	return v < lo ? lo : v > hi ? hi : v;
}

/* The curve held inside the field's range. */
static vec3 held(vec3 v, double lo, double hi)
{
	return vec3_make(within(v.x, lo, hi), within(v.y, lo, hi), within(v.z, lo, hi));
}

vec3 track_points_at(const track *t, double frame, key_point point, const void *context)
{
	const track_key *keys = t->keys;
	assert(t->count >= 1);
	if (frame <= keys[0].frame)
		return point(&keys[0], context);
	if (frame >= keys[t->count - 1].frame)
		return point(&keys[t->count - 1], context);
	/* strictly inside: keys[lo].frame <= frame < keys[hi].frame */
	size_t hi = search_at_or_before(&keys[0].frame, t->count, sizeof(keys[0]), frame);
	assert(hi > 0 && hi < t->count); /* strictly inside the keys */
	size_t lo = hi - 1;
	assert(keys[lo].frame < keys[hi].frame);
	double u = (frame - keys[lo].frame) / (keys[hi].frame - keys[lo].frame);
	double s = ease_apply(keys[hi].ease, u);
	if (t->spline)
		return held(spline_at(t, lo, s, point, context), t->lo, t->hi);
	return vec3_lerp(point(&keys[lo], context), point(&keys[hi], context), s);
}

static bool same(vec3 a, vec3 b)
{
	return a.x == b.x && a.y == b.y && a.z == b.z;
}

bool track_segment_still(const track *t, size_t i)
{
	const track_key *k = t->keys;
	assert(i + 1 < t->count);
	if (!same(k[i].value, k[i + 1].value))
		return false;
	if (!t->spline)
		return true;
	/* the tangents at i and i + 1 are zero: their neighbours agree */
	bool before = i == 0 || same(k[i - 1].value, k[i + 1].value);
	bool after = i + 2 >= t->count || same(k[i + 2].value, k[i].value);
	return before && after;
}

vec3 tracked_point(const track_key *key, const void *context)
{
	const tracked_world *tw = context;
	const track_target *t = key->target;
	if (!t)
		return key->value;
	assert(t->character < tw->model->character_count);
	vec3 at = tw->positions[t->character];
	if (t->bone >= 0) {
		const character *ch = &tw->model->characters[t->character];
		assert((size_t)t->bone < ch->bone_count &&
		       t->world < tw->model->bone_count);
		at = affine_apply(tw->world[t->world], ch->bones[t->bone].bone->extent);
	}
	return vec3_add(at, key->value);
}

bool track_exact_at(const track *t, double frame, vec3 *out)
{
	assert(t->count >= 1);
	const track_key *keys = t->keys;
	size_t n = search_at_or_before(&keys[0].frame, t->count, sizeof(keys[0]), frame);
	const track_key *k = &keys[n ? n - 1 : 0]; /* the key in force */
	if (k->target || (n > 0 && n < t->count && k->frame != frame))
		return false;
	*out = k->value;
	return true;
}
