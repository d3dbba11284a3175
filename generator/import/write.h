/*
 * write: the four YAML files of an import (choreo(1) "CHOREO IMPORT"), made in memory
 * through libyaml's emitter from a plan.
 *
 * import_texts_make() fills four zeroed textbufs that the caller owns and
 * frees with import_texts_free(); false only when memory runs out. Numbers
 * are written in fixed notation with as many digits as give back the very
 * same double, so nothing is lost between the take and the scene.
 */
#ifndef CHOREO_IMPORT_WRITE_H
#define CHOREO_IMPORT_WRITE_H

#include "../base/textbuf.h"
#include "plan.h"

typedef struct {
	const char *name;  /* figure, action and choreography */
	const char *klass; /* the class */
	double fps;
	long entry_frames; /* F: the script entry plays the action in F frames */
	bool in_place;	   /* the ROOT's x, z translation left to a follow path */
	int contacts[2];   /* with in_place: the followed bones */
} import_settings;

typedef struct {
	textbuf klass, figure, action, choreography;
} import_texts;

bool import_texts_make(const import_plan *p, const import_settings *s, import_texts *out);

/* The camera and lights that frame the take are within the MAX_MAGNITUDE
 * (base/limits.h) that choreo reads: a take whose box spans past that cannot
 * be framed. */
bool import_stage_in_range(const import_plan *p);
void import_texts_free(import_texts *t);

/* v in fixed notation, the fewest decimals (up to 30) that read back as v;
 * "-0" folded into "0". out holds IMPORT_NUMBER_MAX bytes; returns the length. */
enum { IMPORT_NUMBER_MAX = 64 };
size_t import_number(char *out, double v);

#endif
