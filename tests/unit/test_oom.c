/*
 * Out of memory: the n-th allocation fails, for every n of a small load, and
 * every time the result is a clean error (or, once n passes the load's last
 * allocation, a model), never a crash or a leak (make asan checks the leaks).
 * The error is always the one line `choreo: error: out of memory`.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include <cmocka.h>

#include "../../generator/emit/info.h"
#include "../../generator/emit/povtext.h"
#include "../../generator/eval/pose.h"
#include "../../generator/load/choreo.h"

static const load_options options = {.shapes_folder = "shapes"};

/* What the user sees: one line without a position, whatever ran out. */
static void assert_only_out_of_memory(const diag_list *d)
{
	char *text = NULL;
	size_t size = 0;
	FILE *f = open_memstream(&text, &size);
	assert_non_null(f);
	diag_print(d, f);
	fclose(f);
	assert_string_equal(text, "choreo: error: out of memory\n");
	free(text);
}

/* Loads, poses and writes one frame (its scene text, its --poses lines and
 * the --info summary) with allocation n failing; true once the whole run
 * needed fewer than n allocations. */
static bool run_failing_at(const char *path, unsigned long n)
{
	arena_fail_after(n);
	diag_list *d = diag_new();
	if (!d) {
		arena_fail_after(0);
		return false;
	}
	model *m = choreo_load(path, &options, d);
	bool clean = m ? diag_count(d) == 0 : diag_ran_out_of_memory(d);
	assert_true(clean);
	if (!m)
		assert_only_out_of_memory(d);
	bool finished = false;
	if (m) {
		pose *p = pose_new(m);
		povtext *w = povtext_new(m, NULL);
		textbuf text = {0}, poses = {0}, info = {0};
		if (p && w) {
			pose_frame(p, 3);
			finished = povtext_frame(w, &text, p, 3) &&
				   povtext_poses(w, &poses, p, 3) && info_json(&info, m);
		}
		textbuf_free(&text);
		textbuf_free(&poses);
		textbuf_free(&info);
		povtext_free(w);
		pose_free(p);
	}
	model_free(m);
	diag_free(d);
	arena_fail_after(0);
	return finished;
}

/* Each allocation of a run of `path` fails in its turn, cleanly, until the
 * run needs fewer than n; n stays within (least, most): the hook really was
 * reached, and the sweep ends. */
static void each_allocation_fails_cleanly(const char *path, unsigned long least,
					  unsigned long most)
{
	unsigned long n = 1;
	while (!run_failing_at(path, n))
		assert_true(++n < most);
	assert_true(n > least);
}

static void every_allocation_of_arm_fails_cleanly(void **state)
{
	(void)state;
	each_allocation_fails_cleanly("choreos/arm.yaml", 20, 100000);
}

static void every_allocation_of_walk_fails_cleanly(void **state)
{
	(void)state;
	each_allocation_fails_cleanly("choreos/walk.yaml", 100, 1000000);
}

/* Pins and props: their tracks, resolution, attach runs and text. */
static void every_allocation_of_handover_fails_cleanly(void **state)
{
	(void)state;
	each_allocation_fails_cleanly("choreos/handover.yaml", 100, 1000000);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(every_allocation_of_arm_fails_cleanly),
		cmocka_unit_test(every_allocation_of_walk_fails_cleanly),
		cmocka_unit_test(every_allocation_of_handover_fails_cleanly),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
