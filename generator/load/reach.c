#include "reach.h"

#include <math.h>
#include <stdlib.h>

static const double huge_bound = REACH_HUGE;

static double times(double a, double b)
{
	if (a == 0 || b == 0)
		return 0;
	double p = a * b;
	return p < huge_bound ? p : huge_bound;
}

static double plus(double a, double b)
{
	double s = a + b;
	return s < huge_bound ? s : huge_bound;
}

static double max_d(double a, double b)
{
	return a > b ? a : b;
}

/* The largest scale factor and translation length one role's channels take
 * over every entry of a script (a mirrored entry gives it its partner's; a
 * blend stays between the two it mixes); rest is scale 1, translation 0. */
static void channel_bounds(const script *s, int role, double *scale,
			   double *shift)
{
	*scale = 1;
	*shift = 0;
	for (size_t k = 0; k < s->count; k++) {
		const action *a = s->actions[k];
		bool mirror = s->options && s->options[k].mirror;
		const subaction_list *list =
			&a->by_role[mirror ? a->klass->mirror_of[role] : role];
		for (size_t i = 0; i < list->count; i++) {
			const double *to = list->entries[i].to;
			for (int c = CH_SX; c <= CH_SZ; c++)
				*scale = max_d(*scale, fabs(to[c]));
			vec3 t = vec3_make(to[CH_TX], to[CH_TY], to[CH_TZ]);
			*shift = max_d(*shift, times(vec3_length(t), s->k[k]));
		}
	}
}

static double largest_coordinate(const track *t)
{
	double m = 0;
	for (size_t i = 0; i < t->count; i++) {
		vec3 v = t->keys[i].value;
		m = max_d(m, max_d(fabs(v.x), max_d(fabs(v.y), fabs(v.z))));
	}
	return m;
}

bool character_reach(const character *c, reach *out)
{
	reach r = {0, 0, NULL};
	/* per bone: the size of its world matrix's linear part and of its pivot,
	 * both in the character's frame (the path's rotation keeps sizes) */
	double *linear = xmalloc(sizeof(*linear) * (c->bone_count + 1));
	double *pivot = xmalloc(sizeof(*pivot) * (c->bone_count + 1));
	if (!linear || !pivot) {
		free(linear);
		free(pivot);
		return false;
	}
	double at = largest_coordinate(&c->at);
	for (size_t i = 0; i < c->bone_count; i++) {
		const character_bone *cb = &c->bones[i];
		const bone *b = cb->bone;
		double scale, shift;
		channel_bounds(&c->parts[cb->part].script, b->role, &scale, &shift);
		double parent_linear = cb->parent < 0 ? 1 : linear[cb->parent];
		double parent_pivot = cb->parent < 0 ? 0 : pivot[cb->parent];
		linear[i] = times(parent_linear, scale);
		pivot[i] = plus(parent_pivot,
				times(parent_linear, plus(vec3_length(b->position), shift)));
		double across = times(linear[i], max_d(max_d(b->radius_x, b->radius_z),
						       vec3_length(b->extent)));
		r.body = max_d(r.body, plus(pivot[i], across));
		if (!cb->drawn)
			continue;
		double size = max_d(across, plus(at, pivot[i]));
		if (size > r.bound || !r.where) {
			r.bound = max_d(size, r.bound);
			r.where = cb;
		}
	}
	free(linear);
	free(pivot);
	*out = r;
	return true;
}
