#include "loader.h"

#include <string.h>

struct loaded {
	loaded *next;
	const char *name;
	void *object;
};

void *loader_cached(loader *l, loaded *const *list, const char *name,
		    bool *seen)
{
	(void)l;
	for (loaded *e = *list; e; e = e->next) {
		if (strcmp(e->name, name) == 0) {
			*seen = true;
			return e->object;
		}
	}
	*seen = false;
	return NULL;
}

bool loader_cache(loader *l, loaded **list, const char *name, void *object)
{
	loaded *e = arena_alloc(l->scratch, sizeof(*e));
	if (!e || !(e->name = arena_strdup(l->scratch, name)))
		return loader_out_of_memory(l);
	e->object = object;
	e->next = *list;
	*list = e;
	return true;
}

bool loader_out_of_memory(loader *l)
{
	diag_out_of_memory(l->d);
	return false;
}

bool loader_declared(const loader *l, const char *ident)
{
	for (size_t i = 0; i < l->declared_count; i++)
		if (strcmp(l->declared[i], ident) == 0)
			return true;
	return false;
}

void loader_uses_shape(loader *l, const char *ident)
{
	for (size_t i = 0; i < l->declared_count; i++)
		if (strcmp(l->declared[i], ident) == 0)
			l->includes[l->declared_in[i]].declares_shapes = true;
}

static const char *const kind_key[] = {"class", "figure", "action"};

const ynode *loader_read(loader *l, lib_kind kind, const char *name,
			 const ynode *ref)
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
		diag_error(l->d, ynode_pos(ref), "unknown %s '%s'%s",
			   lib_kind_name(kind), name,
			   diag_hint(hint, name, known, count));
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
		diag_error(l->d, ynode_pos(root), "missing key '%s'",
			   kind_key[kind]);
		return NULL;
	}
	if (!yread_name(key, kind_key[kind], &written, l->d))
		return NULL;
	if (strcmp(written, name) != 0) {
		diag_error(l->d, ynode_pos(key),
			   "the file of %s '%s' names it '%s'",
			   lib_kind_name(kind), name, written);
		return NULL;
	}
	return root;
}
