/* Choreography files (choreo(5) "CHOREOGRAPHY FILES"): scene settings, camera, lights,
 * characters. */
#include "choreo.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "../base/strmap.h"
#include "character.h"
#include "includes.h"
#include "loader.h"
#include "pins.h"
#include "props.h"
#include "reach.h"
#include "tracking.h"
#include "tracks.h"

static const char *const top_keys[] = {
	"choreography", "library", "fps",    "frames", "image",
	"background",	"include", "camera", "lights", "characters",
	"motion_blur",	"props",   NULL};

/* The folder part of a path ("." for a bare file name), in the arena. */
static char *folder_of(arena *a, const char *path)
{
	const char *slash = strrchr(path, '/');
	if (!slash)
		return arena_strdup(a, ".");
	return arena_strndup(a, path, slash == path ? 1 : (size_t)(slash - path));
}

/* The file's base name without a .yaml or .yml suffix. */
static char *base_name(arena *a, const char *path)
{
	const char *slash = strrchr(path, '/');
	const char *base = slash ? slash + 1 : path;
	size_t n = strlen(base);
	if (n > 5 && strcmp(base + n - 5, ".yaml") == 0)
		n -= 5;
	else if (n > 4 && strcmp(base + n - 4, ".yml") == 0)
		n -= 4;
	return arena_strndup(a, base, n);
}

static bool add_library_folders(loader *l, const ynode *list, const char *beside)
{
	if (!yread_sequence(list, "library", l->d))
		return false;
	for (size_t i = 0; i < list->count; i++) {
		const char *folder;
		if (!yread_string(list->items[i], "a library folder", &folder, l->d))
			return false;
		const char *path = folder;
		if (folder[0] != '/' && strcmp(beside, ".") != 0 &&
		    !(path = path_join(l->scratch, beside, folder)))
			return loader_out_of_memory(l);
		struct stat st;
		if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) {
			diag_error(l->d, ynode_pos(list->items[i]),
				   "library folder '%s' does not exist%s", folder,
				   folder[0] == '/' ? "" : " beside the choreography");
			return false;
		}
		if (!library_add_folder(l->lib, path))
			return loader_out_of_memory(l);
	}
	return true;
}

/* motion_blur: {samples: N, shutter: S} (choreo(5) "motion_blur"); shutter defaults to
 * 0.5, film's half-open shutter. */
static bool read_motion_blur(loader *l, const ynode *n, model *m)
{
	static const char *const keys[] = {"samples", "shutter", NULL};
	if (!ymap_check(n, "motion_blur", keys, l->d))
		return false;
	const ynode *samples = ymap_require(n, "samples", "motion_blur", l->d);
	const ynode *shutter = ymap_get(n, "shutter");
	long count;
	if (!samples || !yread_count(samples, "samples", 64, &count, l->d))
		return false;
	if (count < 2) {
		diag_error(l->d, ynode_pos(samples),
			   "motion blur needs at least 2 samples, not %ld", count);
		return false;
	}
	m->blur_samples = (int)count;
	m->blur_shutter = 0.5;
	if (shutter && !yread_number_in(shutter, "shutter", 0, 1, &m->blur_shutter, l->d))
		return false;
	if (m->blur_shutter == 0) {
		diag_error(l->d, ynode_pos(shutter),
			   "the shutter must be open: more than 0, at most 1");
		return false;
	}
	return true;
}

static bool read_settings(loader *l, const ynode *root, model *m)
{
	static const char *const image_keys[] = {"width", "height", NULL};
	const ynode *fps = ymap_get(root, "fps");
	const ynode *image = ymap_get(root, "image");
	const ynode *background = ymap_get(root, "background");
	m->fps = 24;
	m->width = 640;
	m->height = 480;
	if (fps && !yread_number_in(fps, "fps", 0.001, 10000, &m->fps, l->d))
		return false;
	if (image) {
		long w = m->width, h = m->height;
		const ynode *wn, *hn;
		if (!ymap_check(image, "image", image_keys, l->d))
			return false;
		if ((wn = ymap_get(image, "width")) &&
		    !yread_count(wn, "width", MAX_IMAGE_SIZE, &w, l->d))
			return false;
		if ((hn = ymap_get(image, "height")) &&
		    !yread_count(hn, "height", MAX_IMAGE_SIZE, &h, l->d))
			return false;
		if (w < 1 || h < 1) {
			diag_error(l->d, ynode_pos(w < 1 ? wn : hn),
				   "image size must be at least 1");
			return false;
		}
		m->width = (int)w;
		m->height = (int)h;
	}
	if (background) {
		if (!yread_vec3_in(background, "background", 0, 1, &m->background, l->d))
			return false;
	}
	const ynode *blur = ymap_get(root, "motion_blur");
	return !blur || read_motion_blur(l, blur, m);
}

static bool read_includes(loader *l, const ynode *root, const char *beside,
			  const char *shapes_folder, model *m)
{
	const ynode *list = ymap_get(root, "include");
	size_t extra = list ? list->count : 0;
	if (list && !yread_sequence(list, "include", l->d))
		return false;
	include_request *wanted = arena_array(l->scratch, extra + 1, sizeof(*wanted));
	include_file *files = arena_array(l->out, extra + 1, sizeof(*files));
	if (!wanted || !files)
		return loader_out_of_memory(l);
	wanted[0].name = "choreo_shapes.inc";
	wanted[0].ref = list ? list : root;
	for (size_t i = 0; i < extra; i++) {
		wanted[i + 1].ref = list->items[i];
		if (!yread_string(list->items[i], "an include file", &wanted[i + 1].name,
				  l->d))
			return false;
	}
	if (!load_includes(l, wanted, extra + 1, beside, shapes_folder, files))
		return false;
	m->includes = files;
	m->include_count = extra + 1;
	return true;
}

/* The first angle or focal_length written after the other one. */
static const ynode *second_lens(const ynode *camera_node)
{
	const ynode *keys = ymap_get(camera_node, "keys");
	const ynode *const *items = keys ? (const ynode *const *)keys->items
					 : &camera_node;
	size_t count = keys ? keys->count : 1;
	const char *first = NULL;
	for (size_t i = 0; i < count; i++) {
		for (size_t j = 0; j < items[i]->count; j++) {
			const char *key = ymap_key(items[i], j);
			if (strcmp(key, "angle") != 0 && strcmp(key, "focal_length") != 0)
				continue;
			if (first && strcmp(first, key) != 0)
				return ymap_key_node(items[i], j);
			first = key;
		}
	}
	return camera_node;
}

/* Where each camera key was written (or the static camera), for the checks
 * that evaluate the loaded model: a camera POV-Ray cannot aim (choreo(5) "The camera") is
 * refused at each key where location, look_at and sky are given exactly
 * (check/check.c); frames in between are checked as they are written. */
static bool keep_camera_places(loader *l, const ynode *n, camera *c)
{
	const ynode *keys = ymap_get(n, "keys");
	size_t count = keys ? keys->count : 1;
	key_place *places = arena_array(l->out, count, sizeof(*places));
	const char *file = arena_strdup(l->out, ynode_pos(n).file);
	if (!places || !file)
		return loader_out_of_memory(l);
	for (size_t i = 0; i < count; i++) {
		const ynode *at = keys ? keys->items[i] : n;
		const ynode *f = keys ? ymap_get(at, "frame") : NULL;
		places[i].frame = 0;
		if (f && !yread_number(f, "frame", &places[i].frame, l->d))
			return false;
		places[i].at = ynode_pos(at);
		places[i].at.file = file;
	}
	c->places = places;
	c->place_count = count;
	return true;
}

static bool read_camera(loader *l, const ynode *n, camera *c)
{
	static const field_spec fields[] = {
		VECTOR_FIELD("location", true, 0, 0, 0, true),
		VECTOR_FIELD("look_at", true, 0, 0, 0, true),
		VECTOR_FIELD("sky", false, 0, 1, 0, false),
		{"angle", 1, false, {0, 0, 0}, 0.001, 179.9, false},
		{"focal_length", 1, false, {50, 0, 0}, 0.01, 1e6, false},
	};
	track tracks[5];
	bool given[5];
	if (!read_tracks(l, n, "the camera", fields, 5, NULL, tracks, given))
		return false;
	if (given[3] && given[4]) {
		diag_error(l->d, ynode_pos(second_lens(n)),
			   "the camera takes angle or focal_length in all its keys, "
			   "not both");
		return false;
	}
	c->location = tracks[0];
	c->look_at = tracks[1];
	c->sky = tracks[2];
	c->focal = !given[3];
	c->fov = given[3] ? tracks[3] : tracks[4];
	return keep_camera_places(l, n, c);
}

/* `name` (kept alive by the caller) seen for the first time in *seen, a set
 * made on first use: else "two KINDS are named 'NAME'" at `at`, or out of
 * memory, and false. */
static bool name_once(loader *l, strmap **seen, const char *name, const ynode *at,
		      const char *kinds)
{
	bool fresh;
	if (!*seen && !(*seen = strmap_new(l->scratch)))
		return loader_out_of_memory(l);
	void **slot = strmap_slot(*seen, name, &fresh);
	if (!slot)
		return loader_out_of_memory(l);
	*slot = (void *)name;
	if (!fresh)
		diag_error(l->d, ynode_pos(at), "two %s are named '%s'", kinds, name);
	return fresh;
}

/* The model's array for the items of the sequence `list` (`what` for its
 * message), one spare; NULL after a diagnostic. */
static void *list_array(loader *l, const ynode *list, const char *what, size_t size)
{
	if (!yread_sequence(list, what, l->d))
		return NULL;
	void *items = arena_array(l->out, list->count + 1, size);
	if (!items)
		loader_out_of_memory(l);
	return items;
}

/* A light's fields (choreo(5) "A light"), in the order read_light stores them. */
enum {
	L_LOCATION,
	L_COLOR,
	L_POINT_AT,
	L_RADIUS,
	L_FALLOFF,
	L_TIGHTNESS,
	L_AREA,
	L_FIELDS
};

/* The first key of a light that gives `field` (the light itself when static). */
static const ynode *first_giving(const ynode *n, const char *field)
{
	const ynode *keys = ymap_get(n, "keys");
	if (!keys)
		return ymap_get(n, field);
	for (size_t i = 0; i < keys->count; i++) {
		const ynode *v = ymap_get(keys->items[i], field);
		if (v)
			return v;
	}
	return NULL;
}

/* The value node of the k-th key of a light that gives `field`. */
static const ynode *key_value_node(const ynode *n, const char *field, size_t k)
{
	const ynode *keys = ymap_get(n, "keys");
	if (!keys)
		return ymap_get(n, field);
	for (size_t i = 0; i < keys->count; i++) {
		const ynode *v = ymap_get(keys->items[i], field);
		if (v && k-- == 0)
			return v;
	}
	return NULL;
}

/* falloff < 90 (choreo(5) "A light") at every key; radius <= falloff where both are
 * fixed is checked on the loaded model, from where each key of the two was
 * written (check/check.h). */
static bool check_falloff(loader *l, const ynode *n, const light *li)
{
	const track *f = &li->falloff;
	for (size_t k = 0; k < f->count; k++)
		if (f->keys[k].value.x >= 90) {
			diag_error(l->d, ynode_pos(key_value_node(n, "falloff", k)),
				   "falloff must be less than 90 degrees, not %g",
				   f->keys[k].value.x);
			return false;
		}
	return true;
}

/* Where each key of t's field was written: its value, or the light itself
 * for a field left to its default. */
static const diag_pos *field_places(loader *l, const ynode *n, const char *field,
				    const track *t)
{
	diag_pos *at = arena_array(l->out, t->count, sizeof(*at));
	const char *file = arena_strdup(l->out, ynode_pos(n).file);
	if (!at || !file) {
		loader_out_of_memory(l);
		return NULL;
	}
	for (size_t k = 0; k < t->count; k++) {
		const ynode *v = key_value_node(n, field, k);
		at[k] = ynode_pos(v ? v : n);
		at[k].file = file;
	}
	return at;
}

/* samples: [N, M], whole numbers 2..16, beside the keys (never keyed). */
static bool read_samples(loader *l, const ynode *n, int *out)
{
	if (n->kind != YNODE_SEQUENCE || n->count != 2) {
		diag_error(l->d, ynode_pos(n),
			   "samples must be a list of 2 whole numbers [N, M]");
		return false;
	}
	for (int i = 0; i < 2; i++) {
		long v;
		if (!yread_count(n->items[i], "samples", 16, &v, l->d))
			return false;
		if (v < 2) {
			diag_error(l->d, ynode_pos(n->items[i]),
				   "samples must be at least 2, not %ld", v);
			return false;
		}
		out[i] = (int)v;
	}
	return true;
}

/* The spotlight and area fields beside location and color: each needs what
 * makes it mean something (point_at, area). */
static bool read_light_kinds(loader *l, const ynode *n, const track *tracks,
			     const bool *given, light *li)
{
	static const char *const spot_only[] = {"radius", "falloff", "tightness"};
	li->spot = given[L_POINT_AT];
	li->area = given[L_AREA];
	for (int j = 0; j < 3 && !li->spot; j++)
		if (given[L_RADIUS + j]) {
			diag_error(l->d, ynode_pos(first_giving(n, spot_only[j])),
				   "'%s' is a spotlight's: the light needs 'point_at'",
				   spot_only[j]);
			return false;
		}
	li->point_at = tracks[L_POINT_AT];
	li->radius = tracks[L_RADIUS];
	li->falloff = tracks[L_FALLOFF];
	li->tightness = tracks[L_TIGHTNESS];
	li->area_size = tracks[L_AREA];
	li->samples[0] = li->samples[1] = 5;
	const ynode *samples = ymap_get(n, "samples");
	if (samples && !li->area) {
		diag_error(l->d, ynode_pos(samples),
			   "'samples' is an area light's: the light needs 'area'");
		return false;
	}
	if (samples && !read_samples(l, samples, li->samples))
		return false;
	if (!li->spot)
		return true;
	li->radius_at = field_places(l, n, "radius", &li->radius);
	li->falloff_at = field_places(l, n, "falloff", &li->falloff);
	li->location_at = field_places(l, n, "location", &li->location);
	li->point_at_at = field_places(l, n, "point_at", &li->point_at);
	return li->radius_at && li->falloff_at && li->location_at && li->point_at_at &&
	       check_falloff(l, n, li);
}

static bool read_lights(loader *l, const ynode *list, model *m)
{
	static const field_spec fields[L_FIELDS] = {
		[L_LOCATION] = VECTOR_FIELD("location", true, 0, 0, 0, false),
		[L_COLOR] = {"color", 3, false, {1, 1, 1}, 0, 1000, false},
		[L_POINT_AT] = VECTOR_FIELD("point_at", false, 0, 0, 0, false),
		[L_RADIUS] = {"radius", 1, false, {30, 0, 0}, 0, 90, false},
		[L_FALLOFF] = {"falloff", 1, false, {45, 0, 0}, 0, 90, false},
		[L_TIGHTNESS] = {"tightness", 1, false, {0, 0, 0}, 0, 100, false},
		[L_AREA] = {"area", 2, false, {1, 1, 0}, 1e-6, MAX_MAGNITUDE, false},
	};
	static const char *const other[] = {"name", "samples", NULL};
	light *lights = list_array(l, list, "lights", sizeof(*lights));
	strmap *names = NULL;
	if (!lights)
		return false;
	for (size_t i = 0; i < list->count; i++) {
		const ynode *n = list->items[i];
		track tracks[L_FIELDS];
		bool given[L_FIELDS];
		if (!read_tracks(l, n, "a light", fields, L_FIELDS, other, tracks, given))
			return false;
		const ynode *name = ymap_get(n, "name");
		if (name && !yread_name(name, "light name", &lights[i].name, l->d))
			return false;
		if (name && !(lights[i].name = arena_strdup(l->out, lights[i].name)))
			return loader_out_of_memory(l);
		if (name && !name_once(l, &names, lights[i].name, name, "lights"))
			return false;
		lights[i].location = tracks[L_LOCATION];
		lights[i].color = tracks[L_COLOR];
		if (!read_light_kinds(l, n, tracks, given, &lights[i]))
			return false;
	}
	m->lights = lights;
	m->light_count = list->count;
	return true;
}

/* choreo(5) "LIMITS": no number in the scene text past MAX_MAGNITUDE, at any frame. */
static bool check_reach(loader *l, const ynode *n, const character *c)
{
	reach r;
	if (!character_reach(c, &r))
		return loader_out_of_memory(l);
	if (r.bound <= MAX_MAGNITUDE)
		return true;
	char size[48];
	if (r.bound < 1e15)
		snprintf(size, sizeof(size), "%.0f", r.bound);
	else if (r.bound < REACH_HUGE)
		snprintf(size, sizeof(size), "%.3g", r.bound);
	else
		snprintf(size, sizeof(size), "more than %g", REACH_HUGE);
	const character_bone *cb = r.where;
	diag_error(l->d, ynode_pos(n),
		   "bone '%s/%s' of character '%s' can reach %s in the scene text, "
		   "past " LIMIT_TEXT(MAX_MAGNITUDE) ": scales multiply and translations "
						     "add up down its "
						     "bone chain and path",
		   c->parts[cb->part].figure->name, cb->bone->name, c->name, size);
	return false;
}

static bool read_characters(loader *l, const ynode *list, bool substitute, model *m)
{
	character *cs = list_array(l, list, "characters", sizeof(*cs));
	strmap *names = NULL;
	if (!cs)
		return false;
	for (size_t i = 0; i < list->count; i++) {
		if (!load_character(l, list->items[i], substitute, &cs[i]) ||
		    !check_reach(l, list->items[i], &cs[i]))
			return false;
		if (!name_once(l, &names, cs[i].name, ymap_get(list->items[i], "name"),
			       "characters"))
			return false;
		m->bone_count += cs[i].bone_count;
		m->drawn_count += cs[i].drawn_count;
		if (m->drawn_count > MAX_DRAWN_BONES) {
			diag_error(l->d, ynode_pos(list->items[i]),
				   "character '%s' brings the bones drawn in a frame to "
				   "%zu, more than %d",
				   cs[i].name, m->drawn_count, MAX_DRAWN_BONES);
			return false;
		}
	}
	m->characters = cs;
	m->character_count = list->count;
	return true;
}

static double max_d(double a, double b)
{
	return a > b ? a : b;
}

/* Default length: the longest script or layer end, or the last key frame + 1. */
static long natural_frames(const model *m)
{
	double last = track_last_frame(&m->camera.location);
	last = max_d(last, track_last_frame(&m->camera.look_at));
	last = max_d(last, track_last_frame(&m->camera.sky));
	last = max_d(last, track_last_frame(&m->camera.fov));
	for (size_t i = 0; i < m->light_count; i++) {
		const light *li = &m->lights[i];
		const track *t[] = {&li->location, &li->color,	 &li->point_at,
				    &li->radius,   &li->falloff, &li->tightness,
				    &li->area_size};
		for (size_t j = 0; j < sizeof(t) / sizeof(*t); j++)
			last = max_d(last, track_last_frame(t[j]));
	}
	for (size_t i = 0; i < m->prop_count; i++) {
		const prop *pr = &m->props[i];
		last = max_d(last, track_last_frame(&pr->at));
		last = max_d(last, track_last_frame(&pr->scale));
		last = max_d(last, track_last_frame(&pr->rotate[0]));
		if (pr->attach_count)
			last = max_d(last, pr->attach[pr->attach_count - 1].frame);
	}
	double frames = last + 1;
	for (size_t i = 0; i < m->character_count; i++) {
		const character *c = &m->characters[i];
		frames = max_d(frames, track_last_frame(&c->at) + 1);
		frames = max_d(frames, track_last_frame(&c->heading) + 1);
		for (size_t p = 0; p < c->part_count; p++)
			frames = max_d(frames, c->parts[p].script.total);
		for (size_t j = 0; j < c->layers.count; j++) {
			const layer *ly = &c->layers.items[j];
			frames = max_d(frames, ly->start + ly->script.total);
			frames = max_d(frames, track_last_frame(&ly->weight) + 1);
		}
		for (size_t p = 0; p < c->pin_count; p++) {
			frames = max_d(frames, track_last_frame(&c->pins[p].target) + 1);
			frames = max_d(frames, track_last_frame(&c->pins[p].pole) + 1);
			frames = max_d(frames, track_last_frame(&c->pins[p].weight) + 1);
		}
	}
	return (long)frames;
}

static bool read_frames(loader *l, const ynode *root, model *m)
{
	const ynode *frames = ymap_get(root, "frames");
	if (!frames) {
		m->frames = natural_frames(m);
		if (m->frames > MAX_FRAMES) {
			diag_error(l->d, ynode_pos(root),
				   "the choreography lasts more than %d frames",
				   MAX_FRAMES);
			return false;
		}
		return true;
	}
	if (!yread_count(frames, "frames", MAX_FRAMES, &m->frames, l->d))
		return false;
	if (m->frames < 1) {
		diag_error(l->d, ynode_pos(frames), "frames must be at least 1");
		return false;
	}
	return true;
}

/* The frame that file `name` would be (BASE_0037.pov, with as many digits as
 * the frames' names have; with motion blur also a sample BASE_0037_s3.pov,
 * *sample then 3, else -1), or -1. */
static long frame_named(const model *m, const char *name, long *sample)
{
	*sample = -1;
	size_t base = strlen(m->basename);
	if (strncmp(name, m->basename, base) != 0 || name[base] != '_')
		return -1;
	const char *digits = name + base + 1;
	size_t count = strspn(digits, "0123456789");
	size_t wanted = 4;
	for (long last = m->frames - 1; last >= 10000; last /= 10)
		wanted++;
	const char *rest = digits + count;
	if (m->blur_samples && rest[0] == '_' && rest[1] == 's') {
		size_t sample_digits = strspn(rest + 2, "0123456789");
		bool plain = sample_digits == 1 || (sample_digits > 1 && rest[2] != '0');
		long j = plain ? strtol(rest + 2, NULL, 10) : m->blur_samples;
		if (j < m->blur_samples) {
			*sample = j;
			rest += 2 + sample_digits;
		}
	}
	if (count != wanted || strcmp(rest, ".pov") != 0)
		return -1;
	long frame = strtol(digits, NULL, 10);
	return frame < m->frames ? frame : -1;
}

/* choreo(5) "CHOREOGRAPHY FILES", include: an include copied into the output folder under
 * a frame's name (or that of NAME.pov and NAME.ini, the animation files) would be
 * overwritten. */
static bool check_include_names(loader *l, const ynode *root, const model *m)
{
	const ynode *list = ymap_get(root, "include");
	for (size_t i = 1; list && i < m->include_count; i++) {
		const char *name = m->includes[i].name;
		size_t base = strlen(m->basename);
		if (strncmp(name, m->basename, base) == 0 &&
		    (strcmp(name + base, ".pov") == 0 ||
		     strcmp(name + base, ".ini") == 0)) {
			diag_error(
				l->d, ynode_pos(list->items[i - 1]),
				"include file '%s' has the name of the animation file "
				"this choreography writes beside its frames; rename it",
				name);
			return false;
		}
		long sample, frame = frame_named(m, name, &sample);
		if (frame >= 0 && sample >= 0) {
			diag_error(l->d, ynode_pos(list->items[i - 1]),
				   "include file '%s' has the name of sample %ld of "
				   "frame %ld "
				   "of this choreography, which is written beside it; "
				   "rename it",
				   m->includes[i].name, sample, frame);
			return false;
		}
		if (frame >= 0) {
			diag_error(l->d, ynode_pos(list->items[i - 1]),
				   "include file '%s' has the name of frame %ld of this "
				   "choreography, which is written beside it; rename it",
				   m->includes[i].name, frame);
			return false;
		}
	}
	return true;
}

/* --motion-blur over the file's motion_blur. */
static void blur_option(const load_options *o, model *m)
{
	if (o->blur_samples < 0) {
		m->blur_samples = 0;
		m->blur_shutter = 0;
	} else if (o->blur_samples > 0) {
		m->blur_samples = o->blur_samples;
		m->blur_shutter = o->blur_shutter;
	}
}

/* Every name a tracking key, a pin or a prop gives, once the characters are
 * loaded. */
static bool resolve_names(loader *l, const ynode *root, const ynode *cam, model *m)
{
	resolver *r = resolver_new(l, m);
	const ynode *characters = ymap_get(root, "characters");
	const ynode *props = ymap_get(root, "props");
	return r && resolve_camera_tracking(r, cam, m) &&
	       (!characters || resolve_pins(l, r, characters, m)) &&
	       (!props || resolve_props(r, props, m));
}

static bool read_choreography(loader *l, const ynode *root, const char *beside,
			      const load_options *o, model *m)
{
	if (!ymap_check(root, "a choreography", top_keys, l->d))
		return false;
	const ynode *name = ymap_get(root, "choreography");
	const ynode *folders = ymap_get(root, "library");
	const ynode *cam = ymap_require(root, "camera", "a choreography", l->d);
	const ynode *lights = ymap_get(root, "lights");
	const ynode *characters = ymap_get(root, "characters");
	const ynode *props = ymap_get(root, "props");
	if (!cam)
		return false;
	if (name && !yread_name(name, "choreography", &m->name, l->d))
		return false;
	if (!(m->name = arena_strdup(l->out, name ? m->name : m->basename)))
		return loader_out_of_memory(l);
	return (!folders || add_library_folders(l, folders, beside)) &&
	       read_settings(l, root, m) && (blur_option(o, m), true) &&
	       read_includes(l, root, beside, o->shapes_folder, m) &&
	       read_camera(l, cam, &m->camera) &&
	       (!lights || read_lights(l, lights, m)) &&
	       (!characters || read_characters(l, characters, !o->no_substitute, m)) &&
	       (!props || load_props(l, props, m)) && resolve_names(l, root, cam, m) &&
	       read_frames(l, root, m) && check_include_names(l, root, m);
}

model *choreo_load(const char *path, const load_options *o, diag_list *d)
{
	arena *out = arena_new();
	arena *scratch = arena_new();
	model *m = out ? arena_alloc(out, sizeof(*m)) : NULL;
	loader l = {.out = out, .scratch = scratch, .d = d};
	bool ok = m && scratch && (l.lib = library_new(scratch, d));
	if (!ok)
		diag_out_of_memory(d);
	for (size_t i = 0; ok && i < o->library_count; i++)
		ok = library_add_folder(l.lib, o->library_folders[i]) ||
		     loader_out_of_memory(&l);
	const char *beside = ok ? folder_of(scratch, path) : NULL;
	if (ok && (!beside || !(m->basename = base_name(out, path))))
		ok = loader_out_of_memory(&l);
	if (ok && !is_file_name(m->basename)) {
		diag_pos p = {path, 0, 0};
		diag_error(d, p,
			   "the base name '%s' names the frames, so it must have "
			   "only letters, digits, '_', '-' and '.'",
			   m->basename);
		ok = false;
	}
	const ynode *root = ok ? ydoc_read(scratch, path, d) : NULL;
	if (root && root->kind != YNODE_MAPPING) {
		diag_error(d, ynode_pos(root), "a choreography file must be a mapping");
		root = NULL;
	}
	ok = root && read_choreography(&l, root, beside, o, m);
	arena_free(scratch);
	if (!ok || diag_count(d) > 0) {
		arena_free(out);
		return NULL;
	}
	m->arena = out;
	return m;
}
