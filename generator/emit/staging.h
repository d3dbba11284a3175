/*
 * staging: the model's include files copied into the output folder, each
 * through output_write_as (temporary name, then rename), so that
 * `cd DIR && povray +INAME_0037.pov` finds every file the frames include.
 */
#ifndef CHOREO_STAGING_H
#define CHOREO_STAGING_H

#include <stdbool.h>

#include "../model.h"

/* Copies the model's include files into the folder, each with its source's
 * permissions and no more than 0644. On failure *failed_name tells which. */
bool stage_includes(const char *folder, const model *m, const char **failed_name);

#endif
