#include "pose.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>

#include "../base/limits.h"
#include "path.h"
#include "pin.h"
#include "skeleton.h"
#include "track.h"

static void pose_bodies(void *context, double frame);

/* Whether a key of t tracks a character that pins (choreo(5) "A pin"): its bones then
 * stand where its pins put them, after every character is posed. */
static bool tracks_a_pinned(const model *m, const track *t)
{
	for (size_t i = 0; i < t->count; i++)
		if (t->keys[i].target &&
		    m->characters[t->keys[i].target->character].pin_count)
			return true;
	return false;
}

/* The most parts, or layers, any one character has: at least 1. */
static size_t most_parts(const model *m)
{
	size_t most = 1;
	for (size_t c = 0; c < m->character_count; c++)
		if (m->characters[c].part_count > most)
			most = m->characters[c].part_count;
	return most;
}

static size_t most_layers(const model *m)
{
	size_t most = 1;
	for (size_t c = 0; c < m->character_count; c++)
		if (m->characters[c].layers.count > most)
			most = m->characters[c].layers.count;
	return most;
}

/* The room a frame is made in, sized for the largest of each kind. */
static bool make_room(pose *p, const model *m)
{
	p->lights = xmalloc(sizeof(*p->lights) * (m->light_count + 1));
	p->world = xmalloc(sizeof(*p->world) * (m->bone_count + 1));
	p->shapes = xmalloc(sizeof(*p->shapes) * (m->drawn_count + 1));
	p->points = xmalloc(sizeof(*p->points) * most_parts(m));
	p->layers = xmalloc(sizeof(*p->layers) * most_layers(m));
	p->positions = xmalloc(sizeof(*p->positions) * (m->character_count + 1));
	p->paths = xcalloc(m->character_count + 1, sizeof(*p->paths));
	p->props = xmalloc(sizeof(*p->props) * (m->prop_count + 1));
	p->prop_runs = xcalloc(m->prop_count + 1, sizeof(*p->prop_runs));
	return p->lights && p->world && p->shapes && p->points && p->paths &&
	       p->positions && p->layers && p->props && p->prop_runs;
}

/* What is worked out once for the whole run: the followed paths' runs and
 * the props' attach entries (which pose the frames they start at). */
static bool make_runs(pose *p, const model *m)
{
	for (size_t c = 0; c < m->character_count; c++) {
		if (!m->characters[c].follow.count)
			continue;
		assert(m->characters[c].follow.chain_count <= MAX_FIGURE_BONES);
		if (!(p->paths[c] = path_runs_new(&m->characters[c])))
			return false;
	}
	tracked_world posed = {m, p->world, p->positions};
	for (size_t i = 0; i < m->prop_count; i++)
		if (!(p->prop_runs[i] = prop_runs_new(&m->props[i], pose_bodies, p,
						      &posed)))
			return false;
	return true;
}

pose *pose_new(const model *m)
{
	pose *p = xcalloc(1, sizeof(*p));
	if (!p)
		return NULL;
	p->model = m;
	p->camera_reads_pins = tracks_a_pinned(m, &m->camera.location) ||
			       tracks_a_pinned(m, &m->camera.look_at);
	if (!make_room(p, m) || !make_runs(p, m)) {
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
	free(p->layers);
	for (size_t c = 0; p->paths && c < p->model->character_count; c++)
		path_runs_free(p->paths[c]);
	free(p->paths);
	for (size_t i = 0; p->prop_runs && i < p->model->prop_count; i++)
		prop_runs_free(p->prop_runs[i]);
	free(p->prop_runs);
	free(p->props);
	free(p->positions);
	free(p);
}

double focal_to_angle(double focal_length)
{
	return 2 * atan_degrees(18 / focal_length);
}

static void pose_camera_with(pose *p, double frame, key_point point, const void *context)
{
	const camera *c = &p->model->camera;
	camera_pose *out = &p->camera;
	out->location = track_points_at(&c->location, frame, point, context);
	out->look_at = track_points_at(&c->look_at, frame, point, context);
	out->sky = track_at(&c->sky, frame);
	double fov = track_at(&c->fov, frame).x;
	out->angle = c->focal ? focal_to_angle(fov) : fov;
}

/* The character frame of ch at `frame`, its path position in *position. */
static affine character_root(const character *ch, const path_runs *runs, double frame,
			     vec3 *position)
{
	*position = path_at(ch, runs, frame);
	return affine_then(affine_rotate_y(track_at(&ch->heading, frame).x),
			   affine_translate(*position));
}

/* pose_camera_alone's key points: each target posed on its own. */
typedef struct {
	pose *p;
	double frame;
} alone;

static vec3 camera_key_point_alone(const track_key *key, const void *context)
{
	const alone *a = context;
	const track_target *t = key->target;
	if (!t)
		return key->value;
	const pose *p = a->p;
	assert(t->character < p->model->character_count);
	const character *ch = &p->model->characters[t->character];
	vec3 at;
	affine root = character_root(ch, p->paths[t->character], a->frame, &at);
	if (t->bone >= 0) {
		assert((size_t)t->bone < ch->bone_count);
		skeleton_time st;
		skeleton_at(&st, ch, a->frame, p->points, p->layers);
		affine world = skeleton_bone_world(&st, root, (size_t)t->bone);
		at = affine_apply(world, ch->bones[t->bone].bone->extent);
	}
	return vec3_add(at, key->value);
}

void pose_camera_alone(pose *p, double frame)
{
	const model *m = p->model;
	if (p->camera_reads_pins) {
		pose_bodies(p, frame);
		tracked_world posed = {m, p->world, p->positions};
		pose_camera_with(p, frame, tracked_point, &posed);
		return;
	}
	alone a = {p, frame};
	pose_camera_with(p, frame, camera_key_point_alone, &a);
}

/* The shape frames of ch's drawn bones from its posed world frames; returns
 * how many it wrote. */
static size_t shape_frames(const character *ch, const affine *world, affine *shapes)
{
	size_t drawn = 0;
	for (size_t i = 0; i < ch->bone_count; i++)
		if (ch->bones[i].drawn)
			shapes[drawn++] = affine_then(ch->bones[i].bone->to_bone,
						      world[i]);
	assert(drawn == ch->drawn_count);
	return drawn;
}

/* Poses one character's position and world frames. */
static void pose_character(const character *ch, const path_runs *runs, double frame,
			   affine *world, script_point *points, layer_point *layers,
			   vec3 *position)
{
	affine root = character_root(ch, runs, frame, position);
	skeleton_time t;
	skeleton_at(&t, ch, frame, points, layers);
	skeleton_world(&t, root, world);
}

/* The widest falloff the scene text can hold below 90 degrees, in its 6
 * decimals: a key just under 90 would round to 90 there, and a spline can
 * swing past 90 between keys below it (choreo(5) "A light"). */
#define WIDEST_FALLOFF 89.999999

/* Between keys that each keep radius <= falloff (checked at load), the two
 * may cross where they are keyed apart: the cone's radius is then the
 * falloff's. */
static void pose_light(const light *l, double frame, light_pose *out)
{
	out->location = track_at(&l->location, frame);
	out->color = track_at(&l->color, frame);
	if (l->spot) {
		out->point_at = track_at(&l->point_at, frame);
		out->falloff = fmin(track_at(&l->falloff, frame).x, WIDEST_FALLOFF);
		out->radius = fmin(track_at(&l->radius, frame).x, out->falloff);
		out->tightness = track_at(&l->tightness, frame).x;
	}
	if (l->area) {
		vec3 size = track_at(&l->area_size, frame);
		out->width = size.x;
		out->height = size.y;
	}
}

/*
 * Every character posed, then pinned in the order they are listed (choreo(5) "A pin":
 * a target reads the world frames as they stand), then its shape frames:
 * what the camera and the props read. A pose_bodies_fn for the props'
 * attach entries.
 */
static void pose_bodies(void *context, double frame)
{
	pose *p = context;
	const model *m = p->model;
	size_t bones = 0;
	for (size_t c = 0; c < m->character_count; c++) {
		const character *ch = &m->characters[c];
		pose_character(ch, p->paths[c], frame, p->world + bones, p->points,
			       p->layers, &p->positions[c]);
		bones += ch->bone_count;
	}
	tracked_world posed = {m, p->world, p->positions};
	bones = 0;
	for (size_t c = 0; c < m->character_count; c++) {
		const character *ch = &m->characters[c];
		if (ch->pin_count)
			pin_character(ch, frame, p->world + bones, &posed);
		bones += ch->bone_count;
	}
	size_t drawn = 0;
	bones = 0;
	for (size_t c = 0; c < m->character_count; c++) {
		const character *ch = &m->characters[c];
		drawn += shape_frames(ch, p->world + bones, p->shapes + drawn);
		bones += ch->bone_count;
	}
	assert(bones == m->bone_count && drawn == m->drawn_count);
}

static void pose_props(pose *p, double frame)
{
	const model *m = p->model;
	tracked_world posed = {m, p->world, p->positions};
	for (size_t i = 0; i < m->prop_count; i++)
		p->props[i] = prop_at(&m->props[i], p->prop_runs[i], &posed, frame);
}

/* The frame target t of a riding prop reads, posed alone into p's arrays:
 * its character's path position, and its bone's world frame. */
static void pose_target_alone(pose *p, const track_target *t, double frame)
{
	const model *m = p->model;
	assert(t->character < m->character_count);
	const character *ch = &m->characters[t->character];
	affine root = character_root(ch, p->paths[t->character], frame,
				     &p->positions[t->character]);
	if (t->bone < 0)
		return;
	assert((size_t)t->bone < ch->bone_count && t->world < m->bone_count);
	skeleton_time st;
	skeleton_at(&st, ch, frame, p->points, p->layers);
	p->world[t->world] = skeleton_bone_world(&st, root, (size_t)t->bone);
}

/* Whether a pin of the target's character can turn the target's frame: a
 * bone in the subtree a pin turns (a two-bone pin's A and what hangs from
 * it, an aim's bone and its descendants). No pin moves a path frame. */
static bool target_pinned(const model *m, const track_target *t)
{
	const character *ch = &m->characters[t->character];
	for (size_t k = 0; t->bone >= 0 && k < ch->pin_count; k++) {
		const pin *pn = &ch->pins[k];
		size_t first = pn->aims ? pn->bone : pn->parent;
		size_t end = pn->aims ? pn->bone_end : pn->parent_end;
		if ((size_t)t->bone >= first && (size_t)t->bone < end)
			return true;
	}
	return false;
}

void pose_props_alone(pose *p, double frame)
{
	const model *m = p->model;
	bool bodies_posed = false;
	for (size_t i = 0; i < m->prop_count && !bodies_posed; i++) {
		const attach_entry *e = prop_riding_at(&m->props[i], p->prop_runs[i],
						       frame);
		if (e && target_pinned(m, &e->target)) {
			pose_bodies(p, frame);
			bodies_posed = true;
		} else if (e) {
			pose_target_alone(p, &e->target, frame);
		}
	}
	pose_props(p, frame);
}

void pose_frame(pose *p, double frame)
{
	const model *m = p->model;
	for (size_t i = 0; i < m->light_count; i++)
		pose_light(&m->lights[i], frame, &p->lights[i]);
	pose_bodies(p, frame);
	tracked_world posed = {m, p->world, p->positions};
	pose_camera_with(p, frame, tracked_point, &posed);
	pose_props(p, frame);
}
