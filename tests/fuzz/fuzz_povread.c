/*
 * libFuzzer entry for choreo diff's reader (choreo(1) "CHOREO DIFF"): the bytes are a
 * .pov file. A scene that reads is compared with itself (nothing may move) and
 * with an empty scene (everything is in one only).
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../../generator/diff/povcompare.h"
#include "../../generator/diff/povread.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	diag_list *d = diag_new();
	pov_scene *s = d ? pov_scene_read("fuzz.pov", (const char *)data, size, d) : NULL;
	pov_scene *none = d ? pov_scene_read("none.pov", "", 0, d) : NULL;
	pov_changes c = {NULL, 0, 0, 0};
	if (s && none) {
		if (pov_compare(s, s, 0, &c) && c.count != 0)
			abort();
		if (pov_compare(s, none, 0, &c) &&
		    c.count != s->bone_count + s->light_count + s->has_camera)
			abort();
	}
	pov_changes_free(&c);
	pov_scene_free(none);
	pov_scene_free(s);
	diag_free(d);
	return 0;
}
