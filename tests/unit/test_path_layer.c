/*
 * choreo(5) "A layer": a path that follows its contacts ("A path") measures them with
 * the layers applied. On tests/unit/fixtures/follow_layer.yaml, a character
 * whose replace layer (weight 1, every bone) plays stride_back over part of
 * its striding, inside the script and past its end, goes exactly where a
 * character goes that plays the same poses as its script: at every frame,
 * and far past the end.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "near.h"

#include "../../generator/base/diag.h"
#include "../../generator/eval/pose.h"
#include "../../generator/load/choreo.h"
#include "../../generator/model.h"

#include "fixture.h"

FIXTURE_GROUP("tests/unit/fixtures/follow_layer.yaml")

static size_t index_of(const char *name)
{
	return (size_t)(fixture_character(m, name) - m->characters);
}

static void same_path(const char *a, const char *b, double last)
{
	size_t i = index_of(a), j = index_of(b);
	bool moved = false;
	for (double f = 0; f <= last; f++) {
		vec3 x = path_at(&m->characters[i], p->paths[i], f);
		vec3 y = path_at(&m->characters[j], p->paths[j], f);
		assert_vec_near(x, y.x, y.y, y.z, 1e-9);
		moved |= fabs(x.x - path_at(&m->characters[i], p->paths[i], 0).x) > 0.1;
	}
	assert_true(moved); /* it walks: the test compares travel, not rest */
	double far = 1e6;
	vec3 x = path_at(&m->characters[i], p->paths[i], far);
	vec3 y = path_at(&m->characters[j], p->paths[j], far);
	assert_vec_near(x, y.x, y.y, y.z, 1e-9);
}

/* The layer over frames 40..47, inside the script, under a turning heading. */
static void layer_inside_the_script(void **state)
{
	(void)state;
	same_path("layered", "scripted", 130);
}

/* The layer over frames 118..125, past the script's end at 120. */
static void layer_past_the_script(void **state)
{
	(void)state;
	same_path("layered_tail", "scripted_tail", 140);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(layer_inside_the_script),
		cmocka_unit_test(layer_past_the_script),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
