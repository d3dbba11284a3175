#include "povtext.h"

#include <stdlib.h>
#include <string.h>

#include "numfmt.h"

#ifndef CHOREO_VERSION
#define CHOREO_VERSION "unknown"
#endif

void textbuf_free(textbuf *b)
{
	free(b->data);
	b->data = NULL;
	b->length = b->cap = 0;
}

/* Room for `more` bytes; callers then append without checking. */
static bool reserve(textbuf *b, size_t more)
{
	if (b->cap - b->length >= more)
		return true;
	size_t cap = b->cap ? b->cap : 4096;
	while (cap - b->length < more)
		cap *= 2;
	char *grown = xrealloc(b->data, cap);
	if (!grown)
		return false;
	b->data = grown;
	b->cap = cap;
	return true;
}

static void put(textbuf *b, const char *s)
{
	size_t n = strlen(s);
	memcpy(b->data + b->length, s, n);
	b->length += n;
}

static void put_number(textbuf *b, double v)
{
	b->length += numfmt(b->data + b->length, v);
}

static void put_long(textbuf *b, long v)
{
	put_number(b, (double)v);
}

static void put_vector(textbuf *b, vec3 v)
{
	put(b, "<");
	put_number(b, v.x);
	put(b, ", ");
	put_number(b, v.y);
	put(b, ", ");
	put_number(b, v.z);
	put(b, ">");
}

static void put_matrix(textbuf *b, const affine *a, const char *separator)
{
	for (int r = 0; r < 4; r++) {
		for (int c = 0; c < 3; c++) {
			if (r || c)
				put(b, separator);
			put_number(b, a->m[r][c]);
		}
	}
}

/* Worst case of one bone's lines: names, 17 numbers and the fixed words. */
enum { bone_room = 3 * 64 + 17 * NUMFMT_MAX + 3 * 40 + 256 };

static void put_bone_path(textbuf *b, const character *c, const character_bone *cb)
{
	put(b, c->name);
	put(b, "/");
	put(b, c->parts[cb->part].figure->name);
	put(b, "/");
	put(b, cb->bone->name);
}

static void put_texture(textbuf *b, const bone *bn)
{
	put(b, " texture { ");
	if (bn->texture) {
		put(b, bn->texture);
		put(b, " ");
	} else {
		put(b, "pigment { color rgb ");
		put_vector(b, bn->color);
		put(b, " } ");
	}
	if (!bn->texture || bn->finish_given) {
		put(b, "finish { diffuse ");
		put_number(b, bn->diffuse);
		put(b, " specular ");
		put_number(b, bn->specular);
		put(b, " } ");
	}
	put(b, "}");
}

static bool put_header(textbuf *b, const pose *p, long frame)
{
	const model *m = p->model;
	size_t room = 1024 + 4 * NUMFMT_MAX + strlen(m->name);
	for (size_t i = 0; i < m->include_count; i++)
		room += strlen(m->includes[i].name) + 16;
	if (!reserve(b, room))
		return false;
	put(b, "// choreo " CHOREO_VERSION "\n// choreography ");
	put(b, m->name);
	put(b, "\n// frame ");
	put_long(b, frame);
	put(b, "\n// time ");
	put_number(b, (double)frame / m->fps);
	put(b, "\n#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n");
	for (size_t i = 0; i < m->include_count; i++) {
		put(b, "#include \"");
		put(b, m->includes[i].name);
		put(b, "\"\n");
	}
	put(b, "background { color rgb ");
	put_vector(b, m->background);
	put(b, " }\n");
	return true;
}

static bool put_camera_and_lights(textbuf *b, const pose *p)
{
	const model *m = p->model;
	const camera_pose *c = &p->camera;
	if (!reserve(b, 256 + 10 * NUMFMT_MAX + m->light_count * (64 + 6 * NUMFMT_MAX)))
		return false;
	put(b, "camera { perspective location ");
	put_vector(b, c->location);
	put(b, " sky ");
	put_vector(b, c->sky);
	put(b, " right x*image_width/image_height angle ");
	put_number(b, c->angle);
	put(b, " look_at ");
	put_vector(b, c->look_at);
	put(b, " }\n");
	for (size_t i = 0; i < m->light_count; i++) {
		put(b, "light_source { ");
		put_vector(b, p->lights[i].location);
		put(b, " color rgb ");
		put_vector(b, p->lights[i].color);
		put(b, " }\n");
	}
	return true;
}

bool povtext_frame(textbuf *b, const pose *p, long frame)
{
	const model *m = p->model;
	b->length = 0;
	if (!put_header(b, p, frame) || !put_camera_and_lights(b, p))
		return false;
	const affine *shape = p->shapes;
	for (size_t c = 0; c < m->character_count; c++) {
		const character *ch = &m->characters[c];
		for (size_t i = 0; i < ch->bone_count; i++) {
			const character_bone *cb = &ch->bones[i];
			if (!cb->drawn)
				continue;
			if (!reserve(b, bone_room))
				return false;
			put(b, "// bone ");
			put_bone_path(b, ch, cb);
			put(b, "\nobject { ");
			put(b, cb->bone->shape);
			put(b, " matrix <");
			put_matrix(b, shape++, ", ");
			put(b, ">");
			put_texture(b, cb->bone);
			put(b, " }\n");
		}
	}
	return true;
}

bool povtext_poses(textbuf *b, const pose *p, long frame)
{
	const model *m = p->model;
	b->length = 0;
	const affine *shape = p->shapes;
	for (size_t c = 0; c < m->character_count; c++) {
		const character *ch = &m->characters[c];
		for (size_t i = 0; i < ch->bone_count; i++) {
			const character_bone *cb = &ch->bones[i];
			if (!cb->drawn)
				continue;
			if (!reserve(b, bone_room))
				return false;
			put_long(b, frame);
			put(b, " ");
			put_bone_path(b, ch, cb);
			put(b, " ");
			put_matrix(b, shape++, " ");
			put(b, "\n");
		}
	}
	return true;
}
