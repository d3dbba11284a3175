#include "tracks.h"

#include <assert.h>
#include <stdio.h>
#include <string.h>

#include "easing.h"

/* A pair [a, b] of positive numbers, into .x and .y. */
static bool read_pair(loader *l, const ynode *n, const field_spec *f, vec3 *out)
{
	if (n->kind != YNODE_SEQUENCE) {
		diag_error(l->d, ynode_pos(n), "%s must be a list of 2 numbers, not %s",
			   f->name, ynode_kind_name(n));
		return false;
	}
	if (n->count != 2) {
		diag_error(l->d, ynode_pos(n), "%s must be a list of 2 numbers, not %zu",
			   f->name, n->count);
		return false;
	}
	out->z = 0;
	return yread_positive(n->items[0], f->name, &out->x, l->d) &&
	       yread_positive(n->items[1], f->name, &out->y, l->d);
}

static bool read_value(loader *l, const ynode *n, const field_spec *f,
		       field_reader reader, vec3 *out)
{
	if (reader)
		return reader(l, n, out);
	if (f->dims == 2)
		return read_pair(l, n, f, out);
	if (f->dims == 1) {
		out->y = out->z = 0;
		return yread_number_in(n, f->name, f->lo, f->hi, &out->x, l->d);
	}
	return yread_vec3_in(n, f->name, f->lo, f->hi, out, l->d);
}

bool is_tracked(const ynode *value)
{
	return value->kind == YNODE_MAPPING;
}

/* {character, bone, offset}: the offset into the key's value, and a target
 * for the caller to resolve. */
static bool read_tracked(loader *l, const ynode *n, const field_spec *f, track_key *key)
{
	static const char *const known[] = {"character", "bone", "offset", NULL};
	char what[64];
	snprintf(what, sizeof(what), "a tracking %s", f->name);
	if (!ymap_check(n, what, known, l->d) ||
	    !ymap_require(n, "character", what, l->d))
		return false;
	const ynode *offset = ymap_get(n, "offset");
	field_spec plain = *f;
	plain.name = "offset";
	key->value = vec3_make(0, 0, 0);
	track_target *t = arena_alloc(l->out, sizeof(*t));
	if (!t)
		return loader_out_of_memory(l);
	key->target = t;
	return !offset || read_value(l, offset, &plain, NULL, &key->value);
}

/* Allowed keys: the fields, the caller's, and `extra` (keys or frame+ease). */
static const char **key_list(loader *l, const field_spec *fields, size_t count,
			     const char *const *other, const char *const *extra)
{
	size_t n = count;
	for (size_t i = 0; other && other[i]; i++)
		n++;
	for (size_t i = 0; extra[i]; i++)
		n++;
	const char **keys = arena_array(l->scratch, n + 1, sizeof(*keys));
	if (!keys)
		return NULL;
	size_t k = 0;
	for (size_t i = 0; i < count; i++)
		if (i == 0 || strcmp(fields[i].name, fields[i - 1].name) != 0)
			keys[k++] = fields[i].name;
	for (size_t i = 0; other && other[i]; i++)
		keys[k++] = other[i];
	for (size_t i = 0; extra[i]; i++)
		keys[k++] = extra[i];
	keys[k] = NULL;
	return keys;
}

/* One field over the key mappings: every key that gives it, in order. */
static bool field_track(loader *l, const ynode *const *key_nodes, const double *frames,
			const easing *eases, size_t keys, const field_spec *f,
			field_reader reader, const ynode *owner, const char *what,
			track *out, bool *given)
{
	size_t n = 0;
	for (size_t i = 0; i < keys; i++)
		n += ymap_get(key_nodes[i], f->name) != NULL;
	*given = n > 0;
	track_key *tk = arena_array(l->out, n ? n : 1, sizeof(*tk));
	if (!tk)
		return loader_out_of_memory(l);
	out->keys = tk;
	out->count = n ? n : 1;
	if (n == 0) {
		if (f->required) {
			diag_error(l->d, ynode_pos(owner), "missing key '%s' in %s",
				   f->name, what);
			return false;
		}
		tk[0].value = f->fallback;
		return true;
	}
	for (size_t i = 0; i < keys; i++) {
		const ynode *v = ymap_get(key_nodes[i], f->name);
		if (!v)
			continue;
		tk->frame = frames[i];
		tk->ease = eases[i];
		if (f->trackable && is_tracked(v)
			    ? !read_tracked(l, v, f, tk)
			    : !read_value(l, v, f, reader, &tk->value))
			return false;
		tk++;
	}
	return true;
}

static bool read_key_times(loader *l, const ynode *key, const char *what,
			   const char *const *allowed, double *frame, easing *ease,
			   double previous)
{
	if (!ymap_check(key, what, allowed, l->d))
		return false;
	const ynode *f = ymap_require(key, "frame", what, l->d);
	const ynode *e = ymap_get(key, "ease");
	long whole;
	*ease = (easing){0, 0};
	if (!f || !yread_count(f, "frame", MAX_FRAMES, &whole, l->d) ||
	    (e && !read_easing(l, e, ease)))
		return false;
	*frame = (double)whole;
	if (*frame <= previous) {
		diag_error(l->d, ynode_pos(f),
			   "key frames must increase: frame %ld after frame %g", whole,
			   previous);
		return false;
	}
	return true;
}

static bool tracks(loader *l, const ynode *n, const char *what, const field_spec *fields,
		   const field_reader *readers, size_t count,
		   const char *const *other_keys, track *out, bool *given, bool curves)
{
	static const char *const keys_only[] = {"keys", NULL};
	static const char *const keys_curve[] = {"keys", "interpolate", NULL};
	static const char *const timing[] = {"frame", "ease", NULL};
	const char **direct = key_list(l, fields, count, other_keys,
				       curves ? keys_curve : keys_only);
	if (!direct)
		return loader_out_of_memory(l);
	if (!ymap_check(n, what, direct, l->d))
		return false;
	bool spline = false;
	const ynode *how = curves ? ymap_get(n, "interpolate") : NULL;
	if (how && !yread_either(how, "interpolate", "linear", "spline", &spline, l->d))
		return false;
	const ynode *keys = ymap_get(n, "keys");
	const ynode *single[1] = {n};
	const ynode *const *key_nodes = single;
	size_t key_count = 1;
	double zero = 0, *frames = &zero;
	easing linear = {0, 0}, *eases = &linear;
	if (keys) {
		for (size_t i = 0; i < count; i++) {
			const ynode *v = ymap_get(n, fields[i].name);
			if (v) {
				diag_error(l->d, ynode_pos(v),
					   "'%s' goes inside the keys of %s when it has "
					   "keys",
					   fields[i].name, what);
				return false;
			}
		}
		if (!yread_sequence(keys, "keys", l->d))
			return false;
		if (keys->count == 0) {
			diag_error(l->d, ynode_pos(keys), "keys must not be empty");
			return false;
		}
		const char **allowed = key_list(l, fields, count, NULL, timing);
		size_t n_what = strlen(what) + 16;
		char *key_what = arena_alloc(l->scratch, n_what);
		if (!key_what)
			return loader_out_of_memory(l);
		snprintf(key_what, n_what, "a key of %s", what);
		key_count = keys->count;
		key_nodes = (const ynode *const *)keys->items;
		frames = arena_array(l->scratch, key_count, sizeof(*frames));
		eases = arena_array(l->scratch, key_count, sizeof(*eases));
		if (!allowed || !frames || !eases)
			return loader_out_of_memory(l);
		for (size_t i = 0; i < key_count; i++)
			if (!read_key_times(l, key_nodes[i], key_what, allowed,
					    &frames[i], &eases[i],
					    i ? frames[i - 1] : -1))
				return false;
	}
	for (size_t i = 0; i < count; i++) {
		bool gave;
		if (!field_track(l, key_nodes, frames, eases, key_count, &fields[i],
				 readers ? readers[i] : NULL, n, what, &out[i], &gave))
			return false;
		out[i].spline = spline;
		out[i].lo = fields[i].lo;
		out[i].hi = fields[i].hi;
		if (given)
			given[i] = gave;
	}
	return true;
}

bool read_tracks(loader *l, const ynode *n, const char *what, const field_spec *fields,
		 size_t count, const char *const *other_keys, track *out, bool *given)
{
	return tracks(l, n, what, fields, NULL, count, other_keys, out, given, true);
}

bool read_tracks_by(loader *l, const ynode *n, const char *what, const field_spec *fields,
		    const field_reader *readers, size_t count,
		    const char *const *other_keys, track *out, bool *given)
{
	return tracks(l, n, what, fields, readers, count, other_keys, out, given, true);
}

bool read_linear_tracks(loader *l, const ynode *n, const char *what,
			const field_spec *fields, size_t count,
			const char *const *other_keys, track *out, bool *given)
{
	return tracks(l, n, what, fields, NULL, count, other_keys, out, given, false);
}

double track_last_frame(const track *t)
{
	assert(t->count >= 1); /* a track has a key (model.h) */
	return t->keys[t->count - 1].frame;
}
