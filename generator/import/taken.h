/*
 * taken: what an import into a library must keep clear of, so that choreo's
 * substitution (a bone named like a figure of the library is replaced by that
 * figure) never touches the take or the library's earlier figures.
 *
 * import_taken_read() lists the figures of LIBDIR (every figures/NAME.yaml)
 * and the import's own figure NAME: no imported bone may be named like one of
 * them. It also finds an earlier figure with a bone named NAME, which the new
 * figure would replace wherever that figure is used. Figure files that cannot
 * be read are passed over (they are not the import's to judge). False only
 * when memory runs out; import_taken_free() releases what it holds.
 */
#ifndef CHOREO_IMPORT_TAKEN_H
#define CHOREO_IMPORT_TAKEN_H

#include <stdbool.h>
#include <stddef.h>

#include "../base/arena.h"

typedef struct {
	const char **figures; /* the library's figures and the import's own */
	size_t figure_count;
	const char *figure_with_bone; /* an earlier figure with a bone NAME, or NULL */
	arena *arena;
} import_taken;

bool import_taken_read(import_taken *t, const char *libdir, const char *name);
void import_taken_free(import_taken *t);

#endif
