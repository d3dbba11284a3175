/*
 * pose: one frame of a model evaluated (choreo(5) "SPACE AND SIGN CONVENTIONS").
 *
 * pose_new() allocates the buffers for one model (owned by the pose, freed by
 * pose_free(), which takes NULL); pose_frame() fills them for a frame and is a
 * pure function of (model, frame): nothing carries from one call to the next,
 * so frames can be asked for in any order. The pose borrows the model.
 * pose_new() also builds what each followed path needs (path_runs_new(), a
 * pure function of the model) before any frame is asked for.
 * A frame is posed in steps, each over the one before: every character's
 * position (path.h) and its bones' world frames (skeleton.h); the pins of
 * each character in the order they are listed (pin.h, choreo(5) "A pin"); the drawn
 * bones' shape frames from those world frames; then the camera (a key that tracks a
 * character takes its point from the posed bones: choreo(5) "A tracking target") and the
 * props (prop.h, choreo(5) "A prop"), which read the final poses. pose_new() also works
 * out once what each prop's attach entries need, posing the model at their
 * frames.
 */
#ifndef CHOREO_EVAL_POSE_H
#define CHOREO_EVAL_POSE_H

#include "../model.h"
#include "layer.h"
#include "path.h"
#include "prop.h"
#include "script.h"

typedef struct {
	vec3 location, look_at, sky;
	double angle; /* horizontal, degrees */
} camera_pose;

typedef struct {
	vec3 location, color;
	vec3 point_at;			   /* a spotlight's */
	double radius, falloff, tightness; /* radius at most falloff */
	double width, height;		   /* an area light's panel */
} light_pose;

typedef struct {
	const model *model;
	camera_pose camera;
	light_pose *lights; /* model->light_count */
	/* Per bone of every character, characters in order: bone to world. */
	affine *world;
	/* Per drawn bone, same order: shape space to world (its `object`'s matrix). */
	affine *shapes;
	/* Per character: its path position (the character frame's origin). */
	vec3 *positions;
	script_point *points; /* scratch: one per figure part of a character */
	layer_point *layers;  /* scratch: one per layer of a character */
	path_runs **paths;    /* per character: its followed path, or NULL */
	/* Per prop: shape space to world (choreo(5) "A prop"), and what its attach
	 * entries need. */
	affine *props;
	prop_runs **prop_runs;
	bool camera_reads_pins; /* a camera key tracks a character that pins */
} pose;

pose *pose_new(const model *m);
void pose_free(pose *p);
void pose_frame(pose *p, double frame);

/* The camera alone at `frame` into p->camera, the same numbers as
 * pose_frame() gives it: of the characters, only the points its keys in use
 * track are posed (a bone's end from its ancestors' frames and its own), or,
 * when a key tracks a character that pins (its bones stand where the pins
 * put them, after every character is posed), every character as pose_frame
 * poses them. p's other fields are scratch afterwards. */
void pose_camera_alone(pose *p, double frame);

/* The props alone at `frame` into p->props, the same numbers as pose_frame()
 * gives them: of the characters, only the frames the props riding there read
 * are posed (a bone's from its ancestors' frames and its own, a path frame
 * from the path), or, when a prop rides a bone that a pin can turn (in the
 * subtree a pin turns), every character as pose_frame poses them. p's other
 * fields are scratch afterwards. */
void pose_props_alone(pose *p, double frame);

/* 2 atan(18 / focal_length), in degrees: the horizontal angle on 36 mm film. */
double focal_to_angle(double focal_length);

#endif
