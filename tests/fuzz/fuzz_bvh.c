/*
 * libFuzzer entry for choreo import (choreo(1) "CHOREO IMPORT"): the bytes are a BVH
 * file. A take that reads is planned and its four YAML texts are made in memory, as
 * `choreo import` would write them (in place too, when it has contacts).
 */
#include <stdint.h>
#include <string.h>

#include "../../generator/import/bvh.h"
#include "../../generator/import/plan.h"
#include "../../generator/import/write.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	diag_list *d = diag_new();
	bvh *take = bvh_parse("fuzz.bvh", (const char *)data, size, 1, d);
	import_plan *p = take ? import_plan_make("fuzz.bvh", take, 1, d) : NULL;
	for (int in_place = 0; p && in_place < 2; in_place++) {
		import_settings s = {"take", "take", 24, 1, in_place, {0, 0}};
		if (in_place &&
		    !import_default_contacts(p, &s.contacts[0], &s.contacts[1]))
			break;
		import_texts t;
		memset(&t, 0, sizeof(t));
		import_texts_make(p, &s, &t);
		import_texts_free(&t);
	}
	import_plan_free(p);
	bvh_free(take);
	diag_free(d);
	return 0;
}
