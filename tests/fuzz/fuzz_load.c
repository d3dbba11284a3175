/*
 * libFuzzer entry: the bytes are a choreography file beside the examples'
 * library (tests/fuzz/work/library -> choreos/library). A model that loads is
 * posed and written at its first and last frame, as text and as poses.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "../../generator/check/check.h"
#include "../../generator/emit/povtext.h"
#include "../../generator/eval/pose.h"
#include "../../generator/load/choreo.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const char input_path[] = "tests/fuzz/work/input.yaml";

static void exercise(const model *m)
{
	pose *p = pose_new(m);
	povtext *w = povtext_new(m, NULL);
	textbuf text = {0};
	long frames[2] = {0, m->frames - 1};
	for (int i = 0; p && w && i < 2; i++) {
		pose_frame(p, (double)frames[i]);
		povtext_frame(w, &text, p, frames[i]);
		povtext_poses(w, &text, p, frames[i]);
	}
	textbuf_free(&text);
	povtext_free(w);
	pose_free(p);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	FILE *f = fopen(input_path, "wb");
	if (!f)
		abort();
	fwrite(data, 1, size, f);
	fclose(f);
	load_options o = {.shapes_folder = "shapes"};
	diag_list *d = diag_new();
	model *m = check_load(input_path, &o, NULL, d);
	if (m)
		exercise(m);
	model_free(m);
	diag_free(d);
	return 0;
}
