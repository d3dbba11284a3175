#include "library.h"

#include "../base/strmap.h"

#include <assert.h>
#include <dirent.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

typedef struct folder {
	struct folder *next;
	const char *path;
} folder;

typedef struct {
	const char *name;
	const char *path; /* NULL: no folder has it */
	const ynode *root;
	bool failed;
} cached;

typedef struct {
	const char **names;
	size_t count, cap;
	bool listed;
} name_list;

struct library {
	arena *arena;
	diag_list *d;
	folder *folders, **tail;
	strmap *cache[3]; /* per kind: name to cached, any names in linear time */
	name_list listed[3];
};

static const char *const kind_folder[] = {"classes", "figures", "actions"};

const char *lib_kind_name(lib_kind kind)
{
	static const char *const names[] = {"class", "figure", "action"};
	assert(kind >= LIB_CLASS && kind <= LIB_ACTION);
	return names[kind];
}

library *library_new(arena *a, diag_list *d)
{
	library *lib = arena_alloc(a, sizeof(*lib));
	if (!lib)
		return NULL;
	lib->arena = a;
	lib->d = d;
	lib->tail = &lib->folders;
	return lib;
}

bool library_add_folder(library *lib, const char *path)
{
	folder *f = arena_alloc(lib->arena, sizeof(*f));
	if (!f || !(f->path = arena_strdup(lib->arena, path)))
		return false;
	*lib->tail = f;
	lib->tail = &f->next;
	return true;
}

/* Something is there: a file that is not a regular one (or a link that
 * leads nowhere) is found too, and its reader then says what it is rather
 * than the name being unknown. */
static bool is_file(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0 || lstat(path, &st) == 0;
}

char *path_join(arena *a, const char *dir, const char *name)
{
	size_t n = strlen(dir) + strlen(name) + 2;
	char *p = arena_alloc(a, n);
	if (!p)
		return NULL;
	const char *sep = dir[0] && dir[strlen(dir) - 1] != '/' ? "/" : "";
	snprintf(p, n, "%s%s%s", dir, sep, name);
	return p;
}

static cached *lookup(library *lib, lib_kind kind, const char *name)
{
	assert(kind >= LIB_CLASS && kind <= LIB_ACTION);
	assert(lib && name);
	if (!lib->cache[kind] && !(lib->cache[kind] = strmap_new(lib->arena)))
		return NULL;
	cached *c = strmap_get(lib->cache[kind], name);
	if (c)
		return c;
	c = arena_alloc(lib->arena, sizeof(*c));
	size_t n = strlen(kind_folder[kind]) + strlen(name) + 7;
	char *file = arena_alloc(lib->arena, n);
	if (!c || !file || !(c->name = arena_strdup(lib->arena, name)))
		return NULL;
	snprintf(file, n, "%s/%s.yaml", kind_folder[kind], name);
	for (folder *f = lib->folders; f && !c->path; f = f->next) {
		char *p = path_join(lib->arena, f->path, file);
		if (!p)
			return NULL;
		if (is_file(p))
			c->path = p;
	}
	bool added;
	void **slot = strmap_slot(lib->cache[kind], c->name, &added);
	if (!slot)
		return NULL;
	*slot = c;
	return c;
}

bool library_has(library *lib, lib_kind kind, const char *name)
{
	cached *c = lookup(lib, kind, name);
	return c && c->path;
}

const ynode *library_find(library *lib, lib_kind kind, const char *name, bool *failed)
{
	cached *c = lookup(lib, kind, name);
	*failed = false;
	if (!c) {
		diag_out_of_memory(lib->d);
		*failed = true;
		return NULL;
	}
	if (!c->path)
		return NULL;
	if (!c->root && !c->failed) {
		c->root = ydoc_read(lib->arena, c->path, lib->d);
		c->failed = !c->root;
	}
	*failed = c->failed;
	return c->root;
}

const char *library_find_file(library *lib, const char *first, const char *name,
			      const char *last)
{
	char *p = path_join(lib->arena, first, name);
	if (p && is_file(p))
		return p;
	for (folder *f = lib->folders; f; f = f->next) {
		p = path_join(lib->arena, f->path, name);
		if (p && is_file(p))
			return p;
	}
	if (last) {
		p = path_join(lib->arena, last, name);
		if (p && is_file(p))
			return p;
	}
	return NULL;
}

static bool add_name(library *lib, name_list *list, const char *file)
{
	size_t n = strlen(file);
	if (n <= 5 || strcmp(file + n - 5, ".yaml") != 0)
		return true;
	if (list->count == list->cap) {
		size_t cap = list->cap ? list->cap * 2 : 32;
		const char **grown = arena_array(lib->arena, cap, sizeof(*grown));
		if (!grown)
			return false;
		if (list->count)
			memcpy(grown, list->names, list->count * sizeof(*grown));
		list->names = grown;
		list->cap = cap;
	}
	const char *name = arena_strndup(lib->arena, file, n - 5);
	if (!name)
		return false;
	list->names[list->count++] = name;
	return true;
}

bool library_names(library *lib, lib_kind kind, const char *const **names, size_t *count)
{
	assert(kind >= LIB_CLASS && kind <= LIB_ACTION);
	name_list *list = &lib->listed[kind];
	for (folder *f = lib->folders; f && !list->listed; f = f->next) {
		char *path = path_join(lib->arena, f->path, kind_folder[kind]);
		DIR *dir = path ? opendir(path) : NULL;
		if (!path)
			return false;
		for (struct dirent *e; dir && (e = readdir(dir));) {
			if (!add_name(lib, list, e->d_name)) {
				closedir(dir);
				return false;
			}
		}
		if (dir)
			closedir(dir);
	}
	list->listed = true;
	*names = list->names;
	*count = list->count;
	return true;
}
