/*
 * model: the immutable result of loading a choreography.
 *
 * choreo_load() (load/choreo.h) returns an owned model; model_free() releases it
 * at once (it takes NULL). Every pointer inside is borrowed from the model's
 * arena and lives exactly as long as the model. Nothing here changes after
 * loading: evaluating a frame (eval/) only reads it.
 *
 * Indices instead of pointers where order matters: bones are flat arrays in
 * depth-first order, parents first, so one forward loop poses a figure.
 */
#ifndef CHOREO_MODEL_H
#define CHOREO_MODEL_H

#include <stdbool.h>
#include <stddef.h>

#include "base/arena.h"
#include "base/diag.h"
#include "base/xform.h"

/*
 * The animated channels of a bone, in the order of this enum. A bone's action
 * rotation is up to ROTATIONS_MAX triples (choreo(5) "A SubAction"), each angle a
 * channel: the first triple is CH_ROLL, CH_TILT, CH_SWIVEL, the others follow the scale.
 */
enum channel {
	CH_ROLL,
	CH_TILT,
	CH_SWIVEL,
	CH_TX,
	CH_TY,
	CH_TZ,
	CH_SX,
	CH_SY,
	CH_SZ,
	CH_ROLL2,
	CH_TILT2,
	CH_SWIVEL2,
	CH_ROLL3,
	CH_TILT3,
	CH_SWIVEL3,
	CH_COUNT
};

enum { ROTATIONS_MAX = 3 };

/* The channel of angle 0 (roll), 1 (tilt) or 2 (swivel) of a triple 0..2. */
static inline int channel_angle(int triple, int angle)
{
	return triple == 0 ? CH_ROLL + angle : CH_ROLL2 + 3 * (triple - 1) + angle;
}

/* Rest values: rotations and translation 0, scale 1. */
extern const double channel_rest[CH_COUNT];

/* The whole action rotation of a bone's channels: its triples in order. */
quat channels_rotation(const double ch[CH_COUNT]);

typedef struct {
	const char *name;
	size_t role_count;
	const char *const *roles; /* depth-first, parents first */
	const int *role_parent;	  /* -1 for the root role */
	/* Per role, its mirror partner (itself when unpaired); NULL when the
	 * class names no mirror pairs and cannot play mirrored (choreo(5)
	 * "CLASS FILES"). */
	const int *mirror_of;
} klass;

/*
 * How a segment moves in time: u in [0, 1] to u' (eval/ease.h). Both ends are
 * given so that an ease can start and stop differently; one number e of the
 * files is {e, e}.
 */
typedef struct {
	double in, out; /* 0 linear .. 1 fully eased */
} easing;

/* One SubAction, resolved: where it starts and what it moves from and to. */
typedef struct {
	double start;  /* s_i, action time the entry begins */
	double frames; /* between frames; 0 is a jump */
	double hold;
	easing ease;
	double from[CH_COUNT]; /* every channel at the end of the entry before */
	double to[CH_COUNT];   /* every channel's target (kept if not given) */
	/* slerp actions: the whole rotation at both ends, to_q on the shorter
	 * arc from from_q (quat_dot >= 0) */
	quat from_q, to_q;
} subaction;

typedef struct {
	const subaction *entries;
	size_t count; /* 0: the role stays at rest */
} subaction_list;

typedef struct {
	const char *name;
	const klass *klass;
	double reference; /* patriarch length it was made for; 0: no scaling */
	double length;	  /* L, in action frames */
	vec3 advance;
	const subaction_list *by_role; /* klass->role_count lists */
	bool cyclic;
	bool slerp; /* interpolate: slerp (choreo(5) "ACTION FILES"); else euler */
} action;

/* How a bone or a prop is drawn: its shape and its texture or colour. */
typedef struct {
	const char *shape;   /* POV-Ray identifier */
	const char *texture; /* POV-Ray identifier, or NULL for color/finish */
	vec3 color;
	double diffuse, specular;
	bool finish_given; /* with texture: diffuse or specular written */
} surface;

typedef struct {
	const char *name;
	int role;   /* index into the figure's class roles */
	int parent; /* index into the figure's bones; -1 for the patriarch */
	vec3 position, extent;
	double radius_x, radius_z; /* half-widths along the bone's own x and z */
	vec3 rest[ROTATIONS_MAX];  /* roll, tilt, swivel triples in degrees */
	affine to_bone;		   /* shape space to bone space: scale, then align */
	affine rest_matrix;	   /* the rest orientation as a rotation */
	bool rest_is_identity;
	surface look;
	bool visible;
} bone;

typedef struct {
	const char *name;
	const klass *klass;
	const bone *bones; /* depth-first, parents first */
	size_t bone_count;
	double patriarch_length; /* |extent| of bones[0] */
	int ordinal;		 /* 0, 1, 2 ... in the order figures were loaded */
} figure;

/* How a script entry plays its action (choreo(5) "A script entry"); every play of a
 * repeated entry has them. All false and 0: the action as it is. */
typedef struct {
	bool mirror;
	bool reverse;
	double phase; /* [0, 1), cyclic actions only */
	double blend; /* frames, at most the entry's span */
	bool clipped; /* clip: [clip_from, clip_to], 0 <= from < to <= L */
	double clip_from, clip_to;
} play_options;

/*
 * A script as prefix sums over its entries as written: entry k plays its
 * action repeat[k] times in a row, each play span[k] = F_k + H_k frames long,
 * covering [start[k], start[k] + repeat[k] * span[k]). Repeats are not
 * expanded, so a long repeat costs nothing.
 */
typedef struct {
	size_t count;
	const action *const *actions;
	const double *frames;	     /* F_k */
	const double *span;	     /* F_k + H_k, at least 1 */
	const double *repeat;	     /* r_k, at least 1 */
	const double *start;	     /* C_k */
	const double *k;	     /* translation factor for the entry's action */
	double total;		     /* the frames the whole script covers */
	const play_options *options; /* per entry; NULL: none anywhere */
} script;

/* One figure inside a character: its own script. */
typedef struct {
	const figure *figure;
	script script;
} figure_part;

typedef struct {
	const bone *bone;
	int parent; /* index into the character's bones; -1: the character frame */
	int part;   /* the figure_part whose script poses it */
	bool drawn; /* visible, nonzero extent, not replaced by a substitute */
} character_bone;

/*
 * What a camera key's point follows (choreo(5) "A tracking target"): a character's path
 * position (bone -1) or the end of one of its bones, the image of the end of the
 * bone's extent. `world` is that bone's index among the bones of every
 * character in order (a pose's world array).
 */
typedef struct {
	size_t character; /* index into model->characters */
	long bone;	  /* index into the character's bones; -1: its path position */
	size_t world;
} track_target;

/* A keyed field: before the first key its value, after the last the last. */
typedef struct {
	double frame;
	easing ease; /* of the segment that ends at this key */
	vec3 value;  /* scalars use .x; with a target, the offset added to its point */
	const track_target *target; /* NULL: the value itself */
} track_key;

/* Between keys: straight lines, or with `spline` the curve of choreo(5) "TIMING"
 * through the keys' values (eval/track.h), held inside [lo, hi] (the field's
 * range), which the curve could leave. */
typedef struct {
	const track_key *keys;
	size_t count; /* at least 1 */
	bool spline;
	double lo, hi;
} track;

/*
 * A path that follows contacts (choreo(5) "A path"): the bones of the character's own
 * figure whose ends are its contact points, in `follow` order, and the chain
 * that poses them: those bones and their ancestors, parents first.
 */
typedef struct {
	size_t count;	     /* 0: a keyed path, not followed */
	const int *contacts; /* per contact: its index into chain */
	size_t chain_count;
	const int *chain;	 /* indices into the character's bones, ascending */
	const int *chain_parent; /* index into chain; -1: the character frame */
	diag_pos at;		 /* where `follow` was written (check/check.h) */
} follow_list;

/*
 * A layer (choreo(5) "A layer"): a script played over some bones of one figure, mixed
 * into their motion after the figure's own script and the layers listed
 * before it. Its script's frame 0 is the choreography's frame `start`.
 */
typedef enum { LAYER_REPLACE, LAYER_ADD } layer_mode;

typedef struct {
	layer_mode mode;
	double start;
	script script;	      /* for the layer's figure */
	track weight;	      /* .x, each in [0, 1]; never a spline */
	const figure *figure; /* the parts it drives: those of this figure */
	const bool *roles;    /* per role of its class: in the mask (the roles
			     * named, with their descendants) */
	bool on_follow;	      /* drives a bone of the follow chain */
} layer;

/* Whether layer ly drives bone cb of the character whose parts are `parts`. */
static inline bool layer_drives(const layer *ly, const character_bone *cb,
				const figure_part *parts)
{
	return parts[cb->part].figure == ly->figure && ly->roles[cb->bone->role];
}

typedef struct {
	const layer *items;
	size_t count;
} layer_list;

/*
 * A pin (choreo(5) "A pin"), resolved: bones are indices into the character's bones,
 * each with the end of its subtree (one past its last descendant: the bones
 * are depth-first, so a bone's descendants follow it). Two-bone: `bone` is B,
 * `parent` A. Aim: `bone` turns so that `aim` (in its own space) points at
 * the target. Tracks: target and pole points (their keys may track a bone,
 * as a camera's), weight in .x.
 */
typedef struct {
	bool aims;
	vec3 aim;
	size_t bone, bone_end;
	size_t parent, parent_end; /* two-bone only */
	bool keep;		   /* used by two-bone pins only */
	bool has_pole;
	track target, pole, weight;
} pin;

typedef struct {
	const char *bone;   /* the replaced bone */
	const char *figure; /* the substitute */
	const char *parent_figure;
} substitution;

typedef struct {
	const char *name;
	const figure_part *parts; /* parts[0] is the character's own figure */
	size_t part_count;
	const character_bone *bones; /* depth-first, substitutes where they stand */
	size_t bone_count;
	size_t drawn_count;
	const substitution *substitutions;
	size_t substitution_count;
	bool substitute;   /* substitution was on for it */
	track at, heading; /* with follow, `at` has one key: the start */
	follow_list follow;
	layer_list layers;
	const pin *pins; /* applied in order after the pose (and the layers) */
	size_t pin_count;
} character;

/* A light (choreo(5) "A light"): a point light, a spotlight (point_at given), an area
 * light (area given), or a spotlight with an area. */
typedef struct {
	const char *name; /* may be NULL */
	track location, color;
	bool spot;				    /* some key gives point_at */
	track point_at, radius, falloff, tightness; /* degrees for the angles */
	/* a spotlight's: per key of radius, falloff, location and point_at,
	 * where its value was written (the light's own place for a default),
	 * for check/check.h */
	const diag_pos *radius_at, *falloff_at, *location_at, *point_at_at;
	bool area;	 /* some key gives area */
	track area_size; /* width in .x, height in .y, metres */
	int samples[2];	 /* the panel's lights along width and height */
} light;

/* Where a key (or a static field) was written: its frame and the position of
 * its mapping, for the checks made on the loaded model (check/check.h). */
typedef struct {
	double frame;
	diag_pos at;
} key_place;

typedef struct {
	track location, look_at, sky;
	track fov;		 /* angle in degrees, or focal length in mm */
	bool focal;		 /* fov holds focal lengths */
	const key_place *places; /* every key as written, or the static camera */
	size_t place_count;
} camera;

/*
 * An attach entry of a prop (choreo(5) "An attach entry"): from `frame` on, the prop
 * rides the target's bone (bone -1: the character's path frame), or, without `rides`,
 * stays where it is.
 */
typedef struct {
	double frame;
	bool rides;
	track_target target;
	diag_pos at; /* where the entry was written (check/check.h) */
} attach_entry;

/* A prop (choreo(5) "A prop"): a shape with its own keyed place (scale, the rotation
 * triples, at) and attach entries, frames strictly increasing. */
typedef struct {
	const char *name;
	surface look;
	track at, scale, rotate[ROTATIONS_MAX]; /* a triple: roll, tilt, swivel */
	const attach_entry *attach;
	size_t attach_count;
	diag_pos where; /* where the prop was written (check/check.h) */
} prop;

/* An include file: read from `path` at load, copied into the output folder. */
typedef struct {
	const char *name; /* a plain file name */
	const char *path;
	const char *text;
	size_t length;
	unsigned mode;	      /* the source's permission bits */
	bool declares_shapes; /* declares a shape some bone uses */
} include_file;

typedef struct {
	arena *arena;
	const char *name;     /* the choreography: key */
	const char *basename; /* the file's base name, for frame names */
	double fps;
	long frames;
	int width, height;
	vec3 background;
	int blur_samples;    /* choreo(5) "motion_blur": samples a frame; 0: none */
	double blur_shutter; /* the open shutter, a fraction of a frame */
	const include_file *includes; /* choreo_shapes.inc first */
	size_t include_count;
	camera camera;
	const light *lights;
	size_t light_count;
	const character *characters;
	size_t character_count;
	size_t drawn_count; /* over all characters */
	size_t bone_count;  /* over all characters */
	const prop *props;
	size_t prop_count;
} model;

void model_free(model *m);

#endif
