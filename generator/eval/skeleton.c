#include "skeleton.h"

#include <assert.h>

/* ACTION: the slerped quaternion, or the triples in order; a zero triple
 * past the first is left out, so that one triple gives today's matrix. */
static affine action_rotation(const motion *mo)
{
	if (mo->slerped)
		return quat_to_affine(mo->rotation);
	const double *ch = mo->ch;
	affine m = affine_roll_tilt_swivel(ch[CH_ROLL], ch[CH_TILT], ch[CH_SWIVEL]);
	for (int t = 1; t < ROTATIONS_MAX; t++) {
		double r = ch[channel_angle(t, 0)], i = ch[channel_angle(t, 1)],
		       w = ch[channel_angle(t, 2)];
		if (r != 0 || i != 0 || w != 0)
			m = affine_then(m, affine_roll_tilt_swivel(r, i, w));
	}
	return m;
}

/*
 * A bone's frame: scale S, rotate ACTION, rotate REST, translate position + kT
 * (the motion's translation is kT already). Written out: scaling rows and
 * adding a translation to a rotation give the same numbers as the general
 * products with their zeros and ones.
 */
static affine bone_local(const bone *b, const motion *mo)
{
	const double *ch = mo->ch;
	affine m = action_rotation(mo);
	for (int c = 0; c < 3; c++) {
		m.m[0][c] *= ch[CH_SX];
		m.m[1][c] *= ch[CH_SY];
		m.m[2][c] *= ch[CH_SZ];
	}
	if (!b->rest_is_identity)
		m = affine_then(m, b->rest_matrix);
	m.m[3][0] = b->position.x + ch[CH_TX];
	m.m[3][1] = b->position.y + ch[CH_TY];
	m.m[3][2] = b->position.z + ch[CH_TZ];
	return m;
}

void skeleton_at(skeleton_time *t, const character *ch, double frame, script_point *parts,
		 layer_point *layers)
{
	assert(parts && ch->part_count > 0);
	t->ch = ch;
	t->frame = frame;
	t->parts = parts;
	t->layers = layers;
	for (size_t i = 0; i < ch->part_count; i++)
		parts[i] = script_at(&ch->parts[i].script, frame);
	if (layers)
		layer_points(ch, frame, layers);
}

/* Bone cb's motion at t: its part's script point played and blended, then
 * its layers. */
static inline void bone_motion(const skeleton_time *t, const character_bone *cb,
			       motion *out)
{
	script_point_motion(&t->parts[cb->part], cb->bone->role, out);
	const character *ch = t->ch;
	if (!ch->layers.count)
		return;
	size_t i = (size_t)(cb - ch->bones);
	if (t->layers)
		layer_mix(ch, i, t->layers, out);
	else
		layer_mix_at(ch, i, t->frame, out);
}

static inline affine bone_frame(const skeleton_time *t, const character_bone *cb)
{
	motion mo;
	bone_motion(t, cb, &mo);
	return bone_local(cb->bone, &mo);
}

void skeleton_motion(const skeleton_time *t, size_t i, motion *out)
{
	assert(i < t->ch->bone_count);
	const character_bone *cb = &t->ch->bones[i];
	assert(cb->part >= 0 && (size_t)cb->part < t->ch->part_count);
	bone_motion(t, cb, out);
}

affine skeleton_local(const skeleton_time *t, size_t i)
{
	assert(i < t->ch->bone_count);
	return bone_frame(t, &t->ch->bones[i]);
}

void skeleton_world(const skeleton_time *t, affine root, affine *world)
{
	const character *ch = t->ch;
	for (size_t i = 0; i < ch->bone_count; i++) {
		const character_bone *cb = &ch->bones[i];
		affine local = bone_frame(t, cb);
		assert(cb->parent < (int)i); /* parents first (model.h) */
		world[i] = affine_then(local, cb->parent < 0 ? root : world[cb->parent]);
	}
}

affine skeleton_bone_world(const skeleton_time *t, affine root, size_t i)
{
	assert(i < t->ch->bone_count);
	const character_bone *cb = &t->ch->bones[i];
	affine local = bone_frame(t, cb);
	assert(cb->parent < (int)i); /* parents first: the recursion ends */
	return affine_then(
		local,
		cb->parent < 0 ? root : skeleton_bone_world(t, root, (size_t)cb->parent));
}

void skeleton_chain(const character *ch, double frame, affine *out)
{
	const follow_list *f = &ch->follow;
	/* The chain is bones of the character's own figure: part 0 alone. */
	script_point own = script_at(&ch->parts[0].script, frame);
	skeleton_time t = {ch, frame, &own, NULL};
	for (size_t i = 0; i < f->chain_count; i++) {
		const character_bone *cb = &ch->bones[f->chain[i]];
		assert(cb->part == 0);
		assert(f->chain_parent[i] < (int)i);
		affine local = bone_frame(&t, cb);
		out[i] = f->chain_parent[i] < 0
				 ? local
				 : affine_then(local, out[f->chain_parent[i]]);
	}
}
