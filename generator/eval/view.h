/*
 * view: check renderings (choreo(1) "OPTIONS", --view and --stick).
 *
 * view_bounds() poses every frame of the model and returns the box around
 * every drawn bone over the whole choreography (pivots and ends, widened by
 * each bone's radius) and every prop's origin (widened by its scale), so
 * that every slice of a render farm frames the same
 * box. view_camera() places an orthographic camera on one of the six ordinal
 * sides of that box: it gives the sides of the box as seen from there, with a
 * tenth of margin, and the scene text fits them to whatever image the view is
 * rendered at (its aspect taken from the image: never stretched). Both are
 * pure; view_bounds uses the caller's pose as scratch. view_looks_along()
 * says in words which way a view looks, in the world's axes (a figure's own
 * front plays no part: "front" looks along +z from -z).
 */
#ifndef CHOREO_EVAL_VIEW_H
#define CHOREO_EVAL_VIEW_H

#include <stdbool.h>

#include "pose.h"

typedef enum {
	VIEW_FRONT,
	VIEW_BACK,
	VIEW_LEFT,
	VIEW_RIGHT,
	VIEW_TOP,
	VIEW_BOTTOM
} view_side;

typedef struct {
	vec3 lo, hi;
	bool empty; /* no drawn bone at all */
} box;

typedef struct {
	vec3 location, look_at, sky;
	/* the box's sides across the image and upward in it, with a tenth of
	 * margin, in world units; the image shows at least this much */
	double across, upward;
} ortho_camera;

/* "front" ... "bottom" to a side; false for another word. */
bool view_side_named(const char *name, view_side *out);
box view_bounds(pose *p);
ortho_camera view_camera(view_side side, box b);
/* "front" ... "bottom", and "from -z, looking along +z" ... */
const char *view_side_name(view_side side);
const char *view_looks_along(view_side side);

#endif
