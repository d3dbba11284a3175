#include "pose.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>

#include "action.h"
#include "path.h"
#include "track.h"

pose *pose_new(const model *m)
{
	pose *p = xmalloc(sizeof(*p));
	if (!p)
		return NULL;
	p->model = m;
	p->lights = xmalloc(sizeof(*p->lights) * (m->light_count + 1));
	p->world = xmalloc(sizeof(*p->world) * (m->bone_count + 1));
	p->shapes = xmalloc(sizeof(*p->shapes) * (m->drawn_count + 1));
	size_t parts = 1;
	for (size_t c = 0; c < m->character_count; c++)
		if (m->characters[c].part_count > parts)
			parts = m->characters[c].part_count;
	p->points = xmalloc(sizeof(*p->points) * parts);
	p->positions = xmalloc(sizeof(*p->positions) * (m->character_count + 1));
	p->paths = xmalloc(sizeof(*p->paths) * (m->character_count + 1));
	for (size_t c = 0; p->paths && c < m->character_count; c++)
		p->paths[c] = NULL;
	if (!p->lights || !p->world || !p->shapes || !p->points || !p->paths ||
	    !p->positions) {
		pose_free(p);
		return NULL;
	}
	for (size_t c = 0; c < m->character_count; c++) {
		if (!m->characters[c].follow.count)
			continue;
		if (!(p->paths[c] = path_runs_new(&m->characters[c]))) {
			pose_free(p);
			return NULL;
		}
	}
	return p;
}

void pose_free(pose *p)
{
	if (!p)
		return;
	free(p->lights);
	free(p->world);
	free(p->shapes);
	free(p->points);
	for (size_t c = 0; p->paths && c < p->model->character_count; c++)
		path_runs_free(p->paths[c]);
	free(p->paths);
	free(p->positions);
	free(p);
}

double focal_to_angle(double focal_length)
{
	return 2 * atan_degrees(18 / focal_length);
}

/* A camera key's point at the frame posed in p: its value, or its target's
 * point plus the value as an offset. */
static vec3 camera_key_point(const track_key *key, const void *context)
{
	const pose *p = context;
	const track_target *t = key->target;
	if (!t)
		return key->value;
	vec3 at = p->positions[t->character];
	if (t->bone >= 0) {
		const character *ch = &p->model->characters[t->character];
		at = affine_apply(p->world[t->world], ch->bones[t->bone].bone->extent);
	}
	return vec3_add(at, key->value);
}

static void pose_camera(pose *p, const camera *c, double frame)
{
	camera_pose *out = &p->camera;
	out->location = track_points_at(&c->location, frame, camera_key_point, p);
	out->look_at = track_points_at(&c->look_at, frame, camera_key_point, p);
	out->sky = track_at(&c->sky, frame);
	double fov = track_at(&c->fov, frame).x;
	out->angle = c->focal ? focal_to_angle(fov) : fov;
}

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

/* A role's motion in one play: mirrored, the partner's reflected; its
 * translation scaled by the play's k. */
static void play_motion(const play_point *pp, int role, motion *out)
{
	if (!pp->action) {
		motion_rest(out);
		return;
	}
	const action *a = pp->action;
	action_motion(a, pp->mirror ? a->klass->mirror_of[role] : role, pp->time,
		      out);
	if (pp->mirror)
		motion_mirror(out);
	out->ch[CH_TX] *= pp->k;
	out->ch[CH_TY] *= pp->k;
	out->ch[CH_TZ] *= pp->k;
}

static void bone_motion(const character_bone *cb, const script_point *sp,
			motion *out)
{
	play_point now = script_play(sp);
	play_motion(&now, cb->bone->role, out);
	if (sp->weight < 1) {
		motion before;
		play_motion(&sp->before, cb->bone->role, &before);
		motion_blend(&before, out, sp->weight, sp->action->slerp, out);
	}
}

void pose_bone_motion(const character *ch, size_t i, double frame, motion *out)
{
	const character_bone *cb = &ch->bones[i];
	script_point sp = script_at(&ch->parts[cb->part].script, frame);
	bone_motion(cb, &sp, out);
}

/* A bone's frame in its parent's space at its figure's script point. */
static affine bone_frame(const character_bone *cb, const script_point *sp)
{
	motion mo;
	bone_motion(cb, sp, &mo);
	return bone_local(cb->bone, &mo);
}

void pose_chain(const character *ch, double frame, affine *out)
{
	const follow_list *f = &ch->follow;
	script_point sp = script_at(&ch->parts[0].script, frame);
	for (size_t i = 0; i < f->chain_count; i++) {
		const character_bone *cb = &ch->bones[f->chain[i]];
		assert(cb->part == 0);
		affine local = bone_frame(cb, &sp);
		out[i] = f->chain_parent[i] < 0
				 ? local
				 : affine_then(local, out[f->chain_parent[i]]);
	}
}

/* Poses one character; returns how many drawn bones it wrote. */
static size_t pose_character(const character *ch, const path_runs *runs,
			     double frame, affine *world, affine *shapes,
			     script_point *points, vec3 *position)
{
	*position = path_at(ch, runs, frame);
	affine root = affine_then(affine_rotate_y(track_at(&ch->heading, frame).x),
				  affine_translate(*position));
	for (size_t i = 0; i < ch->part_count; i++)
		points[i] = script_at(&ch->parts[i].script, frame);
	size_t drawn = 0;
	for (size_t i = 0; i < ch->bone_count; i++) {
		const character_bone *cb = &ch->bones[i];
		affine local = bone_frame(cb, &points[cb->part]);
		assert(cb->parent < (int)i); /* parents first (model.h) */
		world[i] = affine_then(local, cb->parent < 0 ? root
							     : world[cb->parent]);
		if (cb->drawn)
			shapes[drawn++] = affine_then(cb->bone->to_bone, world[i]);
	}
	return drawn;
}

/* Between keys that each keep radius <= falloff (checked at load), the two
 * may cross where they are keyed apart: the cone's radius is then the
 * falloff's. */
static void pose_light(const light *l, double frame, light_pose *out)
{
	out->location = track_at(&l->location, frame);
	out->color = track_at(&l->color, frame);
	if (l->spot) {
		out->point_at = track_at(&l->point_at, frame);
		out->falloff = track_at(&l->falloff, frame).x;
		out->radius = fmin(track_at(&l->radius, frame).x, out->falloff);
		out->tightness = track_at(&l->tightness, frame).x;
	}
	if (l->area) {
		vec3 size = track_at(&l->area_size, frame);
		out->width = size.x;
		out->height = size.y;
	}
}

void pose_frame(pose *p, double frame)
{
	const model *m = p->model;
	for (size_t i = 0; i < m->light_count; i++)
		pose_light(&m->lights[i], frame, &p->lights[i]);
	size_t bones = 0, drawn = 0;
	for (size_t c = 0; c < m->character_count; c++) {
		const character *ch = &m->characters[c];
		drawn += pose_character(ch, p->paths[c], frame, p->world + bones,
					p->shapes + drawn, p->points, &p->positions[c]);
		bones += ch->bone_count;
	}
	pose_camera(p, &m->camera, frame);
}
