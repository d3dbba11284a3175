/*
 * povtext: one posed frame as scene text, into a reused buffer.
 *
 * The writers fill a textbuf (textbuf.h) of the caller's, replacing its
 * content, and return false when they cannot (below). Every number goes
 * through numfmt, so the text is the same bytes on every machine and in every
 * locale.
 */
#ifndef CHOREO_POVTEXT_H
#define CHOREO_POVTEXT_H

#include <stdbool.h>
#include <stddef.h>

#include "../base/textbuf.h"
#include "../eval/pose.h"
#include "../eval/view.h"

/*
 * A check rendering (choreo(1) "OPTIONS", --view and --stick): the figures only, without
 * the choreography's scenery. Only the include files that declare a shape a bone uses are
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

/*
 * A writer for one model: the text of each bone that never changes (its
 * path, shape and texture) is made once here, so a frame only adds numbers.
 * povtext_new borrows the model and copies the style (NULL: the scene
 * itself; the style's view is borrowed); NULL when memory runs out.
 * povtext_free takes NULL.
 */
typedef struct povtext povtext;

povtext *povtext_new(const model *m, const check_style *style);
/* From now on each frame holds its include files' text in place of its
 * #include lines (each kept as a comment), and so does an include file for
 * each of its own #include lines that names another of them: a frame that
 * needs no other file, for a render farm. */
void povtext_inline_includes(povtext *w);
void povtext_free(povtext *w);

/* The largest size of a number in the scene text (choreo(5) "LIMITS"). */

/* A stick figure's flat colour (linear rgb), by its figure's ordinal: eight
 * colours, in turn. */
vec3 povtext_stick_color(int figure_ordinal);

/* The scene text of `frame`, posed in p (a pose of the writer's model).
 * False when memory runs out, when a number of the frame is not finite or is
 * past MAX_MAGNITUDE (base/limits.h), or when the camera is degenerate: then
 * povtext_unwritable() says which, and the buffer holds nothing to write. */
bool povtext_frame(povtext *w, textbuf *b, const pose *p, long frame);
/* Sample `sample` of `frame` under motion blur (choreo(1) "MOTION BLUR"), posed in p at
 * `time` (in frames, shutter_sample_time's): the frame's text but for its
 * header, which says the sample, the fractional frame it is posed at, and
 * the time in seconds of that frame:
 *   // frame 37
 *   // sample 0 of 5, at frame 36.75
 *   // time 1.53125
 * Fails as povtext_frame does. */
bool povtext_sample(povtext *w, textbuf *b, const pose *p, long frame, int sample,
		    double time);
/* --poses: one line per drawn bone, `FRAME CHARACTER/FIGURE/BONE` and the 12
 * numbers of its matrix, in the scene text's order and number format. Fails
 * as povtext_frame does. */
bool povtext_poses(povtext *w, textbuf *b, const pose *p, long frame);

/* After a false return of the writers: what holds the number that could not
 * be written ("bone 'CHARACTER/FIGURE/BONE'", "the camera", "light 'NAME'"),
 * the number, and why in words ("reaches inf, past the 1e9 ..."; for a
 * degenerate camera, what is wrong with it: see camera_degeneracy), borrowed
 * until the next call; NULL when memory ran out. */
typedef struct {
	double value;
	const char *what;
	const char *why;
} unwritable;

const unwritable *povtext_unwritable(const povtext *w);

#endif
