/*
 * The layers rows of make bench, in one process so that loading does not
 * count: the CPU time of a frame (its pose and its scene text) of choreography
 * A against B, frames FIRST..LAST of each in turn, ROUNDS times interleaved,
 * the fastest round of each kept.
 *
 *   layers A.yaml B.yaml FIRST LAST ROUNDS SHAPES
 *
 * Prints "A_S B_S" (seconds a frame) or exits 3 when a file does not load.
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "../../generator/base/diag.h"
#include "../../generator/emit/povtext.h"
#include "../../generator/eval/pose.h"
#include "../../generator/load/choreo.h"

typedef struct {
	model *m;
	pose *p;
	povtext *w;
} run;

static int open_run(const char *path, const char *shapes, run *r)
{
	diag_list *d = diag_new();
	load_options o = {NULL, 0, shapes, false};
	r->m = d ? choreo_load(path, &o, d) : NULL;
	if (d && !r->m)
		diag_print(d, stderr);
	diag_free(d);
	r->p = r->m ? pose_new(r->m) : NULL;
	r->w = r->m ? povtext_new(r->m, NULL) : NULL;
	return r->p && r->w ? 0 : -1;
}

static double cpu_now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
	return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

/* Seconds of CPU a frame over first..last. */
static double frames(run *r, textbuf *b, long first, long last)
{
	double s = cpu_now();
	for (long f = first; f <= last; f++) {
		pose_frame(r->p, (double)f);
		if (!povtext_frame(r->w, b, r->p, f))
			exit(3);
	}
	return (cpu_now() - s) / (double)(last - first + 1);
}

int main(int argc, char **argv)
{
	if (argc != 7) {
		fprintf(stderr, "usage: layers A.yaml B.yaml FIRST LAST ROUNDS SHAPES\n");
		return 2;
	}
	run a, b;
	if (open_run(argv[1], argv[6], &a) || open_run(argv[2], argv[6], &b))
		return 3;
	long first = atol(argv[3]), last = atol(argv[4]);
	int rounds = atoi(argv[5]);
	textbuf text = {0};
	double best_a = 1e300, best_b = 1e300;
	for (int i = 0; i < rounds; i++) {
		double ta = frames(&a, &text, first, last);
		double tb = frames(&b, &text, first, last);
		best_a = ta < best_a ? ta : best_a;
		best_b = tb < best_b ? tb : best_b;
	}
	printf("%.9g %.9g\n", best_a, best_b);
	textbuf_free(&text);
	return 0;
}
