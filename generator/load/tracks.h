/*
 * tracks: animated fields read from YAML (camera, lights, paths; choreo(5)
 * "Animated values").
 *
 * Internal to load/. A thing is either static (its fields directly) or has
 * `keys:`, a list of mappings each with `frame`, `ease` and any of the fields.
 * Each field becomes its own track from the keys that give it. Beside the
 * fields or `keys:`, `interpolate: linear` (the default) or `spline`
 * sets every field's track (a weight stays linear: its caller clears its
 * track's `spline`). Tracks are allocated from l->out.
 */
#ifndef CHOREO_TRACKS_H
#define CHOREO_TRACKS_H

#include "../base/limits.h"
#include "loader.h"

typedef struct {
	const char *name;
	int dims;	/* 1 (stored in .x), 2 (.x, .y: positive) or 3 */
	bool required;	/* some key must give it */
	vec3 fallback;	/* when no key gives it */
	double lo, hi;	/* every component's range */
	bool trackable; /* a key may give {character, bone, offset} instead */
} field_spec;

/* A field of three numbers anywhere in the world (each within the scene
 * text's magnitude, base/limits.h), <x, y, z> when no key gives it. */
#define VECTOR_FIELD(name, required, x, y, z, trackable)                               \
	{                                                                              \
		(name), 3, (required), {(x), (y), (z)}, -MAX_MAGNITUDE, MAX_MAGNITUDE, \
			(trackable)                                                    \
	}

/*
 * Reads `n` (a mapping described as `what`) with `count` fields into out[i];
 * `other_keys` (NULL-terminated, may be NULL) are allowed beside the fields
 * or beside `keys:` and left to the caller. given[i] tells whether any key gave
 * field i (may be NULL).
 */
bool read_tracks(loader *l, const ynode *n, const char *what, const field_spec *fields,
		 size_t count, const char *const *other_keys, track *out, bool *given);

/* The same for a thing that is always linear (a layer's weight): no
 * `interpolate` key. */
bool read_linear_tracks(loader *l, const ynode *n, const char *what,
			const field_spec *fields, size_t count,
			const char *const *other_keys, track *out, bool *given);

/*
 * read_tracks with some fields read otherwise: readers[i] (NULL: the
 * field's dims numbers in [lo, hi]) reads field i's value from its node.
 * Fields of one name, next to each other, read the same node, each reader
 * its own part of it (a prop's rotate: three triples).
 */
typedef bool (*field_reader)(loader *l, const ynode *n, vec3 *out);
bool read_tracks_by(loader *l, const ynode *n, const char *what, const field_spec *fields,
		    const field_reader *readers, size_t count,
		    const char *const *other_keys, track *out, bool *given);

/*
 * A trackable field's value given as a mapping `{character: C, bone: B,
 * offset: [x, y, z]}` (choreo(5) "A tracking target") is checked here (`character`
 * required, `offset` default [0, 0, 0] stored as the key's value) and its key gets a
 * target to fill: resolve_camera_tracking (tracking.h) resolves the names
 * once the characters are loaded.
 */
bool is_tracked(const ynode *value);

/* The last key frame of a track. */
double track_last_frame(const track *t);

#endif
