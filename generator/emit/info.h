/*
 * info: the --info JSON summary of a loaded model, into a textbuf.
 *
 * Keys in a fixed order, numbers through numfmt, names unescaped (they are
 * validated names). With motion blur, "motion_blur": {"samples": N,
 * "shutter": S} after "image" (left out without). Returns false only when
 * memory runs out.
 */
#ifndef CHOREO_INFO_H
#define CHOREO_INFO_H

#include "povtext.h"

bool info_json(textbuf *b, const model *m);

#endif
