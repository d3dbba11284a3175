#include "props.h"

#include <string.h>

#include "../base/limits.h"
#include "../base/strmap.h"
#include "rotations.h"
#include "tracks.h"

/* `scale`: one number for every axis, or [x, y, z]. */
static bool read_scale(loader *l, const ynode *n, vec3 *out)
{
	if (n->kind != YNODE_SEQUENCE) {
		double s;
		if (!yread_number_in(n, "scale", -MAX_MAGNITUDE, MAX_MAGNITUDE, &s, l->d))
			return false;
		*out = vec3_make(s, s, s);
		return true;
	}
	if (n->count != 3) {
		diag_error(l->d, ynode_pos(n),
			   "scale must be a number or a list of 3 numbers [x, y, z], not "
			   "%zu",
			   n->count);
		return false;
	}
	return yread_vec3_in(n, "scale", -MAX_MAGNITUDE, MAX_MAGNITUDE, out, l->d);
}

/* `rotate`: a triple or a list of up to three; triple `slot` of it, zero
 * where the list is shorter. */
static bool read_rotate_slot(loader *l, const ynode *n, int slot, vec3 *out)
{
	vec3 all[ROTATIONS_MAX];
	if (!read_rotate(l, n, all))
		return false;
	*out = all[slot];
	return true;
}

static bool read_rotate_0(loader *l, const ynode *n, vec3 *out)
{
	return read_rotate_slot(l, n, 0, out);
}

static bool read_rotate_1(loader *l, const ynode *n, vec3 *out)
{
	return read_rotate_slot(l, n, 1, out);
}

static bool read_rotate_2(loader *l, const ynode *n, vec3 *out)
{
	return read_rotate_slot(l, n, 2, out);
}

static const field_spec prop_fields[] = {
	VECTOR_FIELD("at", false, 0, 0, 0, false),
	VECTOR_FIELD("scale", false, 1, 1, 1, false),
	VECTOR_FIELD("rotate", false, 0, 0, 0, false),
	VECTOR_FIELD("rotate", false, 0, 0, 0, false),
	VECTOR_FIELD("rotate", false, 0, 0, 0, false),
};
static const field_reader prop_readers[] = {NULL, read_scale, read_rotate_0,
					    read_rotate_1, read_rotate_2};
enum { PROP_FIELDS = sizeof(prop_fields) / sizeof(prop_fields[0]) };

static const char *const prop_keys[] = {"name",	   "shape",    "color",	 "texture",
					"diffuse", "specular", "attach", NULL};

static bool read_attach(loader *l, const ynode *list, prop *out)
{
	static const char *const keys[] = {"frame", "character", "bone", NULL};
	if (!yread_sequence(list, "attach", l->d))
		return false;
	attach_entry *entries = arena_array(l->out, list->count + 1, sizeof(*entries));
	if (!entries)
		return loader_out_of_memory(l);
	for (size_t i = 0; i < list->count; i++) {
		const ynode *n = list->items[i];
		const ynode *frame = ymap_require(n, "frame", "an attach entry", l->d);
		long f;
		if (!ymap_check(n, "an attach entry", keys, l->d) || !frame ||
		    !yread_count(frame, "frame", MAX_FRAMES, &f, l->d))
			return false;
		if (i && (double)f <= entries[i - 1].frame) {
			diag_error(
				l->d, ynode_pos(frame),
				"attach frames must increase: frame %ld after frame %g",
				f, entries[i - 1].frame);
			return false;
		}
		const ynode *bone_node = ymap_get(n, "bone");
		if (bone_node && !ymap_get(n, "character")) {
			diag_error(l->d, ynode_pos(bone_node),
				   "an attach entry with a bone needs its character");
			return false;
		}
		entries[i].frame = (double)f;
		entries[i].at = ynode_pos(n);
		entries[i].rides = ymap_get(n, "character") != NULL;
	}
	out->attach = entries;
	out->attach_count = list->count;
	return true;
}

static bool read_prop(loader *l, const ynode *n, prop *out)
{
	track tracks[PROP_FIELDS];
	if (!read_tracks_by(l, n, "a prop", prop_fields, prop_readers, PROP_FIELDS,
			    prop_keys, tracks, NULL))
		return false;
	const ynode *name = ymap_require(n, "name", "a prop", l->d);
	const ynode *attach = ymap_get(n, "attach");
	if (!name || !yread_name(name, "prop name", &out->name, l->d) ||
	    !read_surface(l, n, "a prop", &out->look))
		return false;
	/* the strings read are the file's (scratch): the model keeps copies */
	if (!(out->name = arena_strdup(l->out, out->name)) ||
	    !(out->look.shape = arena_strdup(l->out, out->look.shape)) ||
	    (out->look.texture &&
	     !(out->look.texture = arena_strdup(l->out, out->look.texture))))
		return loader_out_of_memory(l);
	out->at = tracks[0];
	out->where = ynode_pos(n);
	out->scale = tracks[1];
	for (int t = 0; t < ROTATIONS_MAX; t++)
		out->rotate[t] = tracks[2 + t];
	return !attach || ynode_is_null(attach) || read_attach(l, attach, out);
}

bool load_props(loader *l, const ynode *list, model *m)
{
	if (!yread_sequence(list, "props", l->d))
		return false;
	prop *props = arena_array(l->out, list->count + 1, sizeof(*props));
	strmap *names = strmap_new(l->scratch);
	if (!props || !names)
		return loader_out_of_memory(l);
	for (size_t i = 0; i < list->count; i++) {
		if (!read_prop(l, list->items[i], &props[i]))
			return false;
		bool fresh;
		void **slot = strmap_slot(names, props[i].name, &fresh);
		if (!slot)
			return loader_out_of_memory(l);
		if (!fresh) {
			diag_error(l->d, ynode_pos(ymap_get(list->items[i], "name")),
				   "two props are named '%s'", props[i].name);
			return false;
		}
		*slot = (void *)props[i].name;
	}
	m->props = props;
	m->prop_count = list->count;
	return true;
}

bool resolve_props(resolver *r, const ynode *list, model *m)
{
	for (size_t i = 0; i < m->prop_count; i++) {
		const prop *pr = &m->props[i];
		const ynode *attach = ymap_get(list->items[i], "attach");
		for (size_t k = 0; k < pr->attach_count; k++) {
			attach_entry *e =
				(attach_entry *)&pr->attach[k]; /* the loader's own */
			if (e->rides &&
			    !resolve_target(r, attach->items[k], false, &e->target))
				return false;
		}
	}
	return true;
}
