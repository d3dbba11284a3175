/*
 * library: names to files over the library folders, each file read once.
 *
 * A library is searched folder by folder in the order they were added (the -L
 * folders, then the choreography's `library:` folders); the first folder that
 * has KIND/NAME.yaml wins. Parsed files are cached for the library's life.
 * Everything is allocated from the arena given to library_new (borrowed; the
 * caller frees it). Names must already be valid names (is_name), so that a
 * name can never climb out of a folder.
 */
#ifndef CHOREO_LIBRARY_H
#define CHOREO_LIBRARY_H

#include <stdbool.h>

#include "ynode.h"

typedef enum { LIB_CLASS, LIB_FIGURE, LIB_ACTION } lib_kind;

typedef struct library library;

library *library_new(arena *a, diag_list *d);
bool library_add_folder(library *lib, const char *folder);

/* True when some folder has KIND/NAME.yaml. */
bool library_has(library *lib, lib_kind kind, const char *name);
/*
 * The parsed root of KIND/NAME.yaml, or NULL: *failed tells a file that could
 * not be read or parsed (already reported) from a name no folder has.
 */
const ynode *library_find(library *lib, lib_kind kind, const char *name, bool *failed);

/* Every NAME with a KIND/NAME.yaml in some folder (for suggestions); the
 * array is borrowed from the library. False when out of memory. */
bool library_names(library *lib, lib_kind kind, const char *const **names, size_t *count);

/* The path of a file in the first folder (of `first`, then the library
 * folders, then `last`) that has it, or NULL. */
const char *library_find_file(library *lib, const char *first, const char *name,
			      const char *last);

/* dir/name, with no second '/' when dir ends in one; from the arena, NULL
 * when out of memory. */
char *path_join(arena *a, const char *dir, const char *name);

/* "class", "figure", "action" */
const char *lib_kind_name(lib_kind kind);

#endif
