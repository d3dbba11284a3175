/*
 * povread: choreo's own scene text read back, for `choreo
 * diff`: the camera, the lights and every `// bone` and `// prop` line with
 * its matrix (a prop kept among the bones, its path `prop/NAME`).
 *
 * The reader knows exactly the lines povtext writes, with numfmt's numbers
 * and the name rules of the loader (bone paths CHARACTER/FIGURE/BONE of
 * names, shapes POV-Ray identifiers). Comment lines other than `// bone`
 * and `// prop`,
 * `#version`, `#include`, `global_settings` and `background` lines are passed
 * over. Any other line, or a line that breaks its own form, is an error
 * recorded in d at FILE:LINE:COLUMN (`file` is borrowed for the diagnostics).
 *
 * pov_scene_read returns an owned scene, or NULL on an error (recorded) or
 * when memory runs out (recorded as "out of memory"). The text is borrowed
 * and need not be terminated; the scene keeps no pointer into it.
 * pov_scene_free takes NULL.
 */
#ifndef CHOREO_POVREAD_H
#define CHOREO_POVREAD_H

#include <stdbool.h>
#include <stddef.h>

#include "../base/diag.h"
#include "../base/xform.h"

/* The camera as written: perspective (angle) or a check rendering's
 * orthographic view (width and height). A field the line leaves out is 0,
 * and sky <0, 1, 0>. */
typedef struct {
	bool orthographic;
	vec3 location, sky, look_at;
	double angle, width, height;
} pov_camera;

/* A light as written; a spotlight's and an area light's parts are 0 when
 * the line has none. */
typedef struct {
	vec3 location, color, point_at;
	double radius, falloff, tightness; /* a spotlight's */
	double width, height;		   /* an area light's panel */
	double samples[2];
} pov_light;

typedef struct {
	const char *path; /* CHARACTER/FIGURE/BONE, or prop/NAME */
	affine matrix;	  /* shape space to world space */
	int line;	  /* of its `// bone` line */
} pov_bone;

typedef struct {
	bool has_camera;
	pov_camera camera;
	pov_light *lights;
	size_t light_count;
	pov_bone *bones; /* in file order */
	size_t bone_count;
	struct arena *arena;
} pov_scene;

pov_scene *pov_scene_read(const char *file, const char *text, size_t length,
			  diag_list *d);
void pov_scene_free(pov_scene *s);

#endif
