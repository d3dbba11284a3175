/*
 * Paths that follow contacts (choreo(5) "A path") through choreo_load() and eval/path.h.
 *
 * The figure is strider (tests/unit/fixtures/library/figures/strider.yaml):
 * two legs of length 1 from a hip at height 1, so a leg at tilt t (in the
 * character frame) ends at (0, 1 - cos t, -sin t). The expected positions
 * are worked out by hand from the rule of choreo(5) "A path", with Y(h) taking
 * (0, y, z) to (z sin h, y, z cos h); the last tests check random access
 * against the recurrence itself, frame by frame, on a long script and on
 * the demo.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include <cmocka.h>

#include "near.h"

#include "../../generator/base/diag.h"
#include "../../generator/eval/path.h"
#include "../../generator/eval/pose.h"
#include "../../generator/eval/skeleton.h"
#include "../../generator/eval/track.h"
#include "../../generator/load/choreo.h"
#include "../../generator/model.h"

#include "fixture.h"

#define FIX "tests/unit/fixtures/"
#define TOL 1e-9

/* World end of character bone i after pose_frame. */
static vec3 world_end(const pose *p, size_t first_bone, const character *ch, size_t i)
{
	return affine_apply(p->world[first_bone + i], ch->bones[i].bone->extent);
}

static path_runs *runs_of(const character *ch)
{
	path_runs *r = path_runs_new(ch);
	assert_non_null(r);
	return r;
}

/* Steps once while turning: a planted (frames 0-2, a tie at 2 kept), then b. */
static void test_step_and_turn(void **state)
{
	(void)state;
	model *m = fixture_model(FIX "follow_step.yaml", NULL);
	const character *ch = &m->characters[0];
	assert_int_equal(ch->follow.count, 2);
	path_runs *r = runs_of(ch);
	static const struct {
		double frame, x, z;
		int planted;
	} want[] = {
		{0, 1, 2, 0},
		{1, 1.066452280654, 2.160429997204, 0},
		{2, 1.241844762648, 2.241844762648, 0},
		{2.5, 1.284379355971, 2.190016210725, 0},
		{3, 1.315985410125, 2.130885442386, 1},
		{4, 1.315985410125, 2.130885442386, 1},
		{7, 1.315985410125, 2.130885442386, 1},
	};
	for (size_t i = 0; i < sizeof(want) / sizeof(want[0]); i++) {
		vec3 p = path_at(ch, r, want[i].frame);
		assert_vec_near(p, want[i].x, 0.5, want[i].z, TOL);
		assert_int_equal(path_planted(r, want[i].frame), want[i].planted);
	}
	path_runs_free(r);
	model_free(m);
}

/* While a is planted the heading turns 45 degrees; a's end stays put. */
static void test_heading_change_while_planted(void **state)
{
	(void)state;
	model *m = fixture_model(FIX "follow_step.yaml", NULL);
	const character *ch = &m->characters[0];
	pose *p = fixture_pose(m);
	for (int f = 0; f <= 2; f++) {
		pose_frame(p, f);
		assert_near(track_at(&ch->heading, f).x, 22.5 * f, TOL);
		vec3 a = world_end(p, 0, ch, 0);
		assert_near(a.x, 1, TOL);
		assert_near(a.z, 2, TOL);
	}
	/* then b is planted where it landed at frame 3: (1.315985, 2.130885) */
	for (int f = 3; f <= 6; f++) {
		pose_frame(p, f);
		vec3 b = world_end(p, 0, ch, 1);
		assert_vec_near(b, 1.315985410125, 0.5, 2.130885442386, TOL);
	}
	fixture_free(m, p);
}

/* a and b tie at frame 0: the first in follow order is planted, and it stays
 * planted while the tie lasts (p(f-1) is among the tied). */
static void test_tie_rule(void **state)
{
	(void)state;
	model *m = fixture_model(FIX "follow_tie.yaml", NULL);
	const character *ab = &m->characters[0], *ba = &m->characters[1];
	path_runs *rab = runs_of(ab), *rba = runs_of(ba);
	for (int f = 0; f <= 5; f++) {
		assert_int_equal(path_planted(rab, f), 0); /* a */
		assert_int_equal(path_planted(rba, f), 0); /* b, first of [b, a] */
	}
	assert_vec_near(path_at(ab, rab, 0), 1, 0, 2, TOL);
	assert_vec_near(path_at(ba, rba, 0), 1, 0, 2, TOL);
	/* heading 90 from frame 4 on: at + Y(0) c - Y(90) c, c = (0, y, -+0.342) */
	for (int f = 4; f <= 5; f++) {
		assert_vec_near(path_at(ab, rab, f), 1.3420201433256687, 0,
				1.6579798566743313, TOL);
		assert_vec_near(path_at(ba, rba, f), 0.6579798566743313, 0,
				2.342020143325669, TOL);
	}
	path_runs_free(rab);
	path_runs_free(rba);
	model_free(m);
}

/* The tie is a micron (choreo(5) "A path"): 5e-7 apart ties, 2e-6 apart does not. */
static void test_tie_is_a_micron(void **state)
{
	(void)state;
	model *m = fixture_model(FIX "follow_micron.yaml", NULL);
	path_runs *near = runs_of(&m->characters[0]);
	path_runs *far = runs_of(&m->characters[1]);
	for (int f = 0; f <= 1; f++) {
		assert_int_equal(path_planted(near, f), 0); /* a, first of the tied */
		assert_int_equal(path_planted(far, f), 1);  /* b, lowest alone */
	}
	path_runs_free(near);
	path_runs_free(far);
	model_free(m);
}

/* Contact r's end in the character frame at frame f, from skeleton_chain. */
static vec3 contact(const character *ch, double f, int r)
{
	affine chain[32];
	assert_true(ch->follow.chain_count <= 32);
	skeleton_chain(ch, f, chain);
	int i = ch->follow.contacts[r];
	return affine_apply(chain[i], ch->bones[ch->follow.chain[i]].bone->extent);
}

static vec3 turn(double h, vec3 v)
{
	return affine_apply(affine_rotate_y(h), v);
}

/* The planted contact p(f) of choreo(5) "A path", given p(f - 1) (-1 at frame 0):
 * contacts within a micron tie. */
static int planted(const character *ch, double f, int before)
{
	int n = (int)ch->follow.count, low = 0;
	for (int r = 1; r < n; r++)
		if (contact(ch, f, r).y < contact(ch, f, low).y)
			low = r;
	double y = contact(ch, f, low).y;
	if (before >= 0 && contact(ch, f, before).y - y <= 1e-6)
		return before;
	for (int r = 0; r < n; r++)
		if (contact(ch, f, r).y - y <= 1e-6)
			return r;
	return low;
}

/* Every frame of character c's script, asked for last to first, against the
 * recurrence walked forward; the planted contact's world x, z stay put. */
static void matches_recurrence(const char *path, size_t c, int n, int min_changes)
{
	model *m = fixture_model(path, NULL);
	const character *ch = &m->characters[c];
	vec3 *want = malloc(sizeof(*want) * (size_t)n);
	int *want_p = malloc(sizeof(*want_p) * (size_t)n);
	assert_non_null(want);
	assert_non_null(want_p);
	vec3 at = track_at(&ch->at, 0);
	want[0] = at;
	want_p[0] = planted(ch, 0, -1);
	for (int f = 0; f + 1 < n; f++) {
		int p = want_p[f];
		vec3 step = vec3_sub(
			turn(track_at(&ch->heading, f).x, contact(ch, f, p)),
			turn(track_at(&ch->heading, f + 1).x, contact(ch, f + 1, p)));
		want[f + 1] = vec3_add(want[f], step);
		want[f + 1].y = at.y;
		want_p[f + 1] = planted(ch, f + 1, p);
	}
	path_runs *r = runs_of(ch);
	int changes = 0;
	for (int f = n - 1; f >= 0; f--) {
		assert_int_equal(path_planted(r, f), want_p[f]);
		assert_vec_near(path_at(ch, r, f), want[f].x, want[f].y, want[f].z, 1e-9);
		changes += f > 0 && want_p[f] != want_p[f - 1];
		if (f + 1 < n) {
			int p = want_p[f];
			vec3 now = vec3_add(
				path_at(ch, r, f),
				turn(track_at(&ch->heading, f).x, contact(ch, f, p)));
			vec3 next = vec3_add(path_at(ch, r, f + 1),
					     turn(track_at(&ch->heading, f + 1).x,
						  contact(ch, f + 1, p)));
			assert_near(next.x, now.x, 1e-9);
			assert_near(next.z, now.z, 1e-9);
		}
	}
	assert_true(changes >= min_changes); /* the test walks many runs */
	free(want);
	free(want_p);
	path_runs_free(r);
	model_free(m);
}

/* strider's long script: repeats, timings, reverse, blends, still and
 * turning headings. */
static void test_random_access_matches_recurrence(void **state)
{
	(void)state;
	matches_recurrence(FIX "follow_long.yaml", 0, 460, 50);
}

/* The demo's three walkers: mirrored, phased and blended plays, a curve. */
static void test_demo_matches_recurrence(void **state)
{
	(void)state;
	for (size_t c = 0; c < 3; c++)
		matches_recurrence("choreos/walk.yaml", c, 110, 8);
}

/* A frame between two frames: p(f), h(f + t), c(f + t). */
static void test_sub_frame(void **state)
{
	(void)state;
	model *m = fixture_model(FIX "follow_long.yaml", NULL);
	const character *ch = &m->characters[0];
	path_runs *r = runs_of(ch);
	for (double f = 0; f < 380; f += 7) {
		double x = f + 0.375;
		int p = path_planted(r, f);
		assert_int_equal(path_planted(r, x), p);
		vec3 want = vec3_sub(
			vec3_add(path_at(ch, r, f),
				 turn(track_at(&ch->heading, f).x, contact(ch, f, p))),
			turn(track_at(&ch->heading, x).x, contact(ch, x, p)));
		vec3 got = path_at(ch, r, x);
		assert_near(got.x, want.x, 1e-9);
		assert_near(got.z, want.z, 1e-9);
	}
	path_runs_free(r);
	model_free(m);
}

/* |at + Y(h(0)) c_p(0)(0) + the changes' sum| over x and z at frame f: the
 * path's position with the planted contact's offset put back. */
static double reach_at(const character *ch, const path_runs *r, double f)
{
	vec3 p = vec3_add(path_at(ch, r, f), turn(track_at(&ch->heading, f).x,
						  contact(ch, f, path_planted(r, f))));
	return sqrt(p.x * p.x + p.z * p.z);
}

/* path_first_past against every frame walked: on follow_long (periodic
 * blocks and explicit ones) the first frame whose reach passes each limit
 * between two of the reaches met, up to two last frames, margin or not. */
static void test_first_past_matches_every_frame(void **state)
{
	(void)state;
	model *m = fixture_model(FIX "follow_long.yaml", NULL);
	const character *ch = &m->characters[0];
	path_runs *r = runs_of(ch);
	enum { FRAMES = 460 };
	static double reach[FRAMES];
	double lo = HUGE_VAL, hi = 0;
	for (int f = 0; f < FRAMES; f++) {
		reach[f] = reach_at(ch, r, f);
		lo = fmin(lo, reach[f]);
		hi = fmax(hi, reach[f]);
	}
	assert_true(hi - lo > 1); /* the walk goes somewhere */
	const double lasts[] = {FRAMES - 1, 150};
	for (int k = 0; k <= 40; k++) {
		double limit = lo + (hi - lo) * (k + 0.5) / 41;
		for (size_t j = 0; j < 2; j++) {
			double want = -1;
			for (int f = 0; f <= (int)lasts[j] && want < 0; f++)
				if (reach[f] > limit)
					want = f;
			assert_near(path_first_past(r, lasts[j], 0, limit), want, 0);
			assert_near(path_first_past(r, lasts[j], 0.25, limit + 0.25),
				    want, 0);
		}
	}
	assert_near(path_first_past(r, FRAMES - 1, 0, hi + 1e-6), -1, 0);
	assert_near(path_first_past(r, FRAMES - 1, 0, lo - 1e-6), 0, 0);
	path_runs_free(r);
	model_free(m);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_step_and_turn),
		cmocka_unit_test(test_heading_change_while_planted),
		cmocka_unit_test(test_tie_rule),
		cmocka_unit_test(test_tie_is_a_micron),
		cmocka_unit_test(test_random_access_matches_recurrence),
		cmocka_unit_test(test_demo_matches_recurrence),
		cmocka_unit_test(test_sub_frame),
		cmocka_unit_test(test_first_past_matches_every_frame),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
