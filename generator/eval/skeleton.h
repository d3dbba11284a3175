/*
 * skeleton: a character's forward kinematics at a frame (choreo(5)
 * "SPACE AND SIGN CONVENTIONS").
 *
 * A bone's frame is scale S, rotate ACTION, rotate REST, translate position +
 * kT; world[i] = local[i] then world[parent[i]], in one forward loop over the
 * character's bones (parents first, model.h). Pure functions of (character,
 * frame) that write into the caller's arrays: nothing is allocated, so the
 * per-frame path stays allocation-free.
 *
 * Every bone's motion comes through one seam, the motion skeleton_motion()
 * returns (skeleton_world() and skeleton_chain() pose with the same): the
 * script point of the bone's figure part, played and blended, then the
 * character's layers mixed in (layer.h), so that the bones posed for a frame
 * and the chain a followed path measures (skeleton_chain) agree.
 * skeleton_world() poses the bones only; what reads or corrects a
 * character's world frames after posing runs over its output.
 */
#ifndef CHOREO_EVAL_SKELETON_H
#define CHOREO_EVAL_SKELETON_H

#include "../model.h"
#include "action.h"
#include "layer.h"
#include "script.h"

/*
 * A character at one frame: the frame, per figure part its script's point
 * there (parts[i] for ch->parts[i], filled by skeleton_at()), and per layer
 * its point (layers[i] for ch->layers.items[i]; NULL: each bone evaluates the
 * layers that drive it).
 */
typedef struct {
	const character *ch;
	double frame;
	script_point *parts; /* borrowed: ch->part_count of them */
	const layer_point *layers;
} skeleton_time;

/* Fills t for ch at `frame`, with `parts` (ch->part_count, the caller's) and
 * `layers` (ch->layers.count, the caller's; may be NULL). */
void skeleton_at(skeleton_time *t, const character *ch, double frame, script_point *parts,
		 layer_point *layers);

/*
 * The motion that poses bone i at t: its part's script played (mirrored,
 * phased, reversed as the entry says) and blended, the translation already
 * times k, with the layers that drive it mixed in.
 */
void skeleton_motion(const skeleton_time *t, size_t i, motion *out);

/* Bone i's frame in its parent's space at t. */
affine skeleton_local(const skeleton_time *t, size_t i);

/*
 * The world frame of every bone of t's character: world[i] for ch->bones[i]
 * (bone_count of them), the character frame being `root`.
 */
void skeleton_world(const skeleton_time *t, affine root, affine *world);

/*
 * The world frame of bone i alone, as skeleton_world() poses it (the same
 * numbers): its ancestors' frames and its own, nothing else.
 */
affine skeleton_bone_world(const skeleton_time *t, affine root, size_t i);

/*
 * The character-frame matrices (bone to character frame, before the path's
 * heading and position) of ch->follow's chain at `frame`: out[i] for chain[i],
 * chain_count of them (at most MAX_FIGURE_BONES). The seam the followed path
 * measures its contacts through, with the numbers skeleton_world() poses the
 * bones with.
 */
void skeleton_chain(const character *ch, double frame, affine *out);

#endif
