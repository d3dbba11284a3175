/*
 * check: the checks of a choreography that evaluate its loaded model.
 *
 * load/ reads and validates what the files say; a check that needs a value
 * the model computes (a track at a frame) is made here, on the floor above
 * both load/ and eval/ (beside emit/, import/ and diff/), so that neither of
 * those two includes the other. check_load() is choreo_load() and then these
 * checks: it returns an owned model (model_free), or NULL after recording
 * every diagnostic in `d`, with a position, as choreo_load() does. It prints
 * nothing.
 */
#ifndef CHOREO_CHECK_CHECK_H
#define CHOREO_CHECK_CHECK_H

#include "../base/diag.h"
#include "../load/choreo.h"
#include "../model.h"

model *check_load(const char *path, const load_options *options, diag_list *d);

/* SPEC 7: a camera POV-Ray cannot aim, refused at each key (or the static
 * camera) where its location, look_at and sky are all given exactly: in
 * doubles, or once rounded to the 6 decimals the scene text writes. */
bool check_camera_aim(const model *m, diag_list *d);

#endif
