/*
 * view: check renderings (SPEC 5, --view and --stick).
 *
 * view_bounds() poses every frame of the model and returns the box around
 * every drawn bone over the whole choreography (pivots and ends, widened by
 * each bone's radius), so that every slice of a render farm frames the same
 * box. view_camera() places an orthographic camera on one of the six ordinal
 * sides of that box, framing it for the image's aspect ratio. Both are pure;
 * view_bounds uses the caller's pose as scratch.
 */
#ifndef CHOREO_EVAL_VIEW_H
#define CHOREO_EVAL_VIEW_H

#include <stdbool.h>

#include "pose.h"

typedef enum { VIEW_FRONT, VIEW_BACK, VIEW_LEFT, VIEW_RIGHT, VIEW_TOP, VIEW_BOTTOM } view_side;

typedef struct {
	vec3 lo, hi;
	bool empty; /* no drawn bone at all */
} box;

typedef struct {
	vec3 location, look_at, sky;
	double width, height; /* the view's size in world units */
} ortho_camera;

/* "front" ... "bottom" to a side; false for another word. */
bool view_side_named(const char *name, view_side *out);
box view_bounds(pose *p);
ortho_camera view_camera(view_side side, box b, double aspect);

#endif
