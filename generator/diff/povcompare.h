/*
 * povcompare: what moved between two scenes read by povread (choreo(1) "CHOREO DIFF").
 *
 * A bone moved by the largest distance between its two matrices' images of
 * the shape-space points <0,0,0>, <0,1,0>, <1,0,0> and <0,0,1> (pivot, end and
 * the two side axes, so that a roll alone counts); the camera and a light by
 * the largest change of any of their vectors or numbers (the camera's angle in
 * degrees). Bones are matched by path: the k-th bone of a path in A with the
 * k-th of that path in B. Lights are matched by their place in the file.
 *
 * pov_compare fills an owned list (start it zeroed, free it with
 * pov_changes_free), in this order: the camera, the lights, A's bones in A's
 * order (moved or only in A), then the bones only in B in B's order. Only
 * moves past the tolerance are listed; `largest` is the largest change of any
 * pair compared, listed or not. False only when memory runs out.
 */
#ifndef CHOREO_POVCOMPARE_H
#define CHOREO_POVCOMPARE_H

#include <stdbool.h>
#include <stddef.h>

#include "povread.h"

typedef enum { POV_CAMERA, POV_LIGHT, POV_BONE } pov_subject;
typedef enum { POV_MOVED, POV_ONLY_A, POV_ONLY_B } pov_change_kind;

typedef struct {
	pov_change_kind kind;
	pov_subject subject;
	size_t index; /* a light's or a bone's index in the scene that has it (A when in both) */
	double amount; /* POV_MOVED: by how much */
} pov_change;

typedef struct {
	pov_change *items;
	size_t count, cap;
	double largest;
} pov_changes;

double pov_bone_distance(const affine *a, const affine *b);
double pov_camera_change(const pov_camera *a, const pov_camera *b);
double pov_light_change(const pov_light *a, const pov_light *b);

bool pov_compare(const pov_scene *a, const pov_scene *b, double tolerance,
		 pov_changes *out);
void pov_changes_free(pov_changes *c);

#endif
