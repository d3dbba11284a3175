/*
 * layer evaluation: a character's layers mixed into its bones' motion
 * (choreo(5) "A layer").
 *
 * A layer plays at frame f when 0 <= f - start < its script's span; its
 * motion is its script's at f - start (script.h: entries found by a binary
 * search, so any frame costs the same), its weight w its weight track at f.
 * A bone takes, in the order the layers are listed, each that plays, holds
 * the bone in its mask, has w > 0, and whose playing action lists the bone's
 * role (mirrored: the partner's; while it blends in, the action it blends
 * from counts too): `replace` is motion_blend() from the motion so far to the
 * layer's by w (w = 1: the layer's exactly), `add` is motion_add().
 *
 * Pure: reads the model, writes the caller's arrays.
 */
#ifndef CHOREO_EVAL_LAYER_H
#define CHOREO_EVAL_LAYER_H

#include "../model.h"
#include "action.h"
#include "script.h"

/* One layer at one frame. */
typedef struct {
	bool playing; /* plays, with a weight above 0 */
	double weight;
	script_point point;
} layer_point;

/* Every layer of ch at `frame`: out[ch->layers.count]. */
void layer_points(const character *ch, double frame, layer_point *out);

/* Bone i's motion so far, `mo`, with the layers mixed in; `points` from
 * layer_points() at the frame. */
void layer_mix(const character *ch, size_t i, const layer_point *points, motion *mo);

/* The same at `frame`, each layer that drives bone i evaluated here. */
void layer_mix_at(const character *ch, size_t i, double frame, motion *mo);

/*
 * For a followed path: the first frame at or after `frame` at which a layer
 * over a bone of the follow chain plays (HUGE_VAL when none does), and the
 * frame after which none plays (-HUGE_VAL when none ever does).
 */
double layer_follow_from(const character *ch, double frame);
double layer_follow_end(const character *ch);

#endif
