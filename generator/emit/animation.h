/*
 * animation: POV-Ray's own way to render a run's frames. Beside the frames,
 * choreo writes NAME.ini and a master scene NAME.pov, so that `povray
 * NAME.ini` in the output folder renders every frame written with POV-Ray's
 * animation loop, and `povray NAME.ini +SF10 +EF20` a slice.
 *
 * The frames written are a frame_set (base/frames.h). When the set is
 * "even" (exactly first, first + step, ..., last), POV-Ray's
 * frame_number is choreo's frame number (Initial_Frame, Final_Frame and
 * Frame_Step over the frames written). Otherwise POV-Ray's frames are numbered
 * 1 to count, and the master scene maps frame k to the k-th frame written.
 *
 * A batch master scene is the same over a batch of the frames written, for
 * one POV-Ray run that renders them (choreo --batches, choreo-render): its
 * frames are always numbered 1 to count, even or not.
 *
 * The writers fill a textbuf (replacing its content) and return false only
 * when memory runs out. The text depends on the model and the set alone:
 * the same bytes for the same input and options.
 */
#ifndef CHOREO_ANIMATION_H
#define CHOREO_ANIMATION_H

#include <stdbool.h>

#include "../base/frames.h"
#include "povtext.h"

/* "NAME.ini" and "NAME.pov" into out (size n). */
void animation_ini_name(char *out, size_t n, const char *base);
void animation_scene_name(char *out, size_t n, const char *base);

bool animation_ini(textbuf *b, const model *m, const frame_set *s);
bool animation_scene(textbuf *b, const model *m, const frame_set *s);

/* "NAME_0040_batch.pov" (the batch's first frame, digits as the frames'). */
void animation_batch_scene_name(char *out, size_t n, const char *base, long first,
				int digits);
bool animation_batch_scene(textbuf *b, const model *m, const frame_set *s);

#endif
