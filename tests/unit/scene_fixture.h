/*
 * scene_fixture.h: a unit test's choreography loaded with a pose, a scene
 * writer and a buffer for its text, and how the tests read that text.
 * Include after fixture.h and emit/povtext.h.
 *
 * scene_fixture_new(path, o) loads `path` as fixture_model does (o NULL: the
 * shapes folder alone) and makes the rest; NULL, with the diagnostics
 * printed, when any of it fails. scene_fixture_free() releases it all (NULL
 * too). scene_fixture_teardown is a cmocka teardown for a test whose state
 * is a scene_fixture.
 *
 * scene_text(f, frame, poses) poses frame `frame` and returns its scene text
 * (its --poses lines when `poses`), NUL-terminated; the caller frees it with
 * test_free.
 *
 * poses_line_end(text, path) reads the --poses line of the bone `path` ("
 * CHARACTER/FIGURE/BONE ", spaces included) in `text`: its pivot (numbers
 * 10-12) plus its shape's y row (4-6), the bone's end.
 */
#ifndef CHOREO_TEST_SCENE_FIXTURE_H
#define CHOREO_TEST_SCENE_FIXTURE_H

#include <stdlib.h>
#include <string.h>

typedef struct {
	model *m;
	pose *p;
	povtext *w;
	textbuf b;
} scene_fixture;

static inline void scene_fixture_free(scene_fixture *f)
{
	if (!f)
		return;
	textbuf_free(&f->b);
	povtext_free(f->w);
	fixture_free(f->m, f->p);
	free(f);
}

static inline scene_fixture *scene_fixture_new(const char *path, const load_options *o)
{
	scene_fixture *f = calloc(1, sizeof(*f));
	if (!f || !(f->m = fixture_try_model(path, o)) || !(f->p = pose_new(f->m)) ||
	    !(f->w = povtext_new(f->m, NULL))) {
		scene_fixture_free(f);
		return NULL;
	}
	return f;
}

static inline int scene_fixture_teardown(void **state)
{
	scene_fixture_free(*state);
	return 0;
}

static inline char *scene_text(scene_fixture *f, long frame, bool poses)
{
	pose_frame(f->p, (double)frame);
	bool ok = poses ? povtext_poses(f->w, &f->b, f->p, frame)
			: povtext_frame(f->w, &f->b, f->p, frame);
	assert_true(ok);
	char *s = test_malloc(f->b.length + 1);
	memcpy(s, f->b.data, f->b.length);
	s[f->b.length] = '\0';
	assert_int_equal(strlen(s), f->b.length); /* no NUL inside */
	return s;
}

static inline vec3 poses_line_end(const char *text, const char *path)
{
	const char *line = strstr(text, path);
	assert_non_null(line);
	double v[12];
	line += strlen(path);
	for (int i = 0; i < 12; i++)
		v[i] = strtod(line, (char **)&line);
	return vec3_make(v[9] + v[3], v[10] + v[4], v[11] + v[5]);
}

#endif
