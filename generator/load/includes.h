/*
 * includes: the POV-Ray files a choreography's frames include.
 *
 * Internal to load/. load_includes() finds each wanted file (beside the
 * choreography, then in the library folders, then in the shapes folder), reads
 * it once into the model (`out`, count entries, owned by l->out), and records
 * the identifiers they `#declare` in l->declared, so that shapes and textures
 * can be checked before anything is written.
 */
#ifndef CHOREO_INCLUDES_H
#define CHOREO_INCLUDES_H

#include "loader.h"

typedef struct {
	const char *name;
	const ynode *ref; /* where the name was written, for diagnostics */
} include_request;

bool load_includes(loader *l, const include_request *wanted, size_t count,
		   const char *beside, const char *shapes_dir, include_file *out);

#endif
