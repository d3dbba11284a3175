/*
 * path: a character's position at a frame (choreo(5) "A path").
 *
 * A keyed path is its `at` track. A path that follows contacts is measured
 * from the figure's own contacts: with p(f) the planted contact and h(f) the
 * heading,
 *
 *     P(x) = at + Y(h(0)) c_p(0)(0) + sum over frames s in (0, floor x]
 *            where p changes of Y(h(s)) (c_p(s)(s) - c_p(s-1)(s))
 *            - Y(h(x)) c_p(floor x)(x),
 *
 * which is the rule of choreo(5) "A path" summed run by run (a run of one planted
 * contact telescopes to its ends), on x and z; y is at's. path_runs_new()
 * finds the frames where p changes once, walking the script's entries: each
 * distinct play of an entry is sampled once and its changes kept per incoming
 * contact; the changes are kept as prefix sums, those of a repeated play under
 * a heading that stays the same as one periodic block. A layer over a bone
 * of the chain (layer.h) moves the contacts too: the plays it overlaps are
 * sampled where they play, each on its own, and the frames it plays past the
 * script's end are walked after it, so building costs work in proportion to
 * those layers' spans. path_at() is then O(log) in the script's length,
 * whatever the frame.
 *
 * path_runs_new() returns an owned table (NULL when out of memory) that
 * borrows the character; path_runs_free() takes NULL. path_at() is pure.
 */
#ifndef CHOREO_EVAL_PATH_H
#define CHOREO_EVAL_PATH_H

#include "../model.h"

typedef struct path_runs path_runs;

/* For a character whose path follows contacts (ch->follow.count > 0). */
path_runs *path_runs_new(const character *ch);
void path_runs_free(path_runs *runs);

/* The path's position; runs is NULL for a keyed path. */
vec3 path_at(const character *ch, const path_runs *runs, double frame);

/*
 * A bound on how far a followed path goes, from its runs: the first whole
 * frame f <= last at which |origin + changes' sum| over x and z, plus
 * `margin`, passes `limit` (the position P(f) is within |c_p(f)| of that
 * point, the planted contact's distance from the character's origin, and y is
 * at's). The sum only moves at a change, and within a periodic block its size
 * at the same point of each play is convex in the play, so a block costs its
 * play's changes times a binary search over its plays. -1 when no such frame.
 */
double path_first_past(const path_runs *runs, double last, double margin, double limit);

/* The planted contact p(floor frame), an index into ch->follow. */
int path_planted(const path_runs *runs, double frame);

#endif
