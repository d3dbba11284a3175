#include "loader.h"

#include <string.h>

#include "../base/strmap.h"

/* Names to loaded objects (NULL for a failure), in a table whose cost does
 * not depend on the names. */
struct loaded {
	strmap *map;
};

typedef struct {
	void *object;
} cached_object;

void *loader_cached(loader *l, loaded *const *list, const char *name, bool *seen)
{
	(void)l;
	const cached_object *c = *list ? strmap_get((*list)->map, name) : NULL;
	*seen = c != NULL;
	return c ? c->object : NULL;
}

bool loader_cache(loader *l, loaded **list, const char *name, void *object)
{
	if (!*list) {
		loaded *made = arena_alloc(l->scratch, sizeof(*made));
		if (!made || !(made->map = strmap_new(l->scratch)))
			return loader_out_of_memory(l);
		*list = made;
	}
	cached_object *c = arena_alloc(l->scratch, sizeof(*c));
	char *key = arena_strdup(l->scratch, name);
	bool added;
	void **slot = c && key ? strmap_slot((*list)->map, key, &added) : NULL;
	if (!slot)
		return loader_out_of_memory(l);
	c->object = object;
	*slot = c;
	return true;
}

const void *loader_load(loader *l, loaded **list, lib_kind kind, const char *name,
			const ynode *ref, library_parse parse)
{
	bool seen;
	const void *object = loader_cached(l, list, name, &seen);
	if (seen)
		return object;
	const ynode *root = loader_read(l, kind, name, ref);
	object = root ? parse(l, name, root) : NULL;
	return loader_cache(l, list, name, (void *)object) ? object : NULL;
}

bool loader_out_of_memory(loader *l)
{
	diag_out_of_memory(l->d);
	return false;
}

/* The include files declaring one identifier: a list through `next`. */
struct declaration {
	size_t file;
	const declaration *next;
};

bool loader_declared(const loader *l, const char *ident)
{
	return l->declared_map && strmap_get(l->declared_map, ident) != NULL;
}

void loader_uses_shape(loader *l, const char *ident)
{
	const declaration *d = l->declared_map ? strmap_get(l->declared_map, ident)
					       : NULL;
	for (; d; d = d->next)
		l->includes[d->file].declares_shapes = true;
}

bool loader_index_declarations(loader *l)
{
	if (!(l->declared_map = strmap_new(l->scratch)))
		return loader_out_of_memory(l);
	for (size_t i = 0; i < l->declared_count; i++) {
		declaration *d = arena_alloc(l->scratch, sizeof(*d));
		bool added;
		void **slot = d ? strmap_slot(l->declared_map, l->declared[i], &added)
				: NULL;
		if (!slot)
			return loader_out_of_memory(l);
		d->file = l->declared_in[i];
		d->next = *slot;
		*slot = d;
	}
	return true;
}

static const char *const kind_key[] = {"class", "figure", "action"};

const ynode *loader_read(loader *l, lib_kind kind, const char *name, const ynode *ref)
{
	bool failed;
	const ynode *root = library_find(l->lib, kind, name, &failed);
	if (failed)
		return NULL;
	if (!root) {
		const char *const *known = NULL;
		size_t count = 0;
		char hint[DIAG_HINT_MAX];
		library_names(l->lib, kind, &known, &count);
		diag_error(l->d, ynode_pos(ref), "unknown %s '%s'%s", lib_kind_name(kind),
			   name, diag_hint(hint, name, known, count));
		return NULL;
	}
	if (root->kind != YNODE_MAPPING) {
		diag_error(l->d, ynode_pos(root), "a %s file must be a mapping",
			   lib_kind_name(kind));
		return NULL;
	}
	const ynode *key = ymap_get(root, kind_key[kind]);
	const char *written;
	if (!key) {
		diag_error(l->d, ynode_pos(root), "missing key '%s'", kind_key[kind]);
		return NULL;
	}
	if (!yread_name(key, kind_key[kind], &written, l->d))
		return NULL;
	if (strcmp(written, name) != 0) {
		diag_error(l->d, ynode_pos(key), "the file of %s '%s' names it '%s'",
			   lib_kind_name(kind), name, written);
		return NULL;
	}
	return root;
}
