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
#include "../eval/view.h"

typedef struct {
	char *data;
	size_t length, cap;
} textbuf;

void textbuf_free(textbuf *b);

/* The scene text of `frame`, posed in p. */
bool povtext_frame(textbuf *b, const pose *p, long frame);

/*
 * A check rendering (SPEC 5): the figures only, without the choreography's
 * scenery. Only the include files that declare a shape a bone uses are
 * included, and each bone is drawn in its colour (textures left out). With
 * `view`, an orthographic camera and a light at it replace the camera; with
 * `stick`, each bone is a thin cylinder from pivot to end and a sphere at its
 * pivot, in one flat colour per figure.
 */
typedef struct {
	const ortho_camera *view; /* NULL: the choreography's camera */
	bool stick;
	double stick_radius;
} check_style;

bool povtext_check_frame(textbuf *b, const pose *p, long frame,
			 const check_style *style);
/* --poses: one line per drawn bone, `FRAME CHARACTER/FIGURE/BONE` and the 12
 * numbers of its matrix, in the scene text's order and number format. */
bool povtext_poses(textbuf *b, const pose *p, long frame);

#endif
