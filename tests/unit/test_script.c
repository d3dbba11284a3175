/*
 * script evaluation (choreo(5) "TIMING"): a frame to (entry, action time) over hand-built
 * prefix sums. Entry k covers [C_k, C_k + r_k (F_k + H_k)); inside a play at
 * u frames, a = u L / F_k while u < F_k, and L after; past the end the last
 * entry at L.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include <cmocka.h>

#include "near.h"

#include "../../generator/eval/script.h"

#define TOL 1e-12

static action walk = {.name = "walk", .length = 24};
static action walkend = {.name = "walkend", .length = 8};
static action walkstart = {.name = "walkstart", .length = 10};

static void expect(const script *s, double frame, const action *a, size_t entry,
		   double time)
{
	script_point p = script_at(s, frame);
	if (p.action != a || p.entry != entry || !(fabs(p.time - time) <= TOL)) {
		print_error("frame %.17g: action %s entry %zu time %.17g; "
			    "expected %s entry %zu time %.17g\n",
			    frame, p.action ? p.action->name : "NULL", p.entry, p.time,
			    a ? a->name : "NULL", entry, time);
		fail();
	}
}

/*
 * The thesis's table: walk 12/0, walkend 2/6, walkstart 2/0, walk 12/0,
 * walk 12/0. C = 0, 12, 20, 22, 34; the script covers 46 frames.
 */
static const action *const table_actions[] = {&walk, &walkend, &walkstart, &walk, &walk};
static const double table_frames[] = {12, 2, 2, 12, 12};
static const double table_span[] = {12, 8, 2, 12, 12};
static const double table_repeat[] = {1, 1, 1, 1, 1};
static const double table_start[] = {0, 12, 20, 22, 34};
static const double table_k[] = {1, 2, 3, 4, 5};
static const script table = {
	5,	     table_actions, table_frames, table_span, table_repeat,
	table_start, table_k,	    46,		  NULL};

static void thesis_frame_37(void **state)
{
	(void)state;
	/* the fifth entry at u = 3: a = 3 * 24 / 12 */
	expect(&table, 37, &walk, 4, 3.0 * 24 / 12);
	script_point p = script_at(&table, 37);
	assert_near(p.k, 5, TOL);
}

static void thesis_every_boundary(void **state)
{
	(void)state;
	expect(&table, 0, &walk, 0, 0);
	expect(&table, 1, &walk, 0, 2);
	expect(&table, 11, &walk, 0, 22); /* the last frame of entry 0 */
	expect(&table, 11.5, &walk, 0, 23);
	expect(&table, 12, &walkend, 1, 0); /* the first of entry 1 */
	expect(&table, 13, &walkend, 1, 4); /* 1 * 8 / 2 */
	expect(&table, 14, &walkend, 1, 8); /* u = F: the hold, at L */
	expect(&table, 17, &walkend, 1, 8);
	expect(&table, 19, &walkend, 1, 8); /* the last frame of the hold */
	expect(&table, 19.75, &walkend, 1, 8);
	expect(&table, 20, &walkstart, 2, 0);
	expect(&table, 21, &walkstart, 2, 5); /* 1 * 10 / 2 */
	expect(&table, 22, &walk, 3, 0);
	expect(&table, 33, &walk, 3, 22);
	expect(&table, 34, &walk, 4, 0);
	expect(&table, 36.5, &walk, 4, 5);
	expect(&table, 45, &walk, 4, 22); /* the last frame of the script */
	assert_near(script_at(&table, 12).k, 2, TOL);
	assert_near(script_at(&table, 21).k, 3, TOL);
}

static void past_the_end_keeps_the_last_pose(void **state)
{
	(void)state;
	expect(&table, 46, &walk, 4, 24);
	expect(&table, 47, &walk, 4, 24);
	expect(&table, 1e7, &walk, 4, 24);
}

static void empty_script_is_rest(void **state)
{
	(void)state;
	script empty = {0, NULL, NULL, NULL, NULL, NULL, NULL, 0, NULL};
	assert_null(script_at(&empty, 0).action);
	assert_null(script_at(&empty, 37).action);
}

/*
 * walk 12/2 three times (span 14: plays at 0, 14, 28), then walkend 2/0 at 42;
 * a last entry walkstart 4/1 twice at 44 and 49 (the script ends at 54).
 */
static const action *const rep_actions[] = {&walk, &walkend, &walkstart};
static const double rep_frames[] = {12, 2, 4};
static const double rep_span[] = {14, 2, 5};
static const double rep_repeat[] = {3, 1, 2};
static const double rep_start[] = {0, 42, 44};
static const double rep_k[] = {1, 1, 1};
static const script rep = {3,	      rep_actions, rep_frames, rep_span, rep_repeat,
			   rep_start, rep_k,	   54,	       NULL};

static void repeat_plays(void **state)
{
	(void)state;
	expect(&rep, 0, &walk, 0, 0);
	expect(&rep, 11, &walk, 0, 22);
	expect(&rep, 12, &walk, 0, 24); /* first play's hold */
	expect(&rep, 13, &walk, 0, 24);
	expect(&rep, 14, &walk, 0, 0); /* the second play starts over */
	expect(&rep, 17, &walk, 0, 6);
	expect(&rep, 25, &walk, 0, 22);
	expect(&rep, 26, &walk, 0, 24); /* second play's hold */
	expect(&rep, 27.5, &walk, 0, 24);
	expect(&rep, 28, &walk, 0, 0); /* the third play */
	expect(&rep, 33, &walk, 0, 10);
	expect(&rep, 40, &walk, 0, 24);
	expect(&rep, 41, &walk, 0, 24);
	expect(&rep, 42, &walkend, 1, 0);
	expect(&rep, 43, &walkend, 1, 4);
	expect(&rep, 44, &walkstart, 2, 0);
	expect(&rep, 46, &walkstart, 2, 5);
	expect(&rep, 48, &walkstart, 2, 10); /* hold */
	expect(&rep, 49, &walkstart, 2, 0);  /* its second play */
	expect(&rep, 52, &walkstart, 2, 7.5);
	expect(&rep, 53, &walkstart, 2, 10);
	expect(&rep, 54, &walkstart, 2, 10); /* past the end: at L */
	expect(&rep, 500, &walkstart, 2, 10);
}

/* One entry of one frame. */
static void span_of_one_frame(void **state)
{
	(void)state;
	static const action *const one_action[] = {&walkend};
	static const double one[] = {1}, zero[] = {0};
	script s = {1, one_action, one, one, one, zero, one, 1, NULL};
	expect(&s, 0, &walkend, 0, 0);
	expect(&s, 0.5, &walkend, 0, 4);
	expect(&s, 1, &walkend, 0, 8);
}

/* A million entries: the answer must not depend on where in the script. */
static void million_entries(void **state)
{
	(void)state;
	enum { N = 1000000 };
	const action **actions = malloc(N * sizeof(*actions));
	double *frames = malloc(N * sizeof(double));
	double *span = malloc(N * sizeof(double));
	double *repeat = malloc(N * sizeof(double));
	double *start = malloc(N * sizeof(double));
	double *k = malloc(N * sizeof(double));
	assert_true(actions && frames && span && repeat && start && k);
	/* every entry one frame: entry i is frame i */
	for (size_t i = 0; i < N; i++) {
		actions[i] = i % 2 ? &walkend : &walk;
		frames[i] = span[i] = repeat[i] = k[i] = 1;
		start[i] = (double)i;
	}
	script s = {N, actions, frames, span, repeat, start, k, N, NULL};
	expect(&s, 999999, &walkend, 999999, 0);
	expect(&s, 999998.5, &walk, 999998, 12);
	expect(&s, 500000, &walk, 500000, 0);
	expect(&s, 1, &walkend, 1, 0);
	expect(&s, 0, &walk, 0, 0);
	expect(&s, 1000000, &walkend, 999999, 8);
	/* spans 1..4 frames with holds: F = 1 + i % 3, H = i % 2 */
	double total = 0;
	for (size_t i = 0; i < N; i++) {
		frames[i] = (double)(1 + i % 3);
		span[i] = frames[i] + (double)(i % 2);
		start[i] = total;
		total += span[i];
	}
	s.total = total;
	const size_t probes[] = {0, 1, 2, 3, 4, 5, 777777, 999998, 999999};
	for (size_t j = 0; j < sizeof(probes) / sizeof(probes[0]); j++) {
		size_t i = probes[j];
		double L = actions[i]->length;
		expect(&s, start[i], actions[i], i, 0);
		expect(&s, start[i] + 0.5, actions[i], i, 0.5 * L / frames[i]);
		expect(&s, start[i] + span[i] - 0.25, actions[i], i,
		       span[i] - 0.25 < frames[i] ? (span[i] - 0.25) * L / frames[i] : L);
	}
	for (size_t i = 0; i < N; i += 1009)
		expect(&s, start[i] + 0.5, actions[i], i,
		       0.5 * actions[i]->length / frames[i]);
	free(actions);
	free(frames);
	free(span);
	free(repeat);
	free(start);
	free(k);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(thesis_frame_37),
		cmocka_unit_test(thesis_every_boundary),
		cmocka_unit_test(past_the_end_keeps_the_last_pose),
		cmocka_unit_test(empty_script_is_rest),
		cmocka_unit_test(repeat_plays),
		cmocka_unit_test(span_of_one_frame),
		cmocka_unit_test(million_entries),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
