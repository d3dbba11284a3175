#include "reach.h"

#include <math.h>
#include <stdint.h>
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

/* The largest scale factor and translation length of one role's
 * SubActions in an action, its translations times k. */
static void role_bounds(const subaction_list *list, double k, double *scale,
			double *shift)
{
	for (size_t i = 0; i < list->count; i++) {
		const double *to = list->entries[i].to;
		for (int c = CH_SX; c <= CH_SZ; c++)
			*scale = max_d(*scale, fabs(to[c]));
		vec3 t = vec3_make(to[CH_TX], to[CH_TY], to[CH_TZ]);
		*shift = max_d(*shift, times(vec3_length(t), k));
	}
}

/* A script's entries by how they play an action: its action, mirrored or
 * not, with the largest k of its entries (a translation bound grows with k). */
typedef struct {
	const action *action;
	bool mirror;
	double k;
} play_kind;

/* The distinct play kinds of s into kinds (room for s->count); how many. */
static size_t play_kinds(const script *s, play_kind *kinds, size_t *slots, size_t size)
{
	size_t count = 0;
	for (size_t i = 0; i < size; i++)
		slots[i] = SIZE_MAX;
	for (size_t e = 0; e < s->count; e++) {
		bool mirror = s->options && s->options[e].mirror;
		size_t h = ((size_t)(uintptr_t)s->actions[e] / sizeof(void *) * 2 +
			    mirror) &
			   (size_t)(size - 1);
		while (slots[h] != SIZE_MAX && (kinds[slots[h]].action != s->actions[e] ||
						kinds[slots[h]].mirror != mirror))
			h = (h + 1) & (size - 1);
		if (slots[h] == SIZE_MAX) {
			slots[h] = count;
			kinds[count++] = (play_kind){s->actions[e], mirror, s->k[e]};
		} else {
			kinds[slots[h]].k = max_d(kinds[slots[h]].k, s->k[e]);
		}
	}
	return count;
}

/*
 * Per role of a script's figure, the largest scale factor and translation
 * length its channels take over every entry (a mirrored entry gives it its
 * partner's; a blend stays between the two it mixes); rest is scale 1,
 * translation 0. Each distinct play kind is read once: linear in the
 * script and the actions it plays.
 */
static bool script_bounds(const script *s, size_t roles, double *scale, double *shift)
{
	size_t size = 1;
	while (size < 2 * s->count)
		size *= 2;
	play_kind *kinds = xmalloc(sizeof(*kinds) * (s->count + 1));
	size_t *slots = xmalloc(sizeof(*slots) * size);
	if (!kinds || !slots) {
		free(kinds);
		free(slots);
		return false;
	}
	size_t count = play_kinds(s, kinds, slots, size);
	for (size_t r = 0; r < roles; r++) {
		scale[r] = 1;
		shift[r] = 0;
	}
	for (size_t i = 0; i < count; i++) {
		const action *a = kinds[i].action;
		for (size_t r = 0; r < roles; r++) {
			size_t role = kinds[i].mirror ? (size_t)a->klass->mirror_of[r]
						      : r;
			role_bounds(&a->by_role[role], kinds[i].k, &scale[r], &shift[r]);
		}
	}
	free(kinds);
	free(slots);
	return true;
}

/* Per script of c, its roles' bounds, scale[i][role] and shift[i][role]:
 * first its figure parts' scripts in order, then its layers'. */
typedef struct {
	double **scale, **shift;
	size_t made;
} part_bounds;

static void part_bounds_free(part_bounds *pb)
{
	for (size_t i = 0; i < pb->made; i++) {
		free(pb->scale[i]);
		free(pb->shift[i]);
	}
	free(pb->scale);
	free(pb->shift);
}

static bool part_bounds_make(const character *c, part_bounds *pb)
{
	size_t count = c->part_count + c->layers.count;
	pb->made = 0;
	pb->scale = xmalloc(sizeof(*pb->scale) * (count + 1));
	pb->shift = xmalloc(sizeof(*pb->shift) * (count + 1));
	bool ok = pb->scale && pb->shift;
	for (size_t i = 0; ok && i < count; i++) {
		bool part = i < c->part_count;
		const layer *ly = part ? NULL : &c->layers.items[i - c->part_count];
		const figure *f = part ? c->parts[i].figure : ly->figure;
		size_t roles = f->klass->role_count;
		pb->scale[i] = xmalloc(sizeof(double) * (roles + 1));
		pb->shift[i] = xmalloc(sizeof(double) * (roles + 1));
		pb->made++;
		ok = pb->scale[i] && pb->shift[i] &&
		     script_bounds(part ? &c->parts[i].script : &ly->script, roles,
				   pb->scale[i], pb->shift[i]);
	}
	if (!ok)
		part_bounds_free(pb);
	return ok;
}

/* The layers that drive bone i widen its bounds (choreo(5) "A layer"): a replace stays
 * within the larger of the two, an add within the product of the scales and
 * the sum of the shifts, both within these. */
static void layer_bounds(const character *c, const part_bounds *pb, size_t i,
			 double *scale, double *shift)
{
	int role = c->bones[i].bone->role;
	for (size_t k = 0; k < c->layers.count; k++) {
		if (!layer_drives(&c->layers.items[k], &c->bones[i], c->parts))
			continue;
		*scale = times(*scale, pb->scale[c->part_count + k][role]);
		*shift = plus(*shift, pb->shift[c->part_count + k][role]);
	}
}

/* The largest coordinate a track reaches: its keys' linearly; a spline
 * stays within twice them (the Hermite weights on the values sum to 1, each
 * tangent term is at most 4/27 of a change of at most twice the largest). */
static double largest_coordinate(const track *t)
{
	double m = 0;
	for (size_t i = 0; i < t->count; i++) {
		vec3 v = t->keys[i].value;
		m = max_d(m, max_d(fabs(v.x), max_d(fabs(v.y), fabs(v.z))));
	}
	return t->spline ? 2 * m : m;
}

bool character_reach(const character *c, reach *out)
{
	reach r = {0, 0, NULL};
	/* per bone: the size of its world matrix's linear part and of its pivot,
	 * both in the character's frame (the path's rotation keeps sizes) */
	double *linear = xmalloc(sizeof(*linear) * (c->bone_count + 1));
	double *pivot = xmalloc(sizeof(*pivot) * (c->bone_count + 1));
	part_bounds pb = {NULL, NULL, 0};
	if (!linear || !pivot || !part_bounds_make(c, &pb)) {
		free(linear);
		free(pivot);
		return false;
	}
	double at = largest_coordinate(&c->at);
	for (size_t i = 0; i < c->bone_count; i++) {
		const character_bone *cb = &c->bones[i];
		const bone *b = cb->bone;
		double scale = pb.scale[cb->part][b->role];
		double shift = pb.shift[cb->part][b->role];
		layer_bounds(c, &pb, i, &scale, &shift);
		double parent_linear = cb->parent < 0 ? 1 : linear[cb->parent];
		double parent_pivot = cb->parent < 0 ? 0 : pivot[cb->parent];
		linear[i] = times(parent_linear, scale);
		pivot[i] = plus(
			parent_pivot,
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
	part_bounds_free(&pb);
	*out = r;
	return true;
}
