/*
 * fixture.h: a unit test's choreography loaded, with a pose for it, and the
 * look-ups the tests of a loaded choreography make. Include after <cmocka.h>
 * and the model, pose, diag and choreo headers.
 *
 * fixture_model(path, o) loads `path` with options `o` (NULL: the tree's
 * shapes folder, FIXTURE_SHAPES, and nothing else); it prints the diagnostics
 * and fails the test unless the model is made without one.
 * fixture_load(path, &m, &p) loads `path` the same way and makes a pose,
 * printing any diagnostic; it returns 0 when both are made (cmocka's setup
 * convention), -1 otherwise, and fails nothing itself. fixture_pose(m) is a
 * pose of m (the test fails without one). fixture_free() releases a model and
 * its pose (both may be NULL).
 *
 * FIXTURE_GROUP(path) defines a file's `m` and `p` and the `setup` and
 * `teardown` that load `path` and free it again: once for all the file's
 * tests, given to cmocka_run_group_tests(tests, setup, teardown), or afresh
 * for each test, given to cmocka_unit_test_setup_teardown; fixture_test(test,
 * other) is a test of the table that loads a path of its own, `other`, afresh.
 *
 * fixture_character(m, name) is the character named `name` (the test fails
 * when there is none); fixture_first_bone(m, name) the index of its first
 * bone in the pose's arrays (p->world and its kin), fixture_bone(m, name,
 * bone_name) that of its bone named so.
 */
#ifndef CHOREO_TEST_FIXTURE_H
#define CHOREO_TEST_FIXTURE_H

#include <string.h>

#define FIXTURE_SHAPES "shapes"

/* The model, or NULL with the diagnostics printed. */
static inline model *fixture_try_model(const char *path, const load_options *o)
{
	const load_options shapes = {.shapes_folder = FIXTURE_SHAPES};
	diag_list *d = diag_new();
	model *m = d ? choreo_load(path, o ? o : &shapes, d) : NULL;
	if (d && (!m || diag_count(d) != 0))
		diag_print(d, stderr);
	if (m && diag_count(d) != 0) {
		model_free(m);
		m = NULL;
	}
	diag_free(d);
	return m;
}

static inline model *fixture_model(const char *path, const load_options *o)
{
	model *m = fixture_try_model(path, o);
	if (!m)
		fail_msg("%s did not load", path);
	return m;
}

static inline int fixture_load(const char *path, model **m, pose **p)
{
	*m = fixture_try_model(path, NULL);
	*p = *m ? pose_new(*m) : NULL;
	return *p ? 0 : -1;
}

static inline pose *fixture_pose(const model *m)
{
	pose *p = pose_new(m);
	assert_non_null(p);
	return p;
}

static inline void fixture_free(model *m, pose *p)
{
	pose_free(p);
	model_free(m);
}

#define FIXTURE_GROUP(path)                                      \
	static model *m;                                         \
	static pose *p;                                          \
	static int setup(void **state)                           \
	{                                                        \
		const char *own = *state;                        \
		return fixture_load(own ? own : (path), &m, &p); \
	}                                                        \
	static int teardown(void **state)                        \
	{                                                        \
		(void)state;                                     \
		fixture_free(m, p);                              \
		return 0;                                        \
	}

#define fixture_test(test, other) \
	cmocka_unit_test_prestate_setup_teardown(test, setup, teardown, (other))

static inline const character *fixture_character(const model *m, const char *name)
{
	for (size_t i = 0; i < m->character_count; i++)
		if (strcmp(m->characters[i].name, name) == 0)
			return &m->characters[i];
	fail_msg("no character %s", name);
	return NULL;
}

static inline size_t fixture_first_bone(const model *m, const char *name)
{
	const character *c = fixture_character(m, name);
	size_t first = 0;
	for (size_t i = 0; &m->characters[i] != c; i++)
		first += m->characters[i].bone_count;
	return first;
}

static inline size_t fixture_bone(const model *m, const char *name, const char *bone_name)
{
	const character *c = fixture_character(m, name);
	for (size_t i = 0; i < c->bone_count; i++)
		if (strcmp(c->bones[i].bone->name, bone_name) == 0)
			return fixture_first_bone(m, name) + i;
	fail_msg("no bone %s/%s", name, bone_name);
	return 0;
}

#endif
