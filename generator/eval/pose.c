#include "pose.h"

#include <stdlib.h>

#include "action.h"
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
	if (!p->lights || !p->world || !p->shapes || !p->points) {
		pose_free(p);
		return NULL;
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
	free(p);
}

double focal_to_angle(double focal_length)
{
	return 2 * atan_degrees(18 / focal_length);
}

static void pose_camera(camera_pose *out, const camera *c, double frame)
{
	out->location = track_at(&c->location, frame);
	out->look_at = track_at(&c->look_at, frame);
	out->sky = track_at(&c->sky, frame);
	double fov = track_at(&c->fov, frame).x;
	out->angle = c->focal ? focal_to_angle(fov) : fov;
}

/*
 * A bone's frame: scale S, rotate ACTION, rotate REST, translate position + kT.
 * Written out: scaling rows and adding a translation to a rotation give the
 * same numbers as the general products with their zeros and ones.
 */
static affine bone_local(const bone *b, const double ch[CH_COUNT], double k)
{
	affine m = affine_roll_tilt_swivel(ch[CH_ROLL], ch[CH_TILT], ch[CH_SWIVEL]);
	for (int c = 0; c < 3; c++) {
		m.m[0][c] *= ch[CH_SX];
		m.m[1][c] *= ch[CH_SY];
		m.m[2][c] *= ch[CH_SZ];
	}
	if (!b->rest_is_identity)
		m = affine_then(m, b->rest_matrix);
	m.m[3][0] = b->position.x + ch[CH_TX] * k;
	m.m[3][1] = b->position.y + ch[CH_TY] * k;
	m.m[3][2] = b->position.z + ch[CH_TZ] * k;
	return m;
}

static void bone_channels(const character_bone *cb, const script_point *sp,
			  double ch[CH_COUNT])
{
	if (sp->action)
		action_channels(sp->action, cb->bone->role, sp->time, ch);
	else
		for (int c = 0; c < CH_COUNT; c++)
			ch[c] = channel_rest[c];
}

/* Poses one character; returns how many drawn bones it wrote. */
static size_t pose_character(const character *ch, double frame, affine *world,
			     affine *shapes, script_point *points)
{
	affine root = affine_then(affine_rotate_y(track_at(&ch->heading, frame).x),
				  affine_translate(track_at(&ch->at, frame)));
	for (size_t i = 0; i < ch->part_count; i++)
		points[i] = script_at(&ch->parts[i].script, frame);
	size_t drawn = 0;
	for (size_t i = 0; i < ch->bone_count; i++) {
		const character_bone *cb = &ch->bones[i];
		const script_point *sp = &points[cb->part];
		double channels[CH_COUNT];
		bone_channels(cb, sp, channels);
		affine local = bone_local(cb->bone, channels, sp->action ? sp->k : 1);
		world[i] = affine_then(local, cb->parent < 0 ? root
							     : world[cb->parent]);
		if (cb->drawn)
			shapes[drawn++] = affine_then(cb->bone->to_bone, world[i]);
	}
	return drawn;
}

void pose_frame(pose *p, double frame)
{
	const model *m = p->model;
	pose_camera(&p->camera, &m->camera, frame);
	for (size_t i = 0; i < m->light_count; i++) {
		p->lights[i].location = track_at(&m->lights[i].location, frame);
		p->lights[i].color = track_at(&m->lights[i].color, frame);
	}
	size_t bones = 0, drawn = 0;
	for (size_t c = 0; c < m->character_count; c++) {
		const character *ch = &m->characters[c];
		drawn += pose_character(ch, frame, p->world + bones,
					p->shapes + drawn, p->points);
		bones += ch->bone_count;
	}
}
