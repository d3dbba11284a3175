/*
 * fixture.h: a unit test's choreography loaded once, with a pose for it.
 * Include after the model, pose, diag and choreo headers.
 *
 * fixture_load(path, &m, &p) loads `path` with the tree's shapes folder and
 * makes a pose; on any diagnostic it prints them. It returns 0 when both are
 * made (cmocka's setup convention), -1 otherwise. fixture_free() releases
 * what it made (both may be NULL).
 */
#ifndef CHOREO_TEST_FIXTURE_H
#define CHOREO_TEST_FIXTURE_H

static inline int fixture_load(const char *path, model **m, pose **p)
{
	diag_list *d = diag_new();
	load_options o = {.shapes_folder = "shapes"};
	*m = d ? choreo_load(path, &o, d) : NULL;
	if (d && (!*m || diag_count(d) != 0))
		diag_print(d, stderr);
	diag_free(d);
	*p = *m ? pose_new(*m) : NULL;
	return *p ? 0 : -1;
}

static inline void fixture_free(model *m, pose *p)
{
	pose_free(p);
	model_free(m);
}

#endif
