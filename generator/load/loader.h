/*
 * loader: what the loaders of load/ share while one choreography loads.
 *
 * Internal to load/. The loader owns nothing itself: model objects come from
 * `out` (the model's arena, handed to the caller), parsed files and lookup
 * tables from `scratch` (freed when loading ends). Each load_* returns a
 * borrowed pointer into `out`, or NULL after recording why at `ref` (the node
 * that named the thing) or inside the thing's own file. Each name is loaded
 * once; asking again returns the same object (or NULL again, silently).
 */
#ifndef CHOREO_LOADER_H
#define CHOREO_LOADER_H

#include "../base/limits.h"
#include "../base/names.h"
#include "../model.h"
#include "library.h"
#include "yread.h"

typedef struct loaded loaded;
typedef struct declaration declaration;

typedef struct {
	arena *out;
	arena *scratch;
	library *lib;
	diag_list *d;
	loaded *classes, *figures, *actions;
	const char *const *declared; /* identifiers the include files declare */
	const size_t *declared_in;   /* for each, the include file declaring it */
	size_t declared_count;
	struct strmap *declared_map; /* identifier to its declarations */
	include_file *includes;	     /* the model's, while loading */
	int figures_loaded;
	void *figure_walk; /* figure.c's scratch for one figure, reused */
} loader;

/* The object cached under (list, name), or NULL; *seen tells a cached NULL. */
void *loader_cached(loader *l, loaded *const *list, const char *name, bool *seen);
/* Caches `object` (NULL for a failure) under name; false when out of memory. */
bool loader_cache(loader *l, loaded **list, const char *name, void *object);
/* A library object of `kind` named `name`, parsed once: the one cached
 * under (list, name), else KIND/NAME.yaml's root (loader_read) through
 * `parse`, cached; NULL on failure (cached too, so reported once). */
typedef const void *(*library_parse)(loader *l, const char *name, const ynode *root);
const void *loader_load(loader *l, loaded **list, lib_kind kind, const char *name,
			const ynode *ref, library_parse parse);
bool loader_out_of_memory(loader *l);
/* Indexes the declarations for the two calls below; false when out of memory. */
bool loader_index_declarations(loader *l);
/* True when `ident` is declared by an include file. */
bool loader_declared(const loader *l, const char *ident);
/* Marks the include file that declares shape `ident` as one the bones need. */
void loader_uses_shape(loader *l, const char *ident);
/* Reads the root of KIND/NAME.yaml, checking its kind key names it. On a
 * missing file reports "unknown KIND 'NAME'" at ref, with a suggestion. */
const ynode *loader_read(loader *l, lib_kind kind, const char *name, const ynode *ref);

const klass *load_class(loader *l, const char *name, const ynode *ref);
/* A class named `name` with the given roles (a classless figure's own). */
const klass *make_class(loader *l, const char *name, const char *const *roles,
			const int *parents, size_t count);
/* The class's role index of `role`, or -1. */
int class_role(const klass *k, const char *role);
/* The role of k that `node` names (`what`: "bone role", "contact role"), or
 * -1 after reporting it: "unknown bone role 'R' in BEFORE'NAME'AFTER" and a
 * hint (say before "action ", after "", or "follow (class ", ")"). */
int read_class_role(loader *l, const ynode *node, const char *what, const klass *k,
		    const char *before, const char *name, const char *after);

/* A loaded figure with the nodes its diagnostics point at. */
typedef struct {
	figure figure;
	const ynode *const *bone_names; /* per bone: its `name` node */
} figure_source;

/* A bone's or a prop's look (choreo(5) "A bone"): shape (default Limb), color or
 * texture, diffuse, specular, each checked; `what` ("a bone") names the
 * owner in messages. */
bool read_surface(loader *l, const ynode *n, const char *what, surface *out);

const figure_source *load_figure(loader *l, const char *name, const ynode *ref);
const action *load_action(loader *l, const char *name, const klass *k, const ynode *ref);

#endif
