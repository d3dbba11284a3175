#include "write.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

size_t import_number(char *out, double v)
{
	if (v == 0 || !isfinite(v)) {
		out[0] = '0';
		out[1] = '\0';
		return 1;
	}
	int n = 0;
	for (int digits = 6; digits <= 30; digits++) {
		n = snprintf(out, IMPORT_NUMBER_MAX, "%.*f", digits, v);
		if (strtod(out, NULL) == v)
			break;
	}
	if (strchr(out, '.')) {
		while (out[n - 1] == '0')
			out[--n] = '\0';
		if (out[n - 1] == '.')
			out[--n] = '\0';
	}
	if (strcmp(out, "-0") == 0)
		return (size_t)snprintf(out, IMPORT_NUMBER_MAX, "0");
	return (size_t)n;
}

/* ---- a thin layer over libyaml's emitter ----------------------------------- */

typedef struct {
	yaml_emitter_t emitter;
	bool ok, initialized;
} ywriter;

/* libyaml's output handler: its bytes onto the textbuf; 0 (failure to
 * libyaml) once memory has run out. */
static int append(void *data, unsigned char *bytes, size_t size)
{
	textbuf *b = data;
	textbuf_add_bytes(b, (const char *)bytes, size);
	return textbuf_ok(b);
}

static void emit(ywriter *w, yaml_event_t *event, int made)
{
	if (!made || !w->ok || !yaml_emitter_emit(&w->emitter, event))
		w->ok = false;
}

/* An event made from nothing but itself: a collection's end, the stream's. */
static void emit_bare(ywriter *w, int (*make)(yaml_event_t *))
{
	yaml_event_t e;
	emit(w, &e, make(&e));
}

/* Starts a document into out; on failure every later call does nothing and
 * ywriter_end() returns false. */
static void ywriter_start(ywriter *w, textbuf *out)
{
	w->ok = w->initialized = yaml_emitter_initialize(&w->emitter) != 0;
	if (!w->ok)
		return;
	yaml_emitter_set_output(&w->emitter, append, out);
	yaml_emitter_set_width(&w->emitter, -1);
	yaml_emitter_set_indent(&w->emitter, 2);
	yaml_emitter_set_unicode(&w->emitter, 1);
	yaml_event_t e;
	emit(w, &e, yaml_stream_start_event_initialize(&e, YAML_UTF8_ENCODING));
	emit(w, &e, yaml_document_start_event_initialize(&e, NULL, NULL, NULL, 1));
}

static bool ywriter_end(ywriter *w)
{
	yaml_event_t e;
	emit(w, &e, yaml_document_end_event_initialize(&e, 1));
	emit_bare(w, yaml_stream_end_event_initialize);
	if (w->ok && !yaml_emitter_flush(&w->emitter))
		w->ok = false;
	if (w->initialized)
		yaml_emitter_delete(&w->emitter);
	return w->ok;
}

/* Opens a mapping or a sequence, in block or flow style. */
static void open_collection(ywriter *w, bool mapping, bool flow)
{
	yaml_event_t e;
	int made = mapping ? yaml_mapping_start_event_initialize(
				     &e, NULL, NULL, 1,
				     flow ? YAML_FLOW_MAPPING_STYLE
					  : YAML_BLOCK_MAPPING_STYLE)
			   : yaml_sequence_start_event_initialize(
				     &e, NULL, NULL, 1,
				     flow ? YAML_FLOW_SEQUENCE_STYLE
					  : YAML_BLOCK_SEQUENCE_STYLE);
	emit(w, &e, made);
}

static void map_start(ywriter *w, bool flow)
{
	open_collection(w, true, flow);
}

static void map_end(ywriter *w)
{
	emit_bare(w, yaml_mapping_end_event_initialize);
}

static void seq_start(ywriter *w, bool flow)
{
	open_collection(w, false, flow);
}

static void seq_end(ywriter *w)
{
	emit_bare(w, yaml_sequence_end_event_initialize);
}

/* The value that YAML reads as nothing: a leaf of the class's tree. */
static void null_value(ywriter *w)
{
	yaml_event_t e;
	emit(w, &e,
	     yaml_scalar_event_initialize(&e, NULL, NULL, (yaml_char_t *)"", 0, 1, 1,
					  YAML_PLAIN_SCALAR_STYLE));
}

/* A plain scalar; words that YAML reads as nothing are quoted. */
static void scalar(ywriter *w, const char *text)
{
	bool null_word = !*text || strcmp(text, "~") == 0 || strcmp(text, "null") == 0 ||
			 strcmp(text, "Null") == 0 || strcmp(text, "NULL") == 0;
	yaml_event_t e;
	emit(w, &e,
	     yaml_scalar_event_initialize(&e, NULL, NULL, (yaml_char_t *)text,
					  (int)strlen(text), 1, 1,
					  null_word ? YAML_SINGLE_QUOTED_SCALAR_STYLE
						    : YAML_PLAIN_SCALAR_STYLE));
}

static void number(ywriter *w, double v)
{
	char text[IMPORT_NUMBER_MAX];
	import_number(text, v);
	scalar(w, text);
}

static void vector(ywriter *w, vec3 v)
{
	seq_start(w, true);
	number(w, v.x);
	number(w, v.y);
	number(w, v.z);
	seq_end(w);
}

static void key_name(ywriter *w, const char *key, const char *value)
{
	scalar(w, key);
	scalar(w, value);
}

static void key_number(ywriter *w, const char *key, double v)
{
	scalar(w, key);
	number(w, v);
}

static void key_vector(ywriter *w, const char *key, vec3 v)
{
	scalar(w, key);
	vector(w, v);
}

/* ---- the class and the figure: the bone tree ---------------------------------- */

static bool has_children(const import_plan *p, int at)
{
	for (int i = at + 1; i < p->bone_count; i++)
		if (p->bones[i].parent == at)
			return true;
	return false;
}

static void class_roles(ywriter *w, const import_plan *p, int at)
{
	scalar(w, p->bones[at].name);
	if (!has_children(p, at)) {
		null_value(w);
		return;
	}
	map_start(w, false);
	for (int i = at + 1; i < p->bone_count; i++)
		if (p->bones[i].parent == at)
			class_roles(w, p, i);
	map_end(w);
}

static bool write_class(const import_plan *p, const import_settings *s, textbuf *out)
{
	ywriter w;
	ywriter_start(&w, out);
	map_start(&w, false);
	key_name(&w, "class", s->klass);
	scalar(&w, "bones");
	map_start(&w, false);
	class_roles(&w, p, 0);
	map_end(&w);
	map_end(&w);
	return ywriter_end(&w);
}

/* A bone's radius: 3% of the rest pose's diagonal. */
static double bone_radius(const import_plan *p)
{
	double diagonal = vec3_length(vec3_sub(p->rest_hi, p->rest_lo));
	double r = round(diagonal * 0.03 * 1e6) / 1e6;
	return r < 1e-6 ? 0.05 : r;
}

static void figure_bone(ywriter *w, const import_plan *p, int at, double radius)
{
	const import_bone *b = &p->bones[at];
	map_start(w, false);
	key_name(w, "name", b->name);
	key_vector(w, "position", b->position);
	key_vector(w, "extent", b->extent);
	key_number(w, "radius", radius);
	key_vector(w, "color",
		   b->node >= 0 ? vec3_make(0.85, 0.6, 0.4) : vec3_make(0.75, 0.75, 0.7));
	if (has_children(p, at)) {
		scalar(w, "children");
		seq_start(w, false);
		for (int i = at + 1; i < p->bone_count; i++)
			if (p->bones[i].parent == at)
				figure_bone(w, p, i, radius);
		seq_end(w);
	}
	map_end(w);
}

/* A library file of the take's class that names itself `kind: NAME`: its
 * top mapping opened, those two keys in it. */
static void start_of_class(ywriter *w, textbuf *out, const char *kind,
			   const import_settings *s)
{
	ywriter_start(w, out);
	map_start(w, false);
	key_name(w, kind, s->name);
	key_name(w, "class", s->klass);
}

static bool write_figure(const import_plan *p, const import_settings *s, textbuf *out)
{
	ywriter w;
	start_of_class(&w, out, "figure", s);
	scalar(&w, "patriarch");
	figure_bone(&w, p, 0, bone_radius(p));
	map_end(&w);
	return ywriter_end(&w);
}

/* ---- the action: one SubAction per captured frame ------------------------------- */

static void triple(ywriter *w, const import_plan *p, const import_triple *t, long f)
{
	static const char *const slots[] = {"roll", "tilt", "swivel"};
	for (int s = 0; s < 3; s++)
		if (t->column[s] >= 0)
			key_number(w, slots[s], import_value(p, f, t->column[s]));
}

static void write_subaction(ywriter *w, const import_plan *p, const import_settings *s,
			    const import_bone *b, long f)
{
	map_start(w, true);
	if (b->triple_count == 1) {
		triple(w, p, &b->triples[0], f);
	} else if (b->triple_count > 1) {
		scalar(w, "rotations");
		seq_start(w, true);
		for (int t = 0; t < b->triple_count; t++) {
			map_start(w, true);
			triple(w, p, &b->triples[t], f);
			map_end(w);
		}
		seq_end(w);
	}
	const int *tc = b->translate_column;
	if (tc[0] >= 0 || tc[1] >= 0 || tc[2] >= 0) {
		bool root_in_place = s->in_place && b->parent < 0;
		double t[3];
		for (int axis = 0; axis < 3; axis++)
			t[axis] = tc[axis] < 0 || (root_in_place && axis != 1)
					  ? 0
					  : import_value(p, f, tc[axis]);
		key_vector(w, "translate", vec3_make(t[0], t[1], t[2]));
	}
	if (f > 0)
		key_number(w, "frames", 1);
	map_end(w);
}

static bool write_action(const import_plan *p, const import_settings *s, textbuf *out)
{
	ywriter w;
	start_of_class(&w, out, "action", s);
	key_name(&w, "interpolate", "slerp");
	scalar(&w, "bones");
	map_start(&w, false);
	for (int i = 0; i < p->bone_count && w.ok; i++) {
		const import_bone *b = &p->bones[i];
		const int *tc = b->translate_column;
		if (b->triple_count == 0 && tc[0] < 0 && tc[1] < 0 && tc[2] < 0)
			continue;
		scalar(&w, b->name);
		seq_start(&w, false);
		for (long f = 0; f < p->take->frame_count && w.ok; f++)
			write_subaction(&w, p, s, b, f);
		seq_end(&w);
	}
	map_end(&w);
	map_end(&w);
	return ywriter_end(&w);
}

/* ---- the choreography ---------------------------------------------------------- */

enum { IMAGE_WIDTH = 640, IMAGE_HEIGHT = 480 };
static const double camera_angle = 45; /* horizontal, degrees */

static double rounded(double v)
{
	return round(v * 1000) / 1000;
}

/* From the front (-z, where figures that face -z look) and a little to the
 * left and above, far enough that every corner of the box is inside the
 * picture with a tenth to spare, and at least a unit away (a take of one
 * point, whose box has no size, is still seen from somewhere else). */
static void frame_box(vec3 lo, vec3 hi, vec3 *location, vec3 *look_at)
{
	vec3 center = vec3_scale(vec3_add(lo, hi), 0.5);
	vec3 half = vec3_scale(vec3_sub(hi, lo), 0.5);
	vec3 forward = vec3_scale(vec3_make(0.45, -0.25, 1),
				  1 / vec3_length(vec3_make(0.45, -0.25, 1)));
	vec3 right = vec3_cross(vec3_make(0, 1, 0), forward);
	right = vec3_scale(right, 1 / vec3_length(right));
	vec3 up = vec3_cross(forward, right);
	double tan_h = 0.9 * tan(camera_angle / 2 * (3.14159265358979323846 / 180));
	double tan_v = tan_h * IMAGE_HEIGHT / IMAGE_WIDTH;
	double distance = 1;
	for (int corner = 0; corner < 8; corner++) {
		vec3 q = vec3_make(corner & 1 ? half.x : -half.x,
				   corner & 2 ? half.y : -half.y,
				   corner & 4 ? half.z : -half.z);
		double depth = vec3_dot(forward, q);
		double need_h = fabs(vec3_dot(right, q)) / tan_h - depth;
		double need_v = fabs(vec3_dot(up, q)) / tan_v - depth;
		distance = fmax(distance, fmax(need_h, need_v));
	}
	*look_at = vec3_make(rounded(center.x), rounded(center.y), rounded(center.z));
	vec3 at = vec3_sub(center, vec3_scale(forward, distance));
	*location = vec3_make(rounded(at.x), rounded(at.y), rounded(at.z));
}

static void write_light(ywriter *w, const char *name, vec3 at, vec3 color)
{
	map_start(w, true);
	key_name(w, "name", name);
	key_vector(w, "location", at);
	key_vector(w, "color", color);
	map_end(w);
}

static void write_character(ywriter *w, const import_plan *p, const import_settings *s)
{
	map_start(w, false);
	key_name(w, "name", s->name);
	key_name(w, "figure", s->name);
	scalar(w, "path");
	map_start(w, true);
	if (s->in_place) {
		scalar(w, "follow");
		seq_start(w, true);
		scalar(w, p->bones[s->contacts[0]].name);
		scalar(w, p->bones[s->contacts[1]].name);
		seq_end(w);
		const int *tc = p->bones[0].translate_column;
		key_vector(w, "at",
			   vec3_make(tc[0] < 0 ? 0 : import_value(p, 0, tc[0]), 0,
				     tc[2] < 0 ? 0 : import_value(p, 0, tc[2])));
	} else {
		key_vector(w, "at", vec3_make(0, 0, 0));
	}
	key_number(w, "heading", 0);
	map_end(w);
	scalar(w, "scripts");
	map_start(w, false);
	scalar(w, s->name);
	seq_start(w, true);
	seq_start(w, true);
	scalar(w, s->name);
	number(w, (double)s->entry_frames);
	seq_end(w);
	seq_end(w);
	map_end(w);
	map_end(w);
}

/* The camera and the two lights of the choreography, framing the take. */
typedef struct {
	vec3 location, look_at, sun, fill;
} import_stage;

static import_stage stage_of(const import_plan *p)
{
	import_stage st;
	frame_box(p->lo, p->hi, &st.location, &st.look_at);
	double reach = fmax(1, vec3_length(vec3_sub(p->hi, p->lo)) / 2.5);
	vec3 c = vec3_scale(vec3_add(p->lo, p->hi), 0.5);
	st.sun = vec3_make(rounded(c.x - 6 * reach), rounded(10 * reach),
			   rounded(c.z - 8 * reach));
	st.fill = vec3_make(rounded(c.x + 7 * reach), rounded(4 * reach),
			    rounded(c.z - 6 * reach));
	return st;
}

static bool within(vec3 v, double limit)
{
	return fabs(v.x) <= limit && fabs(v.y) <= limit && fabs(v.z) <= limit;
}

bool import_stage_in_range(const import_plan *p)
{
	import_stage st = stage_of(p);
	return within(st.location, MAX_MAGNITUDE) && within(st.look_at, MAX_MAGNITUDE) &&
	       within(st.sun, MAX_MAGNITUDE) && within(st.fill, MAX_MAGNITUDE);
}

static bool write_choreography(const import_plan *p, const import_settings *s,
			       textbuf *out)
{
	ywriter w;
	ywriter_start(&w, out);
	import_stage st = stage_of(p);
	map_start(&w, false);
	key_name(&w, "choreography", s->name);
	scalar(&w, "library");
	seq_start(&w, true);
	scalar(&w, ".");
	seq_end(&w);
	key_number(&w, "fps", s->fps);
	key_number(&w, "frames", (double)(s->entry_frames + 1));
	scalar(&w, "image");
	map_start(&w, true);
	key_number(&w, "width", IMAGE_WIDTH);
	key_number(&w, "height", IMAGE_HEIGHT);
	map_end(&w);
	key_vector(&w, "background", vec3_make(0.62, 0.75, 0.9));
	scalar(&w, "include");
	seq_start(&w, true);
	scalar(&w, "choreo_stage.inc");
	seq_end(&w);
	scalar(&w, "camera");
	map_start(&w, true);
	key_vector(&w, "location", st.location);
	key_vector(&w, "look_at", st.look_at);
	key_number(&w, "angle", camera_angle);
	map_end(&w);
	scalar(&w, "lights");
	seq_start(&w, false);
	write_light(&w, "sun", st.sun, vec3_make(1, 0.96, 0.88));
	write_light(&w, "fill", st.fill, vec3_make(0.32, 0.36, 0.44));
	seq_end(&w);
	scalar(&w, "characters");
	seq_start(&w, false);
	write_character(&w, p, s);
	seq_end(&w);
	map_end(&w);
	return ywriter_end(&w);
}

bool import_texts_make(const import_plan *p, const import_settings *s, import_texts *out)
{
	return write_class(p, s, &out->klass) && write_figure(p, s, &out->figure) &&
	       write_action(p, s, &out->action) &&
	       write_choreography(p, s, &out->choreography);
}

void import_texts_free(import_texts *t)
{
	textbuf_free(&t->klass);
	textbuf_free(&t->figure);
	textbuf_free(&t->action);
	textbuf_free(&t->choreography);
}
