/*
 * check: the checks of a choreography that evaluate its loaded model.
 *
 * load/ reads and validates what the files say; a check that needs a value
 * the model computes (a track at a frame) is made here, on the floor above
 * both load/ and eval/ (beside emit/, import/ and diff/), so that neither of
 * those two includes the other. check_load() is choreo_load() and then these
 * checks over `frames` (check_frames_written): it returns an owned model
 * (model_free), or NULL after recording
 * every diagnostic in `d`, with a position, as choreo_load() does. It prints
 * nothing.
 */
#ifndef CHOREO_CHECK_CHECK_H
#define CHOREO_CHECK_CHECK_H

#include "../base/diag.h"
#include "../base/frames.h"
#include "../load/choreo.h"
#include "../model.h"

model *check_load(const char *path, const load_options *options, const frame_list *frames,
		  diag_list *d);

/* choreo(5) "The camera": a camera POV-Ray cannot aim, refused at each key (or the static
 * camera) where its location, look_at and sky are all given exactly: in
 * doubles, or once rounded to the 6 decimals the scene text writes. */
bool check_camera_aim(const model *m, diag_list *d);

/* choreo(5) "A light": a spotlight's radius at most its falloff, and its point_at
 * apart from its location (in doubles and as written), at every key of either
 * where both are fixed (track_exact_at), refused at the key that breaks it
 * (between keys the cone is clamped as it is posed). */
bool check_spot_angles(const model *m, diag_list *d);

/*
 * What the run refuses part-way through, found before anything is written:
 * over the frames of `frames` below the choreography's length (NULL or none:
 * every frame), the camera as each frame poses it (its numbers within
 * MAX_MAGNITUDE, and aimed as check_camera_aim asks), each path that
 * follows contacts within MAX_MAGNITUDE up to the last of those frames, and
 * each prop's matrix within MAX_MAGNITUDE at each of those frames (and
 * motion blur samples), refused at the attach entry in force (or the prop).
 * Cheap where it can be: a span between camera keys that track nothing and
 * are no spline is cleared by a bound on how far its values move (each
 * frame posed only when the bound fails; a spline's frames are posed, the
 * camera alone), a tracked key's frames pose only the points it tracks,
 * and a followed path is bounded from its runs (eval/path.h); a prop's own
 * place is cleared by its scale's bound, a held prop posed once, a riding
 * one at each frame with only the bone or path frame it rides
 * (pose_props_alone); so the check does not pose every frame. A path the
 * bound refuses may stay, by the size of its body, just inside the limit.
 */
bool check_frames_written(const model *m, const frame_list *frames, diag_list *d);

#endif
