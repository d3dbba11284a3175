#include "layer.h"

#include <math.h>

#include "track.h"

static bool plays_at(const layer *ly, double frame)
{
	double u = frame - ly->start;
	return u >= 0 && u < ly->script.total;
}

static layer_point point_at(const layer *ly, double frame)
{
	layer_point lp = {false, 0, {0}};
	if (!plays_at(ly, frame))
		return lp;
	lp.weight = track_at(&ly->weight, frame).x;
	lp.playing = lp.weight > 0;
	if (lp.playing)
		lp.point = script_at(&ly->script, frame - ly->start);
	return lp;
}

void layer_points(const character *ch, double frame, layer_point *out)
{
	for (size_t i = 0; i < ch->layers.count; i++)
		out[i] = point_at(&ch->layers.items[i], frame);
}

/* Whether a play's action lists `role` (mirrored: its partner). */
static bool lists(const play_point *pp, int role)
{
	const action *a = pp->action;
	if (!a)
		return false;
	return a->by_role[pp->mirror ? a->klass->mirror_of[role] : role].count > 0;
}

static void mix_one(const layer *ly, const layer_point *lp, int role, motion *mo)
{
	const script_point *sp = &lp->point;
	play_point now = script_play(sp);
	if (!lists(&now, role) && !(sp->weight < 1 && lists(&sp->before, role)))
		return;
	motion n;
	script_point_motion(sp, role, &n);
	if (ly->mode == LAYER_ADD)
		motion_add(mo, &n, lp->weight, mo);
	else if (lp->weight >= 1)
		*mo = n;
	else
		motion_blend(mo, &n, lp->weight, sp->action->slerp, mo);
}

void layer_mix(const character *ch, size_t i, const layer_point *points, motion *mo)
{
	const character_bone *cb = &ch->bones[i];
	for (size_t k = 0; k < ch->layers.count; k++)
		if (points[k].playing &&
		    layer_drives(&ch->layers.items[k], cb, ch->parts))
			mix_one(&ch->layers.items[k], &points[k], cb->bone->role, mo);
}

void layer_mix_at(const character *ch, size_t i, double frame, motion *mo)
{
	const character_bone *cb = &ch->bones[i];
	for (size_t k = 0; k < ch->layers.count; k++) {
		const layer *ly = &ch->layers.items[k];
		if (!layer_drives(ly, cb, ch->parts))
			continue;
		layer_point lp = point_at(ly, frame);
		if (lp.playing)
			mix_one(ly, &lp, cb->bone->role, mo);
	}
}

double layer_follow_from(const character *ch, double frame)
{
	double first = HUGE_VAL;
	for (size_t k = 0; k < ch->layers.count; k++) {
		const layer *ly = &ch->layers.items[k];
		double end = ly->start + ly->script.total;
		if (!ly->on_follow || frame >= end)
			continue;
		first = fmin(first, fmax(frame, ly->start));
	}
	return first;
}

double layer_follow_end(const character *ch)
{
	double end = -HUGE_VAL;
	for (size_t k = 0; k < ch->layers.count; k++) {
		const layer *ly = &ch->layers.items[k];
		if (ly->on_follow)
			end = fmax(end, ly->start + ly->script.total);
	}
	return end;
}
