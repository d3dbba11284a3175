#include "script.h"

#include <assert.h>
#include <math.h>

#include "search.h"

static const play_options no_options = {false, false, 0, 0, false, 0, 0};

/* The last entry whose start is at or before `frame`; 0 before the first. */
static size_t entry_at(const script *s, double frame)
{
	assert(s->count > 0 && s->start[0] == 0); /* prefix sums from 0 */
	size_t n = search_at_or_before(s->start, s->count, sizeof(*s->start), frame);
	return n ? n - 1 : 0;
}

static const play_options *options_of(const script *s, size_t k)
{
	return s->options ? &s->options[k] : &no_options;
}

/*
 * Entry k's play at u frames into one of its plays: a = u L / F while u < F
 * and L after; phase P > 0 makes it (that + P L) mod L, reverse L minus it;
 * a clip [A, B] takes that over the whole action into A + a (B - A) / L.
 */
static play_point entry_play(const script *s, size_t k, double u)
{
	assert(k < s->count && s->actions[k] && s->frames[k] >= 0);
	const action *a = s->actions[k];
	const play_options *o = options_of(s, k);
	double length = a->length;
	double time = u < s->frames[k] ? u * length / s->frames[k] : length;
	if (o->phase > 0)
		time = length > 0 ? fmod(time + o->phase * length, length) : 0;
	if (o->reverse)
		time = length - time;
	if (o->clipped)
		time = o->clip_from + time * (o->clip_to - o->clip_from) / length;
	play_point p = {a, time, s->k[k], o->mirror};
	return p;
}

/* The end (u = F + H) of the play before play `play` of entry k. */
static play_point play_before(const script *s, size_t k, double play)
{
	if (play > 0)
		return entry_play(s, k, s->span[k]);
	if (k > 0)
		return entry_play(s, k - 1, s->span[k - 1]);
	play_point rest = {NULL, 0, 1, false};
	return rest;
}

script_point script_at(const script *s, double frame)
{
	script_point p = {NULL, 0, 0, 1, false, 1, {NULL, 0, 1, false}};
	if (s->count == 0)
		return p;
	size_t k = entry_at(s, frame);
	assert(k < s->count);
	assert(s->span[k] >= 1 && s->repeat[k] >= 1);
	double u = frame - s->start[k];
	double play = floor(u / s->span[k]);
	if (play > s->repeat[k] - 1)
		play = s->repeat[k] - 1;
	if (play > 0)
		u -= play * s->span[k];
	if (u < 0)
		u = 0;
	play_point now = entry_play(s, k, u);
	p.action = now.action;
	p.entry = k;
	p.time = now.time;
	p.k = now.k;
	p.mirror = now.mirror;
	double blend = options_of(s, k)->blend;
	if (u < blend) {
		double t = u / blend;
		p.weight = 3 * t * t - 2 * t * t * t;
		p.before = play_before(s, k, play);
	}
	return p;
}

play_point script_play(const script_point *p)
{
	play_point now = {p->action, p->time, p->k, p->mirror};
	return now;
}

/* A role's motion in one play: mirrored, the partner's reflected; its
 * translation scaled by the play's k. */
static void play_motion(const play_point *pp, int role, motion *out)
{
	if (!pp->action) {
		motion_rest(out);
		return;
	}
	const action *a = pp->action;
	assert(!pp->mirror || a->klass->mirror_of); /* mirrored plays were checked */
	action_motion(a, pp->mirror ? a->klass->mirror_of[role] : role, pp->time, out);
	if (pp->mirror)
		motion_mirror(out);
	out->ch[CH_TX] *= pp->k;
	out->ch[CH_TY] *= pp->k;
	out->ch[CH_TZ] *= pp->k;
}

void script_point_motion(const script_point *sp, int role, motion *out)
{
	play_point now = script_play(sp);
	play_motion(&now, role, out);
	if (sp->weight < 1) {
		motion before;
		play_motion(&sp->before, role, &before);
		motion_blend(&before, out, sp->weight, sp->action->slerp, out);
	}
}
