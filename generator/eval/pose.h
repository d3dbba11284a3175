/*
 * pose: one frame of a model evaluated, SPEC section 4.
 *
 * pose_new() allocates the buffers for one model (owned by the pose, freed by
 * pose_free(), which takes NULL); pose_frame() fills them for a frame and is a
 * pure function of (model, frame): nothing carries from one call to the next,
 * so frames can be asked for in any order. The pose borrows the model.
 * pose_new() also builds what each followed path needs (path_runs_new(), a
 * pure function of the model) before any frame is asked for.
 * The camera is posed last: a key that tracks a character (SPEC 11) takes
 * its point from the posed bones.
 */
#ifndef CHOREO_EVAL_POSE_H
#define CHOREO_EVAL_POSE_H

#include "../model.h"
#include "action.h"
#include "path.h"
#include "script.h"

typedef struct {
	vec3 location, look_at, sky;
	double angle; /* horizontal, degrees */
} camera_pose;

typedef struct {
	vec3 location, color;
	vec3 point_at;                     /* a spotlight's */
	double radius, falloff, tightness; /* radius at most falloff */
	double width, height;              /* an area light's panel */
} light_pose;

typedef struct {
	const model *model;
	camera_pose camera;
	light_pose *lights; /* model->light_count */
	/* Per bone of every character, characters in order: bone to world. */
	affine *world;
	/* Per drawn bone, same order: shape space to world (SPEC 6, matrix). */
	affine *shapes;
	/* Per character: its path position (the character frame's origin). */
	vec3 *positions;
	script_point *points; /* scratch: one per figure part of a character */
	path_runs **paths;    /* per character: its followed path, or NULL */
} pose;

pose *pose_new(const model *m);
void pose_free(pose *p);
void pose_frame(pose *p, double frame);

/*
 * The character-frame matrices (bone to character frame, before the path's
 * heading and position) of ch->follow's chain at `frame`: out[i] for chain[i],
 * chain_count of them. Pure; the seam the followed path measures its contacts
 * through, with the same numbers pose_frame() uses for the bones.
 */
void pose_chain(const character *ch, double frame, affine *out);

/*
 * The motion that poses bone i of character ch at `frame`: its part's script
 * played (mirrored, phased, reversed as the entry says) and blended, the
 * translation already times k. What pose_frame() builds the bone's frame from.
 */
void pose_bone_motion(const character *ch, size_t i, double frame, motion *out);

/* 2 atan(18 / focal_length), in degrees: the horizontal angle on 36 mm film. */
double focal_to_angle(double focal_length);

#endif
