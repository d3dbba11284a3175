/*
 * povtext: one posed frame as text (SPEC section 6), into a reused buffer.
 *
 * A textbuf is owned by its user: start it zeroed, reuse it across frames
 * (each call replaces its content), free it with textbuf_free. The writers
 * return false only when memory runs out. Every number goes through numfmt, so
 * the text is the same bytes on every machine and in every locale.
 */
#ifndef CHOREO_POVTEXT_H
#define CHOREO_POVTEXT_H

#include <stdbool.h>
#include <stddef.h>

#include "../eval/pose.h"

typedef struct {
	char *data;
	size_t length, cap;
} textbuf;

void textbuf_free(textbuf *b);

/* The scene text of `frame`, posed in p. */
bool povtext_frame(textbuf *b, const pose *p, long frame);
/* --poses: one line per drawn bone, `FRAME CHARACTER/FIGURE/BONE` and the 12
 * numbers of its matrix, in the scene text's order and number format. */
bool povtext_poses(textbuf *b, const pose *p, long frame);

#endif
