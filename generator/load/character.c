#include "character.h"
#include "follow.h"

#include <assert.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../base/strmap.h"

#include "layers.h"
#include "pins.h"
#include "script.h"
#include "tracks.h"

/* A growing character while its figures are joined. */
typedef struct {
	loader *l;
	bool substitute;
	figure_part *parts;
	size_t part_count, part_cap;
	character_bone *bones;
	int *depth;
	size_t bone_count, bone_cap;
	substitution *subs;
	size_t sub_count, sub_cap;
	const char *chain[MAX_CHAIN_DEPTH + 1]; /* figures being substituted */
	int chain_length;
	const figure_source *root;
	strmap *seen_set; /* would-be substitutes to the search that looked in */
	uintptr_t search; /* the current search: 1, 2 ... */
} builder;

static bool grow(loader *l, void **items, size_t *cap, size_t count, size_t size)
{
	if (count < *cap)
		return true;
	size_t more = *cap ? *cap * 2 : 4; /* most characters are small */
	void *grown = arena_array(l->scratch, more, size);
	if (!grown)
		return loader_out_of_memory(l);
	if (count)
		memcpy(grown, *items, count * size);
	*items = grown;
	*cap = more;
	return true;
}

static bool add_part(builder *b, const figure *f)
{
	if (!grow(b->l, (void **)&b->parts, &b->part_cap, b->part_count,
		  sizeof(*b->parts)))
		return false;
	figure_part *p = &b->parts[b->part_count++];
	memset(p, 0, sizeof(*p));
	p->figure = f;
	return true;
}

static bool add_bone(builder *b, const bone *bn, int parent, int part,
		     const ynode *name_node)
{
	loader *l = b->l;
	if (b->bone_count == MAX_CHARACTER_BONES) {
		diag_error(l->d, ynode_pos(name_node),
			   "more than %d bones in a character", MAX_CHARACTER_BONES);
		return false;
	}
	size_t cap = b->bone_cap;
	if (!grow(l, (void **)&b->bones, &cap, b->bone_count, sizeof(*b->bones)) ||
	    !grow(l, (void **)&b->depth, &b->bone_cap, b->bone_count, sizeof(*b->depth)))
		return false;
	assert(parent < (int)b->bone_count); /* parents first */
	assert(part >= 0 && (size_t)part < b->part_count);
	int depth = parent < 0 ? 1 : b->depth[parent] + 1;
	if (depth > MAX_CHAIN_DEPTH) {
		diag_error(l->d, ynode_pos(name_node),
			   "bone chain deeper than %d at bone '%s'", MAX_CHAIN_DEPTH,
			   bn->name);
		return false;
	}
	character_bone *cb = &b->bones[b->bone_count];
	b->depth[b->bone_count++] = depth;
	cb->bone = bn;
	cb->parent = parent;
	cb->part = part;
	cb->drawn = bn->visible && vec3_length(bn->extent) > 0;
	return true;
}

static bool join_figure(builder *b, const figure_source *src, int parent);

static bool cycle_error(builder *b, const ynode *at, const char *name)
{
	char text[1024] = "";
	size_t used = 0;
	for (int i = 0; i < b->chain_length && used < sizeof(text) - 80; i++)
		used += (size_t)snprintf(text + used, sizeof(text) - used, "%s -> ",
					 b->chain[i]);
	diag_error(b->l->d, ynode_pos(at), "substitution cycle: %s%s", text, name);
	return false;
}

/* Bone `self` of the character is replaced by the library figure of its name. */
static bool substitute(builder *b, const figure_source *owner, size_t i, int self)
{
	loader *l = b->l;
	const bone *bn = &owner->figure.bones[i];
	for (int c = 0; c < b->chain_length; c++)
		if (strcmp(b->chain[c], bn->name) == 0)
			return cycle_error(b, owner->bone_names[i], bn->name);
	const figure_source *sub = load_figure(l, bn->name, owner->bone_names[i]);
	if (!sub)
		return false;
	if (!grow(l, (void **)&b->subs, &b->sub_cap, b->sub_count, sizeof(*b->subs)))
		return false;
	substitution *s = &b->subs[b->sub_count++];
	s->bone = bn->name;
	s->figure = sub->figure.name;
	s->parent_figure = owner->figure.name;
	b->bones[self].drawn = false;
	return join_figure(b, sub, self);
}

/* Appends the figure's bones (depth-first) under `parent`, substitutes inline. */
static bool join_figure(builder *b, const figure_source *src, int parent)
{
	const figure *f = &src->figure;
	if (b->chain_length == MAX_CHAIN_DEPTH)
		return cycle_error(b, src->bone_names[0], f->name);
	b->chain[b->chain_length++] = f->name;
	int part = (int)b->part_count;
	if (!add_part(b, f))
		return false;
	int *index = xcalloc(f->bone_count, sizeof(*index));
	bool *left_out = xcalloc(f->bone_count, sizeof(*left_out));
	bool ok = index && left_out;
	if (!ok)
		loader_out_of_memory(b->l);
	for (size_t i = 0; ok && i < f->bone_count; i++) {
		const bone *bn = &f->bones[i];
		if (bn->parent >= 0 && left_out[bn->parent]) {
			left_out[i] = true;
			continue;
		}
		int self = (int)b->bone_count;
		index[i] = self;
		ok = add_bone(b, bn, bn->parent < 0 ? parent : index[bn->parent], part,
			      src->bone_names[i]);
		if (ok && b->substitute && library_has(b->l->lib, LIB_FIGURE, bn->name)) {
			left_out[i] = true;
			ok = substitute(b, src, i, self);
		}
	}
	free(index);
	free(left_out);
	b->chain_length--;
	return ok;
}

/* Whether this search looked into figure_name already; marks it if not
 * (false as well when out of memory, reported: the search then stops). */
static bool seen_before(builder *b, const char *figure_name)
{
	loader *l = b->l;
	if (!b->seen_set && !(b->seen_set = strmap_new(l->scratch)))
		return !loader_out_of_memory(l);
	bool added;
	void **slot = strmap_slot(b->seen_set, figure_name, &added);
	if (!slot)
		return !loader_out_of_memory(l);
	if ((uintptr_t)*slot == b->search)
		return true;
	*slot = (void *)b->search;
	return false;
}

/* Whether substitution would join the library figure `name` in place of a
 * bone of f, or of a bone of a figure it would join there, and so on; each
 * would-be substitute is looked into once (a cycle is the substituting
 * run's error). */
static bool would_join(builder *b, const figure_source *f, const char *name, int depth)
{
	loader *l = b->l;
	for (size_t i = 0; i < f->figure.bone_count; i++) {
		const char *bone_name = f->figure.bones[i].name;
		if (!library_has(l->lib, LIB_FIGURE, bone_name))
			continue;
		if (strcmp(bone_name, name) == 0)
			return true;
		if (depth == MAX_CHAIN_DEPTH || seen_before(b, bone_name))
			continue;
		const figure_source *sub = load_figure(l, bone_name, f->bone_names[i]);
		if (sub && would_join(b, sub, name, depth + 1))
			return true;
	}
	return false;
}

/*
 * With substitution off, a script for a figure that substitution would have
 * joined to the character is left unused, not an error: the same
 * choreography serves a check rendering (the thesis: unavailable figures are
 * ignored).
 */
static bool would_substitute(builder *b, const char *figure_name)
{
	b->search++; /* a search of its own for each name */
	return !b->substitute && would_join(b, b->root, figure_name, 0);
}

/* A bone of the character that plays the class role `role` under another
 * name, or NULL. */
static const character_bone *playing(const builder *b, const char *role)
{
	for (size_t i = 0; i < b->bone_count; i++) {
		const character_bone *cb = &b->bones[i];
		const klass *k = b->parts[cb->part].figure->klass;
		if (strcmp(k->roles[cb->bone->role], role) == 0 &&
		    strcmp(cb->bone->name, role) != 0)
			return cb;
	}
	return NULL;
}

/*
 * A script for a figure the character does not have. Beside a close name,
 * the message teaches how substitution picks bones (by the bone's own name)
 * when the name is a role that a bone plays or a figure of the library.
 */
static void no_figure(builder *b, const ynode *key, const char *name,
		      const char *const *names)
{
	loader *l = b->l;
	char hint[DIAG_HINT_MAX];
	const character_bone *cb = NULL;
	if (!diag_hint(hint, name, names, b->part_count)[0] && (cb = playing(b, name))) {
		diag_error(
			l->d, ynode_pos(key),
			"the character has no figure '%s': its bone '%s' plays the role "
			"'%s', but a library figure replaces a bone by the bone's own "
			"name (a figure '%s' would replace it)",
			name, cb->bone->name, name, cb->bone->name);
	} else if (!hint[0] && library_has(l->lib, LIB_FIGURE, name)) {
		diag_error(l->d, ynode_pos(key),
			   "the character has no figure '%s': the library's figure '%s' "
			   "replaces only a bone named '%s', and the character has none "
			   "(name the bone so, and give its class role with 'as')",
			   name, name, name);
	} else {
		diag_error(l->d, ynode_pos(key), "the character has no figure '%s'%s",
			   name, hint);
	}
}

static bool read_scripts(builder *b, const ynode *scripts)
{
	loader *l = b->l;
	if (scripts->kind != YNODE_MAPPING) {
		diag_error(l->d, ynode_pos(scripts),
			   "scripts must be a mapping of figure names to lists, not %s",
			   ynode_kind_name(scripts));
		return false;
	}
	/* the parts of each figure name, as lists through next[]: any number of
	 * scripts and parts in linear time */
	const char **names = arena_array(l->scratch, b->part_count, sizeof(*names));
	size_t *next = arena_array(l->scratch, b->part_count, sizeof(*next));
	strmap *parts = strmap_new(l->scratch), *written = strmap_new(l->scratch);
	if (!names || !next || !parts || !written)
		return loader_out_of_memory(l);
	for (size_t p = b->part_count; p-- > 0;) {
		names[p] = b->parts[p].figure->name;
		bool added;
		void **slot = strmap_slot(parts, names[p], &added);
		if (!slot)
			return loader_out_of_memory(l);
		next[p] = added ? SIZE_MAX : (size_t)(uintptr_t)*slot - 1;
		*slot = (void *)(uintptr_t)(p + 1);
	}
	for (size_t i = 0; i < scripts->count; i++) {
		const ynode *key = ymap_key_node(scripts, i);
		const char *name;
		if (!yread_name(key, "figure", &name, l->d))
			return false;
		bool fresh;
		void **seen = strmap_slot(written, name, &fresh);
		if (!seen)
			return loader_out_of_memory(l);
		if (!fresh) {
			diag_error(l->d, ynode_pos(key), "duplicate key '%s' in scripts",
				   name);
			return false;
		}
		*seen = (void *)name;
		const script *first = NULL; /* a figure met twice shares it */
		size_t at = (size_t)(uintptr_t)strmap_get(parts, name);
		for (size_t p = at ? at - 1 : SIZE_MAX; p != SIZE_MAX; p = next[p]) {
			figure_part *part = &b->parts[p];
			if (first)
				part->script = *first;
			else if (!load_script(l, ymap_value(scripts, i), part->figure,
					      &part->script))
				return false;
			first = first ? first : &part->script;
		}
		if (!first && !would_substitute(b, name)) {
			no_figure(b, key, name, names);
			return false;
		}
	}
	return true;
}

static bool read_path(loader *l, const ynode *n, character *c)
{
	static const field_spec fields[] = {
		VECTOR_FIELD("at", false, 0, 0, 0, false),
		{"heading", 1, false, {0, 0, 0}, -MAX_MAGNITUDE, MAX_MAGNITUDE, false},
	};
	static const char *const follow[] = {"follow", NULL};
	track tracks[2];
	if (!read_tracks(l, n, "a path", fields, 2, follow, tracks, NULL))
		return false;
	c->at = tracks[0];
	c->heading = tracks[1];
	return true;
}

static bool still_path(loader *l, character *c)
{
	track_key *keys = arena_array(l->out, 2, sizeof(*keys));
	if (!keys)
		return loader_out_of_memory(l);
	c->at.keys = &keys[0];
	c->at.count = 1;
	c->heading.keys = &keys[1];
	c->heading.count = 1;
	return true;
}

static bool finish(builder *b, character *c)
{
	loader *l = b->l;
	figure_part *parts = arena_array(l->out, b->part_count, sizeof(*parts));
	character_bone *bones = arena_array(l->out, b->bone_count, sizeof(*bones));
	substitution *subs = arena_array(l->out, b->sub_count + 1, sizeof(*subs));
	if (!parts || !bones || !subs)
		return loader_out_of_memory(l);
	memcpy(parts, b->parts, b->part_count * sizeof(*parts));
	memcpy(bones, b->bones, b->bone_count * sizeof(*bones));
	if (b->sub_count)
		memcpy(subs, b->subs, b->sub_count * sizeof(*subs));
	c->parts = parts;
	c->part_count = b->part_count;
	c->bones = bones;
	c->bone_count = b->bone_count;
	c->substitutions = subs;
	c->substitution_count = b->sub_count;
	c->drawn_count = 0;
	for (size_t i = 0; i < b->bone_count; i++)
		c->drawn_count += bones[i].drawn;
	return true;
}

/* A layer's figure that substitution, turned off, left out (layers.h). */
static bool layer_figure_left_out(void *context, const char *figure_name)
{
	return would_substitute(context, figure_name);
}

bool load_character(loader *l, const ynode *n, bool substitute_all, character *out)
{
	static const char *const keys[] = {"name",    "figure", "substitute", "path",
					   "scripts", "layers", "pins",	      NULL};
	if (!ymap_check(n, "a character", keys, l->d))
		return false;
	const ynode *name = ymap_require(n, "name", "a character", l->d);
	const ynode *fig = ymap_require(n, "figure", "a character", l->d);
	const ynode *sub = ymap_get(n, "substitute");
	const ynode *path = ymap_get(n, "path");
	const ynode *scripts = ymap_get(n, "scripts");
	const char *fig_name;
	bool substitute = true;
	if (!name || !fig || !yread_name(name, "character name", &out->name, l->d) ||
	    !yread_name(fig, "figure", &fig_name, l->d) ||
	    (sub && !yread_bool(sub, "substitute", &substitute, l->d)))
		return false;
	if (!(out->name = arena_strdup(l->out, out->name)))
		return loader_out_of_memory(l);
	builder *b = arena_alloc(l->scratch, sizeof(*b));
	if (!b)
		return loader_out_of_memory(l);
	b->l = l;
	b->substitute = substitute && substitute_all;
	out->substitute = b->substitute;
	const figure_source *src = load_figure(l, fig_name, fig);
	if (!src || !join_figure(b, src, -1))
		return false;
	b->root = src;
	if (scripts && !ynode_is_null(scripts) && !read_scripts(b, scripts))
		return false;
	if (path ? !read_path(l, path, out) : !still_path(l, out))
		return false;
	const ynode *pins = ymap_get(n, "pins");
	return finish(b, out) && load_follow(l, path, out) &&
	       load_layers(l, ymap_get(n, "layers"), out, layer_figure_left_out, b) &&
	       (!pins || load_pins(l, pins, out));
}
