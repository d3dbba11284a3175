#include "povtext.h"

#include <assert.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../base/limits.h"
#include "../base/povscan.h"

#ifndef CHOREO_VERSION
#define CHOREO_VERSION "unknown"
#endif

/* The 12 numbers of a matrix, row by row, `separator` between each two. */
static void put_matrix(textbuf *b, const affine *a, const char *separator)
{
	textbuf_add_numbers(b, &a->m[0][0], 12, separator);
}

/* CHARACTER/FIGURE/BONE; a figure that stands in a character more than once
 * (substituted for two bones) is FIGURE#2, FIGURE#3 ... from its second
 * instance on, in depth-first order, so that every path is distinct. */
static void put_bone_path(textbuf *b, const character *c, const character_bone *cb,
			  int instance)
{
	textbuf_add_all(b, c->name, "/", c->parts[cb->part].figure->name);
	if (instance > 1)
		textbuf_add_all(b, "#", instance);
	textbuf_add_all(b, "/", cb->bone->name);
}

/* Per bone of the character, which instance of its figure it belongs to
 * (1, 2 ...): a new one starts at each patriarch. Parents come first. */
static int *figure_instances(const character *c)
{
	int figures = 0; /* ordinals of the character's figures stay below */
	for (size_t p = 0; p < c->part_count; p++)
		if (c->parts[p].figure->ordinal >= figures)
			figures = c->parts[p].figure->ordinal + 1;
	int *instance = xmalloc(sizeof(*instance) * (c->bone_count + 1));
	int *seen = xmalloc(sizeof(*seen) * ((size_t)figures + 1));
	if (!instance || !seen) {
		free(instance);
		free(seen);
		return NULL;
	}
	memset(seen, 0, sizeof(*seen) * ((size_t)figures + 1));
	for (size_t i = 0; i < c->bone_count; i++) {
		const character_bone *cb = &c->bones[i];
		const figure *f = c->parts[cb->part].figure;
		if (cb->bone == f->bones || cb->parent < 0)
			instance[i] = ++seen[f->ordinal];
		else
			instance[i] = instance[cb->parent];
	}
	free(seen);
	return instance;
}

/* A bone's or a prop's texture; `plain` (check renderings): its colour. */
static void put_texture(textbuf *b, const surface *s, bool plain)
{
	textbuf_add(b, " texture { ");
	if (s->texture && !plain)
		textbuf_add_all(b, s->texture, " ");
	else
		textbuf_add_all(b, "pigment { color rgb ", s->color, " } ");
	if (!s->texture || s->finish_given || plain)
		textbuf_add_all(b, "finish { diffuse ", s->diffuse, " specular ",
				s->specular, " } ");
	textbuf_add(b, "}");
}

/* Check renderings include only what the bones' shapes need; sticks nothing. */
static bool wanted(const include_file *f, const check_style *style)
{
	return !style || (!style->stick && f->declares_shapes);
}

/* The include file of that name among the model's, or NULL. */
static const include_file *include_named(const model *m, const char *name, size_t n)
{
	for (size_t i = 0; i < m->include_count; i++)
		if (strlen(m->includes[i].name) == n &&
		    memcmp(m->includes[i].name, name, n) == 0)
			return &m->includes[i];
	return NULL;
}

/* The name of a line `#include "NAME"` (spaces and tabs around), or NULL. */
static const char *included_name(const char *line, const char *end, size_t *n)
{
	while (line < end && (*line == ' ' || *line == '\t'))
		line++;
	if ((size_t)(end - line) < 10 || memcmp(line, "#include", 8) != 0)
		return NULL;
	line += 8;
	while (line < end && (*line == ' ' || *line == '\t'))
		line++;
	if (line == end || *line++ != '"')
		return NULL;
	const char *name = line;
	while (line < end && *line != '"')
		line++;
	if (line == end)
		return NULL;
	*n = (size_t)(line - name);
	for (line++; line < end; line++)
		if (*line != ' ' && *line != '\t' && *line != '\r')
			return NULL;
	return name;
}

/* Whether the line at s starts with the directive at `hash` (blanks before). */
static bool starts_with(const char *s, const char *hash)
{
	while (s < hash && (*s == ' ' || *s == '\t'))
		s++;
	return s == hash;
}

/* An include file's text, with each of its own #include lines (outside
 * comments and strings, base/povscan.h) that names another of the model's
 * include files replaced by that file's text, the line kept as a comment
 * (8 levels deep at most). */
static void put_inlined(textbuf *b, const model *m, const include_file *f, int depth)
{
	const char *s = f->text, *end = f->text + f->length;
	const char *hash = povscan_directive(s, end);
	while (s < end) {
		const char *eol = memchr(s, '\n', (size_t)(end - s));
		const char *next = eol ? eol + 1 : end;
		while (hash < s)
			hash = povscan_directive(hash + 1, end);
		size_t n = 0;
		const char *name = depth < 8 && hash < next && starts_with(s, hash)
					   ? included_name(s, eol ? eol : end, &n)
					   : NULL;
		const include_file *inner = name ? include_named(m, name, n) : NULL;
		if (inner)
			textbuf_add(b, "// ");
		textbuf_add_bytes(b, s, (size_t)(next - s));
		if (!eol)
			textbuf_add_char(b, '\n');
		if (inner)
			put_inlined(b, m, inner, depth + 1);
		s = next;
	}
}

/* Which picture of its frame a scene is: the frame itself (sample < 0) or a
 * sample of it under motion blur, posed at `time` (in frames). */
typedef struct {
	long frame;
	int sample;
	double time;
} stamp;

static void put_header(textbuf *b, const pose *p, const stamp *at,
		       const check_style *style, bool inline_includes)
{
	const model *m = p->model;
	textbuf_add_all(b, "// choreo " CHOREO_VERSION "\n// choreography ", m->name,
			"\n// frame ", at->frame);
	if (at->sample >= 0)
		textbuf_add_all(b, "\n// sample ", at->sample, " of ", m->blur_samples,
				", at frame ", at->time);
	textbuf_add_all(b, "\n// time ", at->time / m->fps,
			"\n#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n");
	for (size_t i = 0; i < m->include_count; i++) {
		if (!wanted(&m->includes[i], style))
			continue;
		if (inline_includes)
			textbuf_add(b, "// ");
		textbuf_add_all(b, "#include \"", m->includes[i].name, "\"\n");
		if (inline_includes)
			put_inlined(b, m, &m->includes[i], 1);
	}
	textbuf_add_all(b, "background { color rgb ", m->background, " }\n");
}

static void put_view(textbuf *b, const ortho_camera *v)
{
	textbuf_add_all(b, "camera { orthographic location ", v->location, " sky ",
			v->sky);
	/* at least `across` wide and `upward` high, at the image's aspect */
	textbuf_add_all(b, " right x*max(", v->across, ", ", v->upward,
			"*image_width/image_height) up y*max(", v->upward, ", ",
			v->across, "*image_height/image_width) look_at ", v->look_at,
			" }\nlight_source { ", v->location,
			" color rgb <0.6, 0.6, 0.6> }\n");
}

/* choreo(5) "A light": a spotlight's words, then an area light's, before the brace. */
static void put_light(textbuf *b, const light *l, const light_pose *lp)
{
	textbuf_add_all(b, "light_source { ", lp->location, " color rgb ", lp->color);
	if (l->spot)
		textbuf_add_all(b, " spotlight radius ", lp->radius, " falloff ",
				lp->falloff, " tightness ", lp->tightness, " point_at ",
				lp->point_at);
	if (l->area)
		textbuf_add_all(b, " area_light <", lp->width, ", 0, 0>, <0, 0, ",
				lp->height, ">, ", (long)l->samples[0], ", ",
				(long)l->samples[1], " adaptive 1 jitter");
	textbuf_add(b, " }\n");
}

static void put_camera_and_lights(textbuf *b, const pose *p, const check_style *style)
{
	const camera_pose *c = &p->camera;
	if (style && style->view)
		put_view(b, style->view);
	else
		textbuf_add_all(b, "camera { perspective location ", c->location, " sky ",
				c->sky, " right x*image_width/image_height angle ",
				c->angle, " look_at ", c->look_at, " }\n");
	for (size_t i = 0; i < p->model->light_count; i++)
		put_light(b, &p->model->lights[i], &p->lights[i]);
}

/* Flat colours for stick figures, one per figure part of a character. */
static const vec3 stick_colors[] = {
	{0.9, 0.2, 0.15}, {0.15, 0.45, 0.9}, {0.1, 0.7, 0.25}, {0.95, 0.65, 0.1},
	{0.6, 0.25, 0.8}, {0.1, 0.7, 0.75},  {0.85, 0.3, 0.6}, {0.45, 0.45, 0.45},
};

vec3 povtext_stick_color(int figure_ordinal)
{
	assert(figure_ordinal >= 0); /* a negative ordinal's % is negative */
	return stick_colors[figure_ordinal %
			    (int)(sizeof(stick_colors) / sizeof(*stick_colors))];
}

static void put_stick(textbuf *b, const affine *s, int part, double radius)
{
	vec3 pivot = vec3_make(s->m[3][0], s->m[3][1], s->m[3][2]);
	vec3 end = affine_apply(*s, vec3_make(0, 1, 0));
	const char *flat = " finish { ambient 1 diffuse 0 } }\n";
	vec3 color = povtext_stick_color(part);
	textbuf_add_all(b, "cylinder { ", pivot, ", ", end, ", ", radius,
			" pigment { color rgb ", color, " }", flat);
	textbuf_add_all(b, "sphere { ", pivot, ", ", radius * 2, " pigment { color rgb ",
			color, " }", flat);
}

/* Per drawn bone, where its unchanging text sits in `fixed`. */
typedef struct {
	size_t prefix, prefix_length; /* "// bone PATH\nobject { SHAPE matrix <" */
	size_t suffix, suffix_length; /* "> TEXTURE }\n" */
	size_t path, path_length;     /* "CHARACTER/FIGURE/BONE" */
	int figure;		      /* its figure's ordinal: a stick's colour */
} bone_text;

struct povtext {
	const model *model;
	check_style style;
	bool checking, inline_includes;
	textbuf fixed;
	bone_text *bones; /* model->drawn_count */
	bone_text *props; /* model->prop_count; `path` is "prop/NAME" */
	unwritable bad;	  /* after a frame refused for its numbers */
	char bad_what[256], bad_why[128];
};

static void prepare_bone(povtext *w, const character *ch, const character_bone *cb,
			 int instance, bone_text *t)
{
	textbuf *f = &w->fixed;
	t->figure = ch->parts[cb->part].figure->ordinal;
	t->prefix = f->length;
	textbuf_add(f, "// bone ");
	t->path = f->length;
	put_bone_path(f, ch, cb, instance);
	t->path_length = f->length - t->path;
	textbuf_add_char(f, '\n');
	if (!w->style.stick)
		textbuf_add_all(f, "object { ", cb->bone->look.shape, " matrix <");
	t->prefix_length = f->length - t->prefix;
	t->suffix = f->length;
	if (!w->style.stick) {
		textbuf_add_char(f, '>');
		put_texture(f, &cb->bone->look, w->checking);
		textbuf_add(f, " }\n");
	}
	t->suffix_length = f->length - t->suffix;
}

/* choreo(5) "A prop": "// prop NAME" and "object { SHAPE matrix <", then "> TEXTURE }";
 * the path --poses prints, "prop/NAME", after them. */
static void prepare_prop(povtext *w, const prop *pr, bone_text *t)
{
	textbuf *f = &w->fixed;
	t->figure = 0;
	t->prefix = f->length;
	textbuf_add_all(f, "// prop ", pr->name, "\n");
	if (!w->style.stick)
		textbuf_add_all(f, "object { ", pr->look.shape, " matrix <");
	t->prefix_length = f->length - t->prefix;
	t->suffix = f->length;
	if (!w->style.stick) {
		textbuf_add_char(f, '>');
		put_texture(f, &pr->look, w->checking);
		textbuf_add(f, " }\n");
	}
	t->suffix_length = f->length - t->suffix;
	t->path = f->length;
	textbuf_add_all(f, "prop/", pr->name);
	t->path_length = f->length - t->path;
}

povtext *povtext_new(const model *m, const check_style *style)
{
	povtext *w = xmalloc(sizeof(*w));
	if (!w)
		return NULL;
	memset(w, 0, sizeof(*w));
	w->model = m;
	w->checking = style != NULL;
	if (style)
		w->style = *style;
	w->bones = xmalloc(sizeof(*w->bones) * (m->drawn_count + 1));
	bool ok = w->bones != NULL;
	size_t drawn = 0;
	for (size_t c = 0; ok && c < m->character_count; c++) {
		const character *ch = &m->characters[c];
		int *instance = figure_instances(ch);
		ok = instance != NULL;
		for (size_t i = 0; ok && i < ch->bone_count; i++)
			if (ch->bones[i].drawn)
				prepare_bone(w, ch, &ch->bones[i], instance[i],
					     &w->bones[drawn++]);
		free(instance);
	}
	w->props = ok ? xmalloc(sizeof(*w->props) * (m->prop_count + 1)) : NULL;
	ok = ok && w->props;
	for (size_t i = 0; ok && i < m->prop_count; i++)
		prepare_prop(w, &m->props[i], &w->props[i]);
	if (!ok || !textbuf_ok(&w->fixed)) {
		povtext_free(w);
		return NULL;
	}
	return w;
}

void povtext_inline_includes(povtext *w)
{
	w->inline_includes = true;
}

void povtext_free(povtext *w)
{
	if (!w)
		return;
	textbuf_free(&w->fixed);
	free(w->bones);
	free(w->props);
	free(w);
}

static void put_fixed(textbuf *b, const povtext *w, size_t at, size_t length)
{
	textbuf_add_bytes(b, w->fixed.data + at, length);
}

/* A number the scene text can hold: finite and at most MAX_MAGNITUDE in size. */
static bool writable(double v)
{
	return fabs(v) <= MAX_MAGNITUDE;
}

static bool writable_vector(vec3 v)
{
	return writable(v.x) && writable(v.y) && writable(v.z);
}

/* The first number of v that the scene text cannot hold; 0 when none. */
static double first_unwritable(const double *v, size_t n)
{
	for (size_t i = 0; i < n; i++)
		if (!writable(v[i]))
			return v[i];
	return 0;
}

/* Records what could not be written: "KIND 'NAME'", or KIND alone. */
static bool refuse(povtext *w, double value, const char *kind, const char *name,
		   size_t name_length)
{
	w->bad.value = value;
	w->bad.what = w->bad_what;
	w->bad.why = w->bad_why;
	snprintf(w->bad_why, sizeof(w->bad_why),
		 "reaches %g, past the " LIMIT_TEXT(
			 MAX_MAGNITUDE) " that scene text can hold",
		 value);
	if (name)
		snprintf(w->bad_what, sizeof(w->bad_what), "%s '%.*s'", kind,
			 (int)name_length, name);
	else
		snprintf(w->bad_what, sizeof(w->bad_what), "%s", kind);
	return false;
}

/* The bones' numbers, and (with everything) the camera's and lights'. */
static bool check_numbers(povtext *w, const pose *p, bool everything)
{
	const model *m = w->model;
	for (size_t i = 0; i < m->drawn_count; i++) {
		const affine *a = &p->shapes[i];
		/* a stick is drawn to its end: the pivot plus the bone's vector */
		vec3 end = w->style.stick ? affine_apply(*a, vec3_make(0, 1, 0))
					  : vec3_make(0, 0, 0);
		if (!affine_within(a, MAX_MAGNITUDE) || !writable_vector(end)) {
			const bone_text *t = &w->bones[i];
			double v = affine_first_beyond(a, MAX_MAGNITUDE);
			return refuse(w, v != 0 ? v : first_unwritable(&end.x, 3), "bone",
				      w->fixed.data + t->path, t->path_length);
		}
	}
	for (size_t i = 0; i < m->prop_count; i++) {
		const affine *a = &p->props[i];
		if (!affine_within(a, MAX_MAGNITUDE))
			return refuse(w, affine_first_beyond(a, MAX_MAGNITUDE), "prop",
				      m->props[i].name, strlen(m->props[i].name));
	}
	if (!everything)
		return true;
	const camera_pose *c = &p->camera;
	const ortho_camera *v = w->checking ? w->style.view : NULL;
	double cam[] = {c->location.x, c->location.y, c->location.z, c->look_at.x,
			c->look_at.y,  c->look_at.z,  c->sky.x,	     c->sky.y,
			c->sky.z,      c->angle};
	double view[] = {v ? v->location.x : 0, v ? v->location.y : 0,
			 v ? v->location.z : 0, v ? v->look_at.x : 0,
			 v ? v->look_at.y : 0,	v ? v->look_at.z : 0,
			 v ? v->across : 0,	v ? v->upward : 0};
	if (!v && first_unwritable(cam, 10) != 0)
		return refuse(w, first_unwritable(cam, 10), "the camera", NULL, 0);
	const char *degenerate = v ? NULL
				   : camera_degeneracy(c->location, c->look_at, c->sky);
	if (degenerate) {
		refuse(w, 0, "the camera", NULL, 0);
		snprintf(w->bad_why, sizeof(w->bad_why), "cannot aim: %s", degenerate);
		return false;
	}
	if (v && first_unwritable(view, 8) != 0)
		return refuse(w, first_unwritable(view, 8), "the view camera", NULL, 0);
	for (size_t i = 0; i < m->light_count; i++) {
		if (!writable_vector(p->lights[i].location) ||
		    !writable_vector(p->lights[i].color)) {
			const vec3 *l = &p->lights[i].location,
				   *col = &p->lights[i].color;
			double all[] = {l->x, l->y, l->z, col->x, col->y, col->z};
			char number[32];
			const char *name = m->lights[i].name;
			if (!name) {
				snprintf(number, sizeof(number), "%zu", i + 1);
				name = number;
			}
			return refuse(w, first_unwritable(all, 6), "light", name,
				      strlen(name));
		}
	}
	return true;
}

const unwritable *povtext_unwritable(const povtext *w)
{
	return w->bad.what ? &w->bad : NULL;
}

/* A stick rendering's prop: a small box of flat colour at its origin. */
/* A stick rendering's prop: a small box of flat colour at its origin, six
 * stick radii across. */
static void put_stick_prop(textbuf *b, const affine *a, double radius)
{
	vec3 at = vec3_make(a->m[3][0], a->m[3][1], a->m[3][2]);
	vec3 half = vec3_make(3 * radius, 3 * radius, 3 * radius);
	textbuf_add_all(b, "box { ", vec3_sub(at, half), ", ", vec3_add(at, half),
			" pigment { color rgb <0.95, 0.95, 0.95> } finish { ambient 1 "
			"diffuse 0 } }\n");
}

/* choreo(5) "A prop": the props after the characters, in file order. */
static void put_props(textbuf *b, const povtext *w, const pose *p)
{
	for (size_t i = 0; i < w->model->prop_count; i++) {
		const bone_text *t = &w->props[i];
		put_fixed(b, w, t->prefix, t->prefix_length);
		if (w->style.stick)
			put_stick_prop(b, &p->props[i], w->style.stick_radius);
		else
			put_matrix(b, &p->props[i], ", ");
		put_fixed(b, w, t->suffix, t->suffix_length);
	}
}

static bool scene_text(povtext *w, textbuf *b, const pose *p, const stamp *at)
{
	const check_style *style = w->checking ? &w->style : NULL;
	textbuf_clear(b);
	w->bad.what = NULL;
	if (!check_numbers(w, p, true))
		return false;
	put_header(b, p, at, style, w->inline_includes);
	put_camera_and_lights(b, p, style);
	for (size_t i = 0; i < w->model->drawn_count; i++) {
		const bone_text *t = &w->bones[i];
		put_fixed(b, w, t->prefix, t->prefix_length);
		if (w->style.stick)
			put_stick(b, &p->shapes[i], t->figure, w->style.stick_radius);
		else
			put_matrix(b, &p->shapes[i], ", ");
		put_fixed(b, w, t->suffix, t->suffix_length);
	}
	put_props(b, w, p);
	return textbuf_ok(b);
}

bool povtext_frame(povtext *w, textbuf *b, const pose *p, long frame)
{
	stamp at = {frame, -1, (double)frame};
	return scene_text(w, b, p, &at);
}

bool povtext_sample(povtext *w, textbuf *b, const pose *p, long frame, int sample,
		    double time)
{
	stamp at = {frame, sample, time};
	return scene_text(w, b, p, &at);
}

/* One --poses line: `FRAME PATH` and the 12 numbers of the matrix. */
static void put_pose_line(textbuf *b, const povtext *w, const bone_text *t,
			  const affine *matrix, long frame)
{
	textbuf_add_all(b, frame, " ");
	put_fixed(b, w, t->path, t->path_length);
	textbuf_add_char(b, ' ');
	put_matrix(b, matrix, " ");
	textbuf_add_char(b, '\n');
}

bool povtext_poses(povtext *w, textbuf *b, const pose *p, long frame)
{
	textbuf_clear(b);
	w->bad.what = NULL;
	if (!check_numbers(w, p, false))
		return false;
	for (size_t i = 0; i < w->model->drawn_count; i++)
		put_pose_line(b, w, &w->bones[i], &p->shapes[i], frame);
	for (size_t i = 0; i < w->model->prop_count; i++)
		put_pose_line(b, w, &w->props[i], &p->props[i], frame);
	return textbuf_ok(b);
}
