/*
 * The parts check/ poses alone (eval/pose.h), against pose_frame's: the same
 * numbers, bit for bit, at every frame and at a frame between frames.
 *
 * pose_camera_alone, which check/ poses every frame to be written with: the
 * demo (its camera tracks a path and a bone), tracking.yaml (bones of two
 * characters), pin_order.yaml (the tracked character pins).
 *
 * pose_props_alone, which check/ poses the frames a prop rides with: a prop
 * that is keyed, rides a bone, is let go, rides a path frame and a bone again
 * (fixtures/props.yaml, no pins); props that ride the hands of characters that
 * pin (choreos/handover.yaml, choreos/bench.yaml: every character is posed);
 * props that ride a pinned hand, an unpinned one and the path frame of a
 * character that pins (fixtures/props_pinned.yaml: the last two posed alone).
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

#include "fixture.h"

/* One part posed alone, and whether it equals the whole pose's. */
typedef struct {
	const char *what;
	void (*pose_alone)(pose *p, double frame);
	bool (*same)(const pose *whole, const pose *alone);
} part;

static bool same_camera(const pose *whole, const pose *alone)
{
	return memcmp(&whole->camera, &alone->camera, sizeof(camera_pose)) == 0;
}

static bool same_props(const pose *whole, const pose *alone)
{
	return memcmp(whole->props, alone->props,
		      sizeof(affine) * whole->model->prop_count) == 0;
}

static const part camera_part = {"camera", pose_camera_alone, same_camera};
static const part props_part = {"props", pose_props_alone, same_props};

static void same_as_whole(const model *m, const char *path, const part *pt)
{
	pose *whole = pose_new(m), *alone = pose_new(m);
	assert_non_null(whole);
	assert_non_null(alone);
	for (long f = 0; f < m->frames; f++) {
		double times[] = {(double)f, (double)f + 0.375};
		for (int k = 0; k < 2; k++) {
			pose_frame(whole, times[k]);
			pt->pose_alone(alone, times[k]);
			if (!pt->same(whole, alone))
				fail_msg("%s: the %s differ at %g", path, pt->what,
					 times[k]);
		}
	}
	pose_free(whole);
	pose_free(alone);
}

static bool tracks(const track *t)
{
	for (size_t i = 0; i < t->count; i++)
		if (t->keys[i].target)
			return true;
	return false;
}

static void camera_case(const char *path, bool pinned)
{
	model *m = fixture_model(path, NULL);
	assert_true(tracks(&m->camera.location) || tracks(&m->camera.look_at));
	pose *p = pose_new(m);
	assert_non_null(p);
	assert_int_equal(p->camera_reads_pins, pinned);
	pose_free(p);
	same_as_whole(m, path, &camera_part);
	model_free(m);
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

static void props_case(const char *path, bool pinned)
{
	model *m = fixture_model(path, NULL);
	assert_true(m->prop_count > 0 && rides(m, pinned));
	same_as_whole(m, path, &props_part);
	model_free(m);
}

/* A case: a choreography and whether its camera's target (or a prop's)
 * belongs to a character that pins. */
typedef struct {
	const char *path;
	bool pinned;
} alone_case;

static void camera_test(void **state)
{
	const alone_case *c = *state;
	camera_case(c->path, c->pinned);
}

static void props_test(void **state)
{
	const alone_case *c = *state;
	props_case(c->path, c->pinned);
}

/* A named case of cmocka's table, its alone_case its initial state. */
#define ALONE_CASE(case_name, test, file, pins)              \
	{                                                    \
		.name = (case_name), .test_func = (test),    \
		.initial_state = (void *)&(const alone_case) \
		{                                            \
			(file), (pins)                       \
		}                                            \
	}

int main(void)
{
	const struct CMUnitTest tests[] = {
		ALONE_CASE("camera_of_the_demo", camera_test, "choreos/walk.yaml", false),
		ALONE_CASE("camera_tracking_two_characters", camera_test,
			   "tests/unit/fixtures/tracking.yaml", false),
		ALONE_CASE("camera_tracking_a_pinning_character", camera_test,
			   "tests/unit/fixtures/pin_order.yaml", true),
		ALONE_CASE("props_ride_let_go_ride_again", props_test,
			   "tests/unit/fixtures/props.yaml", false),
		ALONE_CASE("props_handed_over", props_test, "choreos/handover.yaml",
			   true),
		ALONE_CASE("props_of_the_bench", props_test, "choreos/bench.yaml", true),
		ALONE_CASE("props_on_unpinned_bones_of_a_pinning_character", props_test,
			   "tests/unit/fixtures/props_pinned.yaml", true),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
