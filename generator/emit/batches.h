/*
 * batches: `choreo --batches FILE`, the master scenes of a renderer's batches.
 *
 * A renderer (choreo-render) renders the frames in batches of consecutive
 * frames, one POV-Ray run a batch through POV-Ray's animation loop. Each line
 * of FILE is one batch, a frame list as -f takes it (`40-45`, `3,5,9`): for
 * each, a master scene (animation_batch_scene) is written into the folder,
 * NAME_0040_batch.pov after the batch's first frame, and the line
 * `batch 40 NAME_0040_batch.pov` is appended to `said`. Blank lines are
 * skipped. Nothing else is written; the frames themselves are a run's. All
 * or none: when a scene cannot be written (a full disk), those written
 * before it are removed again.
 */
#ifndef CHOREO_BATCHES_H
#define CHOREO_BATCHES_H

#include <stdio.h>

#include "../base/textbuf.h"
#include "../model.h"

typedef enum {
	BATCHES_DONE,
	BATCHES_BAD_LINE, /* line, text and why say which and why */
	BATCHES_OUT_OF_MEMORY,
	BATCHES_CANNOT_READ,  /* errno says why */
	BATCHES_CANNOT_WRITE, /* name says which file; errno why */
} batches_result;

typedef struct {
	long line;
	char text[64]; /* the start of the line */
	const char *why;
	char name[512];
} batches_failure;

batches_result batches_write(FILE *in, const model *m, const char *folder, textbuf *said,
			     batches_failure *failure);

#endif
