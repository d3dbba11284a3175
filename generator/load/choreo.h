/*
 * choreo: a choreography file and everything it names, loaded into one model.
 *
 * choreo_load() reads the choreography and every class, figure, action and
 * include file it needs, checks all of it, and returns an owned model (free it
 * with model_free). On bad input it returns NULL after recording every
 * diagnostic in `d`; nothing half-loaded is ever returned. It prints nothing.
 */
#ifndef CHOREO_LOAD_CHOREO_H
#define CHOREO_LOAD_CHOREO_H

#include <stdbool.h>
#include <stddef.h>

#include "../base/diag.h"
#include "../model.h"

typedef struct {
	const char *const *library_folders; /* -L, searched first, in order */
	size_t library_count;
	const char *shapes_folder; /* choreo's own include files; may be NULL */
	bool no_substitute;	   /* --no-substitute */
	/* --motion-blur: samples (2..64) and shutter (0, 1] in place of the
	 * file's motion_blur; samples -1 turns motion blur off, 0 keeps the
	 * file's. The caller checks the ranges. */
	int blur_samples;
	double blur_shutter;
} load_options;

model *choreo_load(const char *path, const load_options *options, diag_list *d);

#endif
