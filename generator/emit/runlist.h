/*
 * runlist: what a run writes, as `choreo --list` prints it, for the tools
 * built on choreo (choreo-render, the demo, the check renderings) so that
 * they never work out frame names, digits or the frame list themselves.
 *
 * One item a line, a word and its values, a file name always last on its
 * line (it may hold spaces):
 *   name BASE              the base name of the files
 *   fps 24                 frames per second (numfmt's format)
 *   image 640 480          the image's width and height
 *   frames 96              the choreography's frames (not only those written)
 *   motion_blur 5 0.5      under motion blur only (choreo(1) "MOTION BLUR"): its
 *                          samples a frame and its shutter (numfmt's format)
 *   folder out/walk        where the files go
 *   include NAME           each include file copied there
 *   animation NAME         NAME.ini and the master scene NAME.pov
 *   frame 37 NAME          each frame written, once, in increasing order
 *   sample 37 0 NAME       with motion blur, after each frame line: each of
 *                          its samples, 0 to N-1 (NAME_0037_s0.pov ...)
 * and for a check rendering (`check` not NULL):
 *   view front from -z, looking along +z    with --view: the way it looks
 *   stick 0.9 0.2 0.15 FIGURE               with --stick: each figure drawn
 *                                           and its flat colour (linear rgb),
 *                                           in the order figures were loaded
 * runlist_text fills b (replacing its content); false when memory runs out.
 */
#ifndef CHOREO_RUNLIST_H
#define CHOREO_RUNLIST_H

#include "animation.h"

typedef struct {
	bool stick, has_view;
	view_side view;
} runlist_check;

bool runlist_text(textbuf *b, const model *m, const frame_set *s, const char *folder,
		  const runlist_check *check);

#endif
