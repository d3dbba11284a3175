/*
 * pose: one frame of a model evaluated, SPEC section 4.
 *
 * pose_new() allocates the buffers for one model (owned by the pose, freed by
 * pose_free(), which takes NULL); pose_frame() fills them for a frame and is a
 * pure function of (model, frame): nothing carries from one call to the next,
 * so frames can be asked for in any order. The pose borrows the model.
 */
#ifndef CHOREO_EVAL_POSE_H
#define CHOREO_EVAL_POSE_H

#include "../model.h"
#include "script.h"

typedef struct {
	vec3 location, look_at, sky;
	double angle; /* horizontal, degrees */
} camera_pose;

typedef struct {
	vec3 location, color;
} light_pose;

typedef struct {
	const model *model;
	camera_pose camera;
	light_pose *lights; /* model->light_count */
	/* Per bone of every character, characters in order: bone to world. */
	affine *world;
	/* Per drawn bone, same order: shape space to world (SPEC 6, matrix). */
	affine *shapes;
	script_point *points; /* scratch: one per figure part of a character */
} pose;

pose *pose_new(const model *m);
void pose_free(pose *p);
void pose_frame(pose *p, double frame);

/* 2 atan(18 / focal_length), in degrees: the horizontal angle on 36 mm film. */
double focal_to_angle(double focal_length);

#endif
