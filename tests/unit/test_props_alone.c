/*
 * pose_props_alone (eval/pose.h), which check/ poses the frames a prop rides
 * with, against pose_frame's props: the same numbers, bit for bit, at every
 * frame and between frames, of a prop that is keyed, rides a bone, is let go,
 * rides a path frame and a bone again (tests/unit/fixtures/props.yaml, no
 * pins), of props that ride the hands of characters that pin
 * (choreos/handover.yaml, choreos/bench.yaml: every character is posed), and
 * of props that ride a pinned hand, an unpinned one and the path frame of a
 * character that pins (tests/unit/fixtures/props_pinned.yaml: the last two
 * posed alone).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "../../generator/base/diag.h"
#include "../../generator/eval/pose.h"
#include "../../generator/load/choreo.h"
#include "../../generator/model.h"

static model *load_ok(const char *path)
{
	load_options o = {.shapes_folder = "shapes"};
	diag_list *d = diag_new();
	assert_non_null(d);
	model *m = choreo_load(path, &o, d);
	if (!m)
		diag_print(d, stderr);
	diag_free(d);
	if (!m)
		fail_msg("%s did not load", path);
	return m;
}

/* Whether some prop rides a character that pins (`pinned`) or one that does
 * not (!pinned) somewhere: the case the choreography is here for. */
static bool rides(const model *m, bool pinned)
{
	for (size_t i = 0; i < m->prop_count; i++)
		for (size_t k = 0; k < m->props[i].attach_count; k++) {
			const attach_entry *e = &m->props[i].attach[k];
			if (e->rides &&
			    (m->characters[e->target.character].pin_count != 0) == pinned)
				return true;
		}
	return false;
}

static void same_props(const char *path, bool pinned)
{
	model *m = load_ok(path);
	assert_true(m->prop_count > 0 && rides(m, pinned));
	pose *whole = pose_new(m), *alone = pose_new(m);
	assert_non_null(whole);
	assert_non_null(alone);
	for (long f = 0; f < m->frames; f++) {
		double times[] = {(double)f, (double)f + 0.375};
		for (int k = 0; k < 2; k++) {
			pose_frame(whole, times[k]);
			pose_props_alone(alone, times[k]);
			if (memcmp(whole->props, alone->props,
				   sizeof(affine) * m->prop_count) != 0)
				fail_msg("%s: the props differ at %g", path, times[k]);
		}
	}
	pose_free(whole);
	pose_free(alone);
	model_free(m);
}

static void test_ride_let_go_ride_again(void **state)
{
	(void)state;
	same_props("tests/unit/fixtures/props.yaml", false);
}

static void test_handover(void **state)
{
	(void)state;
	same_props("choreos/handover.yaml", true);
}

static void test_bench(void **state)
{
	(void)state;
	same_props("choreos/bench.yaml", true);
}

static void test_unpinned_bones_of_a_pinning_character(void **state)
{
	(void)state;
	same_props("tests/unit/fixtures/props_pinned.yaml", true);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_ride_let_go_ride_again),
		cmocka_unit_test(test_handover),
		cmocka_unit_test(test_bench),
		cmocka_unit_test(test_unpinned_bones_of_a_pinning_character),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
