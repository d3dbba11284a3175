#include "povread.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../base/arena.h"
#include "../base/names.h"
#include "../base/numfmt.h"

/* One line being read: where it is and how far the reader got. */
typedef struct {
	const char *file;
	const char *text; /* the line, without its line end */
	size_t length, at;
	int number;
	diag_list *d;
} cursor;

static diag_pos position(const cursor *c, size_t at)
{
	diag_pos p = {c->file, c->number, (int)at + 1};
	return p;
}

static void skip_spaces(cursor *c)
{
	while (c->at < c->length && (c->text[c->at] == ' ' || c->text[c->at] == '\t'))
		c->at++;
}

static bool is_word_char(char ch)
{
	return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
	       (ch >= '0' && ch <= '9') || ch == '_';
}

/* What stands at the cursor, for a message: a word, one character, or the
 * end of the line. */
static void found(const cursor *c, char *out, size_t n)
{
	if (c->at >= c->length) {
		snprintf(out, n, "the end of the line");
		return;
	}
	size_t len = 1;
	while (c->at + len < c->length && len < 24 && is_word_char(c->text[c->at]) &&
	       is_word_char(c->text[c->at + len]))
		len++;
	snprintf(out, n, "'%.*s'", (int)len, c->text + c->at);
}

static bool fail_expected(cursor *c, const char *what)
{
	char seen[48];
	found(c, seen, sizeof(seen));
	diag_error(c->d, position(c, c->at), "expected %s, found %s", what, seen);
	return false;
}

/* The literal `word` next (after spaces); a word must end there. */
/* Whether `word` comes next (a whole word when it ends in a word character). */
static bool comes_next(cursor *c, const char *word)
{
	skip_spaces(c);
	size_t n = strlen(word);
	bool fits = c->length - c->at >= n && memcmp(c->text + c->at, word, n) == 0;
	if (fits && is_word_char(word[n - 1]) && c->at + n < c->length &&
	    is_word_char(c->text[c->at + n]))
		fits = false;
	return fits;
}

static bool expect(cursor *c, const char *word)
{
	size_t n = strlen(word);
	if (!comes_next(c, word)) {
		char what[64];
		snprintf(what, sizeof(what), "'%s'", word);
		return fail_expected(c, what);
	}
	c->at += n;
	return true;
}

static bool next_is(cursor *c, char ch)
{
	skip_spaces(c);
	return c->at < c->length && c->text[c->at] == ch;
}

static bool read_number(cursor *c, double *out)
{
	skip_spaces(c);
	size_t n = numread(c->text + c->at, c->length - c->at, out);
	if (n == 0)
		return fail_expected(c, "a number");
	c->at += n;
	return true;
}

static bool read_vector(cursor *c, vec3 *out)
{
	return expect(c, "<") && read_number(c, &out->x) && expect(c, ",") &&
	       read_number(c, &out->y) && expect(c, ",") && read_number(c, &out->z) &&
	       expect(c, ">");
}

/* A word of letters, digits and '_' into out (n bytes, cut to fit). */
static bool read_word(cursor *c, char *out, size_t n, size_t *start)
{
	skip_spaces(c);
	*start = c->at;
	size_t len = 0;
	while (c->at + len < c->length && is_word_char(c->text[c->at + len]))
		len++;
	if (len == 0)
		return fail_expected(c, "a word");
	snprintf(out, n, "%.*s", (int)len, c->text + c->at);
	c->at += len;
	return true;
}

static bool expect_end(cursor *c)
{
	skip_spaces(c);
	return c->at == c->length || fail_expected(c, "the end of the line");
}

/* A check rendering's side: `max(A, B*image_width/image_height)` (with
 * `ratio` the words after B); *out gets A, the side the view frames. */
static bool read_fitted(cursor *c, double *out, const char *ratio)
{
	double other;
	return expect(c, "max(") && read_number(c, out) && expect(c, ",") &&
	       read_number(c, &other) && expect(c, ratio) && expect(c, ")");
}

/* `right x*image_width/image_height` (perspective), `right x*W`, or a
 * check rendering's `right x*max(W, H*image_width/image_height)`. */
static bool read_right(cursor *c, pov_camera *cam)
{
	if (!expect(c, "x*"))
		return false;
	if (c->at < c->length && c->text[c->at] == 'm')
		return read_fitted(c, &cam->width, "*image_width/image_height");
	if (c->at < c->length && c->text[c->at] >= 'a' && c->text[c->at] <= 'z')
		return expect(c, "image_width/image_height");
	return read_number(c, &cam->width);
}

/* `up y*H` or a check rendering's `up y*max(H, W*image_height/image_width)`. */
static bool read_up(cursor *c, pov_camera *cam)
{
	if (!expect(c, "y*"))
		return false;
	if (c->at < c->length && c->text[c->at] == 'm')
		return read_fitted(c, &cam->height, "*image_height/image_width");
	return read_number(c, &cam->height);
}

static bool read_camera_field(cursor *c, pov_camera *cam, const char *word, size_t start)
{
	if (strcmp(word, "perspective") == 0)
		cam->orthographic = false;
	else if (strcmp(word, "orthographic") == 0)
		cam->orthographic = true;
	else if (strcmp(word, "location") == 0)
		return read_vector(c, &cam->location);
	else if (strcmp(word, "sky") == 0)
		return read_vector(c, &cam->sky);
	else if (strcmp(word, "look_at") == 0)
		return read_vector(c, &cam->look_at);
	else if (strcmp(word, "angle") == 0)
		return read_number(c, &cam->angle);
	else if (strcmp(word, "right") == 0)
		return read_right(c, cam);
	else if (strcmp(word, "up") == 0)
		return read_up(c, cam);
	else {
		diag_error(c->d, position(c, start), "unknown camera field '%s'", word);
		return false;
	}
	return true;
}

/* camera { perspective location <..> sky <..> right .. angle A look_at <..> } */
static bool read_camera(cursor *c, pov_camera *cam)
{
	memset(cam, 0, sizeof(*cam));
	cam->sky = vec3_make(0, 1, 0);
	if (!expect(c, "camera") || !expect(c, "{"))
		return false;
	while (!next_is(c, '}')) {
		char word[32];
		size_t start;
		if (!read_word(c, word, sizeof(word), &start) ||
		    !read_camera_field(c, cam, word, start))
			return false;
	}
	return expect(c, "}") && expect_end(c);
}

/* spotlight radius R falloff F tightness T point_at <..> */
static bool read_spotlight(cursor *c, pov_light *l)
{
	return expect(c, "spotlight") && expect(c, "radius") &&
	       read_number(c, &l->radius) && expect(c, "falloff") &&
	       read_number(c, &l->falloff) && expect(c, "tightness") &&
	       read_number(c, &l->tightness) && expect(c, "point_at") &&
	       read_vector(c, &l->point_at);
}

/* area_light <W, 0, 0>, <0, 0, H>, N, M adaptive 1 jitter */
static bool read_area_light(cursor *c, pov_light *l)
{
	vec3 across, deep;
	double adaptive;
	if (!expect(c, "area_light") || !read_vector(c, &across) || !expect(c, ",") ||
	    !read_vector(c, &deep) || !expect(c, ",") ||
	    !read_number(c, &l->samples[0]) || !expect(c, ",") ||
	    !read_number(c, &l->samples[1]) || !expect(c, "adaptive") ||
	    !read_number(c, &adaptive) || !expect(c, "jitter"))
		return false;
	l->width = across.x;
	l->height = deep.z;
	return true;
}

/* light_source { <..> color rgb <..> [spotlight ..] [area_light ..] } */
static bool read_light(cursor *c, pov_light *l)
{
	memset(l, 0, sizeof(*l));
	return expect(c, "light_source") && expect(c, "{") &&
	       read_vector(c, &l->location) && expect(c, "color") && expect(c, "rgb") &&
	       read_vector(c, &l->color) &&
	       (!comes_next(c, "spotlight") || read_spotlight(c, l)) &&
	       (!comes_next(c, "area_light") || read_area_light(c, l)) &&
	       expect(c, "}") && expect_end(c);
}

/* Cuts a figure's instance number (`#2`, `#3` ...: a figure that stands in a
 * character more than once) off name; false when what follows '#' is not one. */
static bool cut_instance(char *name)
{
	char *hash = strchr(name, '#');
	if (!hash)
		return true;
	const char *n = hash + 1;
	size_t digits = strspn(n, "0123456789");
	if (digits == 0 || digits > 9 || n[digits] != '\0' || n[0] == '0' ||
	    (digits == 1 && n[0] == '1'))
		return false;
	*hash = '\0';
	return true;
}

/* CHARACTER/FIGURE/BONE, each a name (FIGURE perhaps with its instance,
 * FIGURE#2): the rest of a `// bone ` line. */
static bool read_bone_path(cursor *c, arena *a, const char **out)
{
	size_t start = c->at;
	for (int part = 0; part < 3; part++) {
		size_t from = c->at;
		while (c->at < c->length && c->text[c->at] != '/')
			c->at++;
		char name[72];
		size_t len = c->at - from;
		snprintf(name, sizeof(name), "%.*s", (int)(len < 70 ? len : 70),
			 c->text + from);
		bool last = part == 2;
		bool instance_ok = part != 1 || cut_instance(name);
		if (!instance_ok || len > 73 || (part != 1 && len > MAX_NAME_LENGTH) ||
		    memchr(c->text + from, '\0', len) || !is_name(name) ||
		    (last != (c->at == c->length))) {
			diag_error(c->d, position(c, start),
				   "a bone line names CHARACTER/FIGURE/BONE, each a "
				   "name (" NAME_RULE ")");
			return false;
		}
		if (!last)
			c->at++;
	}
	*out = arena_strndup(a, c->text + start, c->length - start);
	return *out != NULL;
}

/* object { SHAPE matrix <12 numbers> ... }: the texture after it is not read. */
static bool read_object(cursor *c, affine *m)
{
	char shape[64];
	size_t start;
	if (!expect(c, "object") || !expect(c, "{") ||
	    !read_word(c, shape, sizeof(shape), &start))
		return false;
	if (!is_ident(shape)) {
		diag_error(c->d, position(c, start),
			   "shape '%s' is not a POV-Ray identifier", shape);
		return false;
	}
	if (!expect(c, "matrix") || !expect(c, "<"))
		return false;
	for (int i = 0; i < 12; i++)
		if ((i && !expect(c, ",")) || !read_number(c, &m->m[i / 3][i % 3]))
			return false;
	return expect(c, ">");
}

/* Growing arrays of the scene. */
static bool grow(void **items, size_t count, size_t *cap, size_t size)
{
	if (count < *cap)
		return true;
	size_t more = *cap ? *cap * 2 : 16;
	void *grown = xrealloc(*items, more * size);
	if (!grown)
		return false;
	*items = grown;
	*cap = more;
	return true;
}

typedef struct {
	pov_scene *scene;
	size_t light_cap, bone_cap;
	const char *file;
	const char *text;
	size_t length, at; /* the next line starts at `at` */
	int number;	   /* of the line last taken */
	diag_list *d;
} reader;

/* The next line into c; false at the end of the text. */
static bool next_line(reader *r, cursor *c)
{
	if (r->at >= r->length)
		return false;
	const char *start = r->text + r->at;
	const char *end = memchr(start, '\n', r->length - r->at);
	size_t len = end ? (size_t)(end - start) : r->length - r->at;
	r->at += len + (end != NULL);
	if (len && start[len - 1] == '\r')
		len--;
	r->number++;
	cursor line = {r->file, start, len, 0, r->number, r->d};
	*c = line;
	return true;
}

static bool starts_with(const cursor *c, const char *word)
{
	size_t n = strlen(word);
	return c->length >= n && memcmp(c->text, word, n) == 0 &&
	       (c->length == n || !is_word_char(c->text[n]));
}

/* The object line after a `// bone` or `// prop` line (`kind`) into b,
 * counted among the scene's bones; a check rendering's stick (its object a
 * word of `sticks`) is refused as such. */
static bool read_object_line(reader *r, cursor *c, const char *kind,
			     const char *const *sticks, pov_bone *b)
{
	cursor object;
	if (!next_line(r, &object)) {
		diag_error(r->d, position(c, c->length),
			   "a %s line is followed by its 'object { SHAPE matrix <...> "
			   "... }'",
			   kind);
		return false;
	}
	for (size_t i = 0; sticks[i]; i++) {
		if (starts_with(&object, sticks[i])) {
			diag_error(
				r->d, position(&object, 0),
				"a check rendering's stick figure (--stick): choreo diff "
				"compares the frames choreo writes without --stick");
			return false;
		}
	}
	if (!read_object(&object, &b->matrix))
		return false;
	r->scene->bone_count++;
	return true;
}

static bool read_bone(reader *r, cursor *c)
{
	pov_scene *s = r->scene;
	if (!grow((void **)&s->bones, s->bone_count, &r->bone_cap, sizeof(*s->bones))) {
		diag_out_of_memory(r->d);
		return false;
	}
	pov_bone *b = &s->bones[s->bone_count];
	b->line = c->number;
	c->at = strlen("// bone ");
	if (!read_bone_path(c, s->arena, &b->path))
		return false;
	static const char *const sticks[] = {"cylinder", "sphere", NULL};
	return read_object_line(r, c, "bone", sticks, b);
}

/* `// prop NAME` (choreo(5) "A prop"), then its object: kept among the bones as
 * "prop/NAME", the path --poses prints, so that it is compared as one. */
static bool read_prop(reader *r, cursor *c)
{
	pov_scene *s = r->scene;
	size_t at = strlen("// prop ");
	char name[72];
	size_t len = c->length - at;
	snprintf(name, sizeof(name), "%.*s", (int)(len < 70 ? len : 70), c->text + at);
	if (len > 63 || memchr(c->text + at, '\0', len) || !is_name(name)) {
		diag_error(r->d, position(c, at),
			   "a prop line names the prop, a name ([A-Za-z_][A-Za-z0-9_-], "
			   "at most 63)");
		return false;
	}
	if (!grow((void **)&s->bones, s->bone_count, &r->bone_cap, sizeof(*s->bones))) {
		diag_out_of_memory(r->d);
		return false;
	}
	pov_bone *b = &s->bones[s->bone_count];
	b->line = c->number;
	char path[80];
	snprintf(path, sizeof(path), "prop/%s", name);
	if (!(b->path = arena_strdup(s->arena, path))) {
		diag_out_of_memory(r->d);
		return false;
	}
	static const char *const sticks[] = {"box", NULL};
	return read_object_line(r, c, "prop", sticks, b);
}

static bool read_light_line(reader *r, cursor *c)
{
	pov_scene *s = r->scene;
	if (!grow((void **)&s->lights, s->light_count, &r->light_cap,
		  sizeof(*s->lights))) {
		diag_out_of_memory(r->d);
		return false;
	}
	if (!read_light(c, &s->lights[s->light_count]))
		return false;
	s->light_count++;
	return true;
}

static bool read_camera_line(reader *r, cursor *c)
{
	if (r->scene->has_camera) {
		diag_error(r->d, position(c, 0), "a second camera");
		return false;
	}
	r->scene->has_camera = true;
	return read_camera(c, &r->scene->camera);
}

static bool is_passed_over(const cursor *c)
{
	static const char *const words[] = {"#version", "#include", "global_settings",
					    "background"};
	if (c->length == 0 || (c->length >= 2 && memcmp(c->text, "//", 2) == 0))
		return true;
	for (size_t i = 0; i < sizeof(words) / sizeof(*words); i++)
		if (starts_with(c, words[i]))
			return true;
	return false;
}

/* An include file written into the frame (--inline): its comment line
 * `// #include "NAME"`, then its text, whatever it holds, then the header's
 * background line, the last one of the frame that begins `background {`. The
 * reader goes on from there. */
static bool is_inlined_include(const reader *r, const cursor *c)
{
	const pov_scene *s = r->scene;
	return !s->has_camera && s->light_count == 0 && s->bone_count == 0 &&
	       c->length >= 13 && memcmp(c->text, "// #include \"", 13) == 0;
}

static bool skip_inlined(reader *r, cursor *c)
{
	size_t resume = 0;
	int lines = 0, resume_lines = 0;
	for (size_t at = r->at; at < r->length;) {
		const char *start = r->text + at;
		const char *eol = memchr(start, '\n', r->length - at);
		size_t len = eol ? (size_t)(eol - start) : r->length - at;
		if (len >= 12 && memcmp(start, "background {", 12) == 0) {
			resume = at;
			resume_lines = lines;
		}
		lines++;
		at += len + (eol != NULL);
	}
	if (!resume) {
		diag_error(r->d, position(c, 0),
			   "an include file written into the frame "
			   "(--inline) without the frame's background line after it");
		return false;
	}
	r->at = resume;
	r->number += resume_lines;
	return true;
}

static bool read_line(reader *r, cursor *c)
{
	if (c->length >= 8 && memcmp(c->text, "// bone ", 8) == 0)
		return read_bone(r, c);
	if (c->length >= 8 && memcmp(c->text, "// prop ", 8) == 0)
		return read_prop(r, c);
	if (is_inlined_include(r, c))
		return skip_inlined(r, c);
	if (is_passed_over(c))
		return true;
	if (starts_with(c, "camera"))
		return read_camera_line(r, c);
	if (starts_with(c, "light_source"))
		return read_light_line(r, c);
	if (starts_with(c, "object")) {
		diag_error(r->d, position(c, 0),
			   "an object without a '// bone' or '// prop' line before it");
		return false;
	}
	diag_error(r->d, position(c, 0), "not a line of choreo's scene text");
	return false;
}

/* Every line of the text, then the camera it must have had. */
static bool read_scene(reader *r)
{
	cursor c;
	while (next_line(r, &c))
		if (!read_line(r, &c))
			return false;
	if (r->scene->has_camera)
		return true;
	diag_pos end = {r->file, r->number ? r->number : 1, 1};
	diag_error(r->d, end, "no camera line: not a frame choreo wrote%s",
		   r->length ? "" : " (the file is empty)");
	return false;
}

pov_scene *pov_scene_read(const char *file, const char *text, size_t length, diag_list *d)
{
	pov_scene *s = xcalloc(1, sizeof(*s));
	if (s)
		s->arena = arena_new();
	if (!s || !s->arena) {
		diag_out_of_memory(d);
		pov_scene_free(s);
		return NULL;
	}
	reader r = {.scene = s, .file = file, .text = text, .length = length, .d = d};
	if (!read_scene(&r)) {
		pov_scene_free(s);
		return NULL;
	}
	return s;
}

void pov_scene_free(pov_scene *s)
{
	if (!s)
		return;
	free(s->lights);
	free(s->bones);
	arena_free(s->arena);
	free(s);
}
