#include "povcompare.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../base/arena.h"

static double larger(double a, double b)
{
	return a > b ? a : b;
}

static double distance(vec3 a, vec3 b)
{
	return vec3_length(vec3_sub(a, b));
}

double pov_bone_distance(const affine *a, const affine *b)
{
	static const vec3 points[] = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}};
	double most = 0;
	for (size_t i = 0; i < sizeof(points) / sizeof(*points); i++)
		most = larger(most, distance(affine_apply(*a, points[i]),
					     affine_apply(*b, points[i])));
	return most;
}

double pov_camera_change(const pov_camera *a, const pov_camera *b)
{
	double most = distance(a->location, b->location);
	most = larger(most, distance(a->sky, b->sky));
	most = larger(most, distance(a->look_at, b->look_at));
	most = larger(most, fabs(a->angle - b->angle));
	most = larger(most, fabs(a->width - b->width));
	return larger(most, fabs(a->height - b->height));
}

double pov_light_change(const pov_light *a, const pov_light *b)
{
	double most = larger(distance(a->location, b->location),
			     distance(a->color, b->color));
	most = larger(most, distance(a->point_at, b->point_at));
	most = larger(most, fabs(a->radius - b->radius));
	most = larger(most, fabs(a->falloff - b->falloff));
	most = larger(most, fabs(a->tightness - b->tightness));
	most = larger(most, fabs(a->width - b->width));
	most = larger(most, fabs(a->height - b->height));
	most = larger(most, fabs(a->samples[0] - b->samples[0]));
	return larger(most, fabs(a->samples[1] - b->samples[1]));
}

static bool add(pov_changes *c, pov_change_kind kind, pov_subject subject, size_t index,
		double amount)
{
	if (c->count == c->cap) {
		size_t cap = c->cap ? c->cap * 2 : 32;
		pov_change *grown = xrealloc(c->items, cap * sizeof(*grown));
		if (!grown)
			return false;
		c->items = grown;
		c->cap = cap;
	}
	pov_change ch = {kind, subject, index, amount};
	c->items[c->count++] = ch;
	return true;
}

/* A change past the tolerance is listed; every one counts for `largest`. */
static bool add_if_moved(pov_changes *c, pov_subject subject, size_t index, double amount,
			 double tolerance)
{
	c->largest = larger(c->largest, amount);
	return !(amount > tolerance) || add(c, POV_MOVED, subject, index, amount);
}

static bool compare_camera(const pov_scene *a, const pov_scene *b, double tolerance,
			   pov_changes *out)
{
	if (a->has_camera && b->has_camera)
		return add_if_moved(out, POV_CAMERA, 0,
				    pov_camera_change(&a->camera, &b->camera), tolerance);
	if (a->has_camera != b->has_camera)
		return add(out, a->has_camera ? POV_ONLY_A : POV_ONLY_B, POV_CAMERA, 0,
			   0);
	return true;
}

static bool compare_lights(const pov_scene *a, const pov_scene *b, double tolerance,
			   pov_changes *out)
{
	size_t both = a->light_count < b->light_count ? a->light_count : b->light_count;
	for (size_t i = 0; i < both; i++)
		if (!add_if_moved(out, POV_LIGHT, i,
				  pov_light_change(&a->lights[i], &b->lights[i]),
				  tolerance))
			return false;
	for (size_t i = both; i < a->light_count; i++)
		if (!add(out, POV_ONLY_A, POV_LIGHT, i, 0))
			return false;
	for (size_t i = both; i < b->light_count; i++)
		if (!add(out, POV_ONLY_B, POV_LIGHT, i, 0))
			return false;
	return true;
}

typedef struct {
	const char *path;
	size_t index;
} bone_key;

static int by_path_then_index(const void *x, const void *y)
{
	const bone_key *a = x, *b = y;
	int order = strcmp(a->path, b->path);
	return order ? order : (a->index > b->index) - (a->index < b->index);
}

/* s's bones sorted by path, then by place: the k-th of a path pairs with the
 * k-th of that path in the other scene. */
static bone_key *sorted_keys(const pov_scene *s)
{
	bone_key *keys = xmalloc(sizeof(*keys) * (s->bone_count + 1));
	if (!keys)
		return NULL;
	for (size_t i = 0; i < s->bone_count; i++) {
		keys[i].path = s->bones[i].path;
		keys[i].index = i;
	}
	qsort(keys, s->bone_count, sizeof(*keys), by_path_then_index);
	return keys;
}

/* partner[i]: the index in b of a's bone i, SIZE_MAX when b has none;
 * paired[j]: b's bone j has a partner. */
static void pair_bones(const pov_scene *a, const pov_scene *b, const bone_key *ka,
		       const bone_key *kb, size_t *partner, bool *paired)
{
	size_t i = 0, j = 0;
	while (i < a->bone_count && j < b->bone_count) {
		int order = strcmp(ka[i].path, kb[j].path);
		if (order < 0) {
			i++;
		} else if (order > 0) {
			j++;
		} else {
			partner[ka[i].index] = kb[j].index;
			paired[kb[j].index] = true;
			i++;
			j++;
		}
	}
}

static bool list_bones(const pov_scene *a, const pov_scene *b, const size_t *partner,
		       const bool *paired, double tolerance, pov_changes *out)
{
	for (size_t i = 0; i < a->bone_count; i++) {
		bool ok = partner[i] == SIZE_MAX
				  ? add(out, POV_ONLY_A, POV_BONE, i, 0)
				  : add_if_moved(out, POV_BONE, i,
						 pov_bone_distance(
							 &a->bones[i].matrix,
							 &b->bones[partner[i]].matrix),
						 tolerance);
		if (!ok)
			return false;
	}
	for (size_t j = 0; j < b->bone_count; j++)
		if (!paired[j] && !add(out, POV_ONLY_B, POV_BONE, j, 0))
			return false;
	return true;
}

static bool compare_bones(const pov_scene *a, const pov_scene *b, double tolerance,
			  pov_changes *out)
{
	bone_key *ka = sorted_keys(a), *kb = sorted_keys(b);
	size_t *partner = xmalloc(sizeof(*partner) * (a->bone_count + 1));
	bool *paired = xmalloc(sizeof(*paired) * (b->bone_count + 1));
	bool ok = ka && kb && partner && paired;
	if (ok) {
		for (size_t i = 0; i < a->bone_count; i++)
			partner[i] = SIZE_MAX;
		memset(paired, 0, sizeof(*paired) * b->bone_count);
		pair_bones(a, b, ka, kb, partner, paired);
		ok = list_bones(a, b, partner, paired, tolerance, out);
	}
	free(ka);
	free(kb);
	free(partner);
	free(paired);
	return ok;
}

bool pov_compare(const pov_scene *a, const pov_scene *b, double tolerance,
		 pov_changes *out)
{
	out->count = 0;
	out->largest = 0;
	return compare_camera(a, b, tolerance, out) &&
	       compare_lights(a, b, tolerance, out) &&
	       compare_bones(a, b, tolerance, out);
}

void pov_changes_free(pov_changes *c)
{
	free(c->items);
	c->items = NULL;
	c->count = c->cap = 0;
}
