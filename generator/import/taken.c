#include "taken.h"

#include <string.h>

#include "../base/diag.h"
#include "../load/library.h"

/* A bone named `name` in the mapping of a bone or below it. */
static bool has_bone(const ynode *bone, const char *name)
{
	if (!bone || bone->kind != YNODE_MAPPING)
		return false;
	const ynode *own = ymap_get(bone, "name");
	if (own && own->kind == YNODE_SCALAR && strcmp(own->text, name) == 0)
		return true;
	const ynode *children = ymap_get(bone, "children");
	for (size_t i = 0;
	     children && children->kind == YNODE_SEQUENCE && i < children->count; i++)
		if (has_bone(children->items[i], name))
			return true;
	return false;
}

static const char *figure_with_bone(library *lib, const char *const *names, size_t count,
				    const char *name)
{
	for (size_t i = 0; i < count; i++) {
		if (strcmp(names[i], name) == 0)
			continue;
		bool failed;
		const ynode *root = library_find(lib, LIB_FIGURE, names[i], &failed);
		if (root && root->kind == YNODE_MAPPING &&
		    has_bone(ymap_get(root, "patriarch"), name))
			return names[i];
	}
	return NULL;
}

bool import_taken_read(import_taken *t, const char *libdir, const char *name)
{
	memset(t, 0, sizeof(*t));
	t->arena = arena_new();
	/* the library's own complaints about its files are not the import's */
	diag_list *quiet = diag_new();
	library *lib = t->arena && quiet ? library_new(t->arena, quiet) : NULL;
	const char *const *names = NULL;
	size_t count = 0;
	bool ok = lib && library_add_folder(lib, libdir) &&
		  library_names(lib, LIB_FIGURE, &names, &count);
	t->figures = ok ? arena_array(t->arena, count + 1, sizeof(*t->figures)) : NULL;
	if (t->figures) {
		for (size_t i = 0; i < count; i++)
			t->figures[i] = names[i];
		t->figures[count] = name;
		t->figure_count = count + 1;
		t->figure_with_bone = figure_with_bone(lib, names, count, name);
	}
	ok = t->figures != NULL && !diag_ran_out_of_memory(quiet);
	diag_free(quiet);
	return ok;
}

void import_taken_free(import_taken *t)
{
	arena_free(t->arena);
	t->arena = NULL;
}
