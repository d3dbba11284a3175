#include "action.h"

#include <assert.h>
#include <string.h>

#include "ease.h"
#include "search.h"

/* How many entries start at or before `time` (search.h's convention). */
static size_t entries_begun(const subaction_list *list, double time)
{
	if (list->count == 0)
		return 0;
	return search_at_or_before(&list->entries[0].start, list->count,
				   sizeof(list->entries[0]), time);
}

/*
 * The entry that is playing at `time`, NULL before the first entry. *done
 * tells that its targets are reached (a hold, a jump, after the last entry);
 * otherwise *u is the eased u inside its between frames.
 */
static const subaction *playing(const action *a, int role, double time, double *u,
				bool *done)
{
	assert(role >= 0 && (size_t)role < a->klass->role_count);
	const subaction_list *list = &a->by_role[role];
	size_t begun = entries_begun(list, time);
	if (begun == 0)
		return NULL;
	const subaction *e = &list->entries[begun - 1];
	double into = time - e->start;
	*done = into >= e->frames;
	if (!*done)
		*u = ease_apply(e->ease, into / e->frames);
	return e;
}

static void interpolate(const subaction *e, double u, bool done, double out[CH_COUNT])
{
	if (done) {
		memcpy(out, e->to, sizeof(e->to));
		return;
	}
	for (int c = 0; c < CH_COUNT; c++)
		out[c] = e->from[c] + (e->to[c] - e->from[c]) * u;
}

void action_channels(const action *a, int role, double time, double out[CH_COUNT])
{
	double u = 0;
	bool done;
	const subaction *e = playing(a, role, time, &u, &done);
	if (!e)
		memcpy(out, channel_rest, sizeof(channel_rest));
	else
		interpolate(e, u, done, out);
}

void motion_rest(motion *out)
{
	memcpy(out->ch, channel_rest, sizeof(channel_rest));
	out->slerped = false;
}

void action_motion(const action *a, int role, double time, motion *out)
{
	double u = 0;
	bool done;
	const subaction *e = playing(a, role, time, &u, &done);
	if (!e) {
		motion_rest(out);
		return;
	}
	assert(done || (u >= 0 && u <= 1));
	interpolate(e, u, done, out->ch);
	/* at u' = 0 and 1 the angles themselves: the entry before's target, this one's */
	out->slerped = a->slerp && !done && u != 0 && u != 1;
	if (out->slerped)
		out->rotation = quat_slerp(e->from_q, e->to_q, u);
}

quat motion_rotation(const motion *m)
{
	return m->slerped ? m->rotation : channels_rotation(m->ch);
}

void motion_mirror(motion *m)
{
	for (int t = 0; t < ROTATIONS_MAX; t++) {
		m->ch[channel_angle(t, 0)] = -m->ch[channel_angle(t, 0)];
		m->ch[channel_angle(t, 2)] = -m->ch[channel_angle(t, 2)];
	}
	m->ch[CH_TX] = -m->ch[CH_TX];
	if (m->slerped)
		m->rotation = quat_mirror_x(m->rotation);
}

void motion_blend(const motion *before, const motion *now, double w, bool slerp,
		  motion *out)
{
	assert(w >= 0 && w <= 1); /* a blend's smoothstep weight */
	bool by_slerp = slerp || before->slerped || now->slerped;
	quat rotation = quat_identity();
	if (by_slerp) {
		quat from = motion_rotation(before), to = motion_rotation(now);
		if (quat_dot(from, to) < 0)
			to = quat_negate(to);
		rotation = quat_slerp(from, to, w);
	}
	for (int c = 0; c < CH_COUNT; c++)
		out->ch[c] = (1 - w) * before->ch[c] + w * now->ch[c];
	out->slerped = by_slerp;
	out->rotation = rotation;
}

void motion_add(const motion *base, const motion *over, double w, motion *out)
{
	quat added = motion_rotation(over);
	if (added.w < 0)
		added = quat_negate(added); /* the shorter arc from none */
	quat rotation = quat_then(motion_rotation(base),
				  quat_slerp(quat_identity(), added, w));
	for (int c = CH_TX; c <= CH_TZ; c++)
		out->ch[c] = base->ch[c] + w * over->ch[c];
	for (int c = CH_SX; c <= CH_SZ; c++)
		out->ch[c] = base->ch[c] * (1 + w * (over->ch[c] - 1));
	if (out != base)
		for (int t = 0; t < ROTATIONS_MAX; t++)
			for (int a = 0; a < 3; a++)
				out->ch[channel_angle(t, a)] =
					base->ch[channel_angle(t, a)];
	out->slerped = true;
	out->rotation = rotation;
}
