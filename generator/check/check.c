#include "check.h"

#include <assert.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../base/arena.h"
#include "../base/frames.h"
#include "../base/limits.h"
#include "../base/numfmt.h"
#include "../eval/path.h"
#include "../eval/pose.h"
#include "../eval/search.h"
#include "../eval/shutter.h"
#include "../eval/track.h"
#include "../load/reach.h"

/* v as the scene text writes it: each coordinate rounded to 6 decimals. */
static vec3 as_written(vec3 v)
{
	double c[3] = {v.x, v.y, v.z};
	for (int i = 0; i < 3; i++) {
		char text[NUMFMT_MAX];
		size_t n = numfmt(text, c[i]);
		size_t read = numread(text, n, &c[i]);
		assert(read == n); /* numread reads what numfmt writes */
		(void)read;
	}
	return vec3_make(c[0], c[1], c[2]);
}

/* Why a camera cannot aim, in doubles or as its text is written; NULL: it can. */
static const char *aim_degeneracy(vec3 location, vec3 look_at, vec3 sky)
{
	const char *why = camera_degeneracy(location, look_at, sky);
	return why ? why
		   : camera_degeneracy(as_written(location), as_written(look_at),
				       as_written(sky));
}

bool check_camera_aim(const model *m, diag_list *d)
{
	const camera *c = &m->camera;
	assert(c->place_count >= 1 && c->places);
	for (size_t i = 0; i < c->place_count; i++) {
		double frame = c->places[i].frame;
		vec3 location, look_at, sky;
		if (!track_exact_at(&c->location, frame, &location) ||
		    !track_exact_at(&c->look_at, frame, &look_at) ||
		    !track_exact_at(&c->sky, frame, &sky))
			continue;
		const char *why = aim_degeneracy(location, look_at, sky);
		if (why) {
			diag_error(d, c->places[i].at, "the camera cannot aim: %s", why);
			return false;
		}
	}
	return true;
}

/* Two of a light's tracks at a key of either, where both are fixed there:
 * their values and the key's place (where it was written). */
typedef struct {
	vec3 a, b;
	const diag_pos *at;
} key_pair;

/*
 * The first key of either track, in frame order, at which both are fixed and
 * fault(a, b) holds: true with *out filled in; false when there is none.
 * a_at and b_at are the tracks' key places (light's radius_at and the like).
 */
static bool first_pair_fault(const track *a, const diag_pos *a_at, const track *b,
			     const diag_pos *b_at, bool (*fault)(vec3 a, vec3 b),
			     key_pair *out)
{
	size_t ai = 0, bi = 0;
	while (ai < a->count || bi < b->count) {
		bool a_next = bi == b->count ||
			      (ai < a->count && a->keys[ai].frame <= b->keys[bi].frame);
		double frame = a_next ? a->keys[ai].frame : b->keys[bi].frame;
		out->at = a_next ? &a_at[ai++] : &b_at[bi++];
		if (track_exact_at(a, frame, &out->a) &&
		    track_exact_at(b, frame, &out->b) && fault(out->a, out->b))
			return true;
	}
	return false;
}

static bool radius_past_falloff(vec3 radius, vec3 falloff)
{
	return radius.x > falloff.x;
}

/* The same point as the scene text writes them. */
static bool same_written(vec3 location, vec3 point_at)
{
	vec3 lw = as_written(location), pw = as_written(point_at);
	return lw.x == pw.x && lw.y == pw.y && lw.z == pw.z;
}

/* radius <= falloff at every key of either where both are fixed; the
 * message points at the radius or falloff key that breaks it. */
static bool check_light_cone(const light *li, diag_list *d)
{
	key_pair k;
	if (!first_pair_fault(&li->radius, li->radius_at, &li->falloff, li->falloff_at,
			      radius_past_falloff, &k))
		return true;
	diag_error(d, *k.at, "a spotlight's radius (%g) must not exceed its falloff (%g)",
		   k.a.x, k.b.x);
	return false;
}

/* A spotlight aims from its location to its point_at: the two apart at every
 * key of either where both are fixed, in doubles and as the scene text
 * writes them; the message points at the key that brings them together. */
static bool check_light_aim(const light *li, diag_list *d)
{
	key_pair k;
	if (!first_pair_fault(&li->location, li->location_at, &li->point_at,
			      li->point_at_at, same_written, &k))
		return true;
	diag_error(d, *k.at, "a spotlight cannot aim: its point_at is its location");
	return false;
}

bool check_spot_angles(const model *m, diag_list *d)
{
	for (size_t i = 0; i < m->light_count; i++)
		if (m->lights[i].spot && (!check_light_cone(&m->lights[i], d) ||
					  !check_light_aim(&m->lights[i], d)))
			return false;
	return true;
}

/* --- the frames a run writes ----------------------------------------------- */

/* A camera value the scene text cannot hold (choreo(5) "LIMITS"), or NULL. */
static bool camera_writable(const camera_pose *c, double *bad)
{
	double all[] = {c->location.x, c->location.y, c->location.z, c->look_at.x,
			c->look_at.y,  c->look_at.z,  c->sky.x,	     c->sky.y,
			c->sky.z,      c->angle};
	for (size_t i = 0; i < sizeof(all) / sizeof(*all); i++) {
		if (!(fabs(all[i]) <= MAX_MAGNITUDE)) {
			*bad = all[i];
			return false;
		}
	}
	return true;
}

/* The camera key in force at `frame`: the last written at or before it. */
static const key_place *place_at(const camera *c, double frame)
{
	size_t n = search_at_or_before(&c->places[0].frame, c->place_count,
				       sizeof(c->places[0]), frame);
	return &c->places[n ? n - 1 : 0];
}

/* Why the camera posed at `time` cannot be written, into *bad (the number)
 * and the returned words; NULL: it can. */
static const char *camera_fault(pose *p, double time, double *bad)
{
	pose_camera_alone(p, time);
	const camera_pose *cp = &p->camera;
	if (!camera_writable(cp, bad))
		return "reaches";
	return aim_degeneracy(cp->location, cp->look_at, cp->sky);
}

/* When a fault is met, for its message: "frame 37", or for sample j (0 or
 * more) of its motion blur "frame 37 (its motion blur sample at 36.75)". */
enum { WHEN_MAX = 96 };
static void say_when(char when[WHEN_MAX], long frame, int j, double time)
{
	if (j < 0)
		snprintf(when, WHEN_MAX, "frame %ld", frame);
	else
		snprintf(when, WHEN_MAX, "frame %ld (its motion blur sample at %g)",
			 frame, time);
}

/* The camera at frame `frame` (and at each of its motion blur samples),
 * refused as the run would refuse it. */
static bool camera_frame_sound(pose *p, long frame, diag_list *d)
{
	const model *m = p->model;
	int samples = m->blur_samples >= 2 ? m->blur_samples : 0;
	for (int j = -1; j < samples; j++) {
		double time = j < 0 ? (double)frame : shutter_sample_time(m, frame, j);
		double bad = 0;
		const char *why = camera_fault(p, time, &bad);
		if (!why)
			continue;
		char when[WHEN_MAX];
		say_when(when, frame, j, time);
		diag_pos at = place_at(&m->camera, time)->at;
		if (strcmp(why, "reaches") == 0)
			diag_error(d, at,
				   "%s: the camera reaches %g, past the " LIMIT_TEXT(
					   MAX_MAGNITUDE) " that scene text can hold",
				   when, bad);
		else
			diag_error(d, at, "%s: the camera cannot aim: %s", when, why);
		return false;
	}
	return true;
}

/* Whether t moves along straight segments between frames a and b: no
 * spline (a curve can swing past its keys), and no key whose point is used
 * there tracks. */
static bool straight_between(const track *t, double a, double b)
{
	if (t->spline)
		return false;
	size_t lo = search_at_or_before(&t->keys[0].frame, t->count, sizeof(t->keys[0]),
					a);
	size_t hi = search_at_or_before(&t->keys[0].frame, t->count, sizeof(t->keys[0]),
					b);
	for (size_t i = lo ? lo - 1 : 0; i <= hi && i < t->count; i++)
		if (t->keys[i].target)
			return false;
	return true;
}

/* How far the numbers numfmt writes can be from the doubles: half of the
 * sixth decimal in each of three coordinates. */
#define ROUNDING (0.5e-6 * 1.7320508075688772)

/*
 * Between frames a and b every camera track moves straight (straight_between):
 * each value moves along the segment from its value at a to its value at b
 * (an ease is nondecreasing), so the view from location to look_at stays within `moved`
 * of the view at a and the sky within `turned` of the sky at a (both with the
 * text's rounding). True when no frame between can be degenerate: the view
 * longer than the 1e-6 camera_degeneracy asks, the sky too, and the sine
 * between them above its 1e-9, with a margin of ten.
 */
static bool fixed_span_sound(const camera *c, double a, double b)
{
	vec3 view = vec3_sub(track_at(&c->look_at, a), track_at(&c->location, a));
	vec3 sky = track_at(&c->sky, a);
	double moved = vec3_length(vec3_sub(track_at(&c->look_at, b),
					    track_at(&c->look_at, a))) +
		       vec3_length(vec3_sub(track_at(&c->location, b),
					    track_at(&c->location, a))) +
		       2 * ROUNDING;
	double turned = vec3_length(vec3_sub(track_at(&c->sky, b), sky)) + ROUNDING;
	double v = vec3_length(view), s = vec3_length(sky);
	if (!(v - moved > 1e-5 && s - turned > 1e-5))
		return false;
	double cross = vec3_length(vec3_cross(view, sky)) - v * turned - moved * s -
		       moved * turned;
	return cross > 1e-8 * (v + moved) * (s + turned);
}

/* The camera keys' frames cut time into spans; span i is [knot i - 1,
 * knot i] (span 0 before the first key, the last after it). */
static double knot(const camera *c, size_t i, bool end)
{
	if (i == 0)
		return end ? c->places[0].frame : -HUGE_VAL;
	if (i == c->place_count)
		return end ? HUGE_VAL : c->places[i - 1].frame;
	return c->places[end ? i : i - 1].frame;
}

/* The camera at every frame of `set`: a span where it moves straight by the
 * bound of fixed_span_sound when it holds, any other frame posed (a span of
 * a spline or of a tracked key). */
static bool check_camera_frames(pose *p, const frame_set *set, diag_list *d)
{
	const model *m = p->model;
	const camera *c = &m->camera;
	size_t span = 0;
	int verdict = -1; /* of `span`: 1 sound, 0 pose its frames, -1 unknown */
	for (long f = set->first; set->count && f <= set->last; f++) {
		if (!frame_set_has(set, f))
			continue;
		while (span < c->place_count && (double)f > knot(c, span, true)) {
			span++;
			verdict = -1;
		}
		if (verdict < 0 && m->blur_samples >= 2) {
			verdict = 0; /* samples fall between frames: each is posed */
		} else if (verdict < 0) {
			double a = fmax(knot(c, span, false), (double)f);
			double b = fmin(knot(c, span, true), (double)set->last);
			verdict = straight_between(&c->location, a, b) &&
				  straight_between(&c->look_at, a, b) &&
				  straight_between(&c->sky, a, b) &&
				  fixed_span_sound(c, a, b);
		}
		if (!verdict && !camera_frame_sound(p, f, d))
			return false;
	}
	return true;
}

/* A path that follows contacts, within the scene text's numbers up to the
 * last frame written: its bound from its runs, with the character's body
 * twice (the planted contact, then the bone) and at's height. */
static bool check_followed_paths(const pose *p, const frame_set *set, diag_list *d)
{
	const model *m = p->model;
	for (size_t i = 0; set->count && i < m->character_count; i++) {
		const character *ch = &m->characters[i];
		if (!ch->follow.count)
			continue;
		reach r;
		if (!character_reach(ch, &r)) {
			diag_out_of_memory(d);
			return false;
		}
		double margin = fabs(track_at(&ch->at, 0).y) + 2 * r.body;
		double f = path_first_past(p->paths[i], (double)set->last, margin,
					   MAX_MAGNITUDE);
		if (f >= 0) {
			diag_error(d, ch->follow.at,
				   "character '%s' can reach past " LIMIT_TEXT(
					   MAX_MAGNITUDE) " in the scene text at frame "
							  "%.0f: its path follows its "
							  "contacts that far",
				   ch->name, f);
			return false;
		}
	}
	return true;
}

/* --- the props ---------------------------------------------------------- */

/*
 * Whether a prop's own place (prop_place) holds numbers the scene text can
 * hold at every time: its first three rows are rotations' (each entry at
 * most 1 in size) times its scale, its last row is `at`, and every track
 * stays within the range it was read in. Cleared when the scale's keys stay
 * below the limit (a spline within twice them) by a margin for the
 * rounding of the rotations' products.
 */
static bool place_bounded(const prop *pr)
{
	double largest = 0;
	for (size_t i = 0; i < pr->scale.count; i++) {
		vec3 v = pr->scale.keys[i].value;
		largest = fmax(largest, fmax(fabs(v.x), fmax(fabs(v.y), fabs(v.z))));
	}
	if (pr->scale.spline)
		largest *= 2;
	return largest < MAX_MAGNITUDE * (1 - 1e-9);
}

/* Where the prop's place at `time` was written: the attach entry in force,
 * or the prop itself before its first. */
static diag_pos prop_written_at(const prop *pr, double time)
{
	size_t n = pr->attach_count
			   ? search_at_or_before(&pr->attach[0].frame, pr->attach_count,
						 sizeof(pr->attach[0]), time)
			   : 0;
	return n ? pr->attach[n - 1].at : pr->where;
}

/* A prop's scan over the frames: the span of its attach entries the frame is
 * in (how many have begun) and its verdict, as check_camera_frames'. */
typedef struct {
	size_t span;
	int verdict; /* 1 sound, 0 pose its frames, -2 pose this one, -1 unknown */
} prop_scan;

/* What a prop's span asks of frame f, the first of the span met: a place
 * cleared by its bound is sound; a held prop is posed at f alone (without
 * motion blur: its samples fall into the span before); a riding one at
 * each frame. */
static int prop_span_verdict(const pose *p, size_t i, const prop_scan *s, long f)
{
	const prop *pr = &p->model->props[i];
	if (s->span == 0)
		return place_bounded(pr);
	if (p->model->blur_samples >= 2 || prop_riding_at(pr, p->prop_runs[i], (double)f))
		return 0;
	return -2; /* held: pose this frame, then sound */
}

/* The props at frame f (and at each of its motion blur samples) whose scan
 * asks for it, refused as the run would refuse them. */
static bool props_frame_sound(pose *p, const prop_scan *scans, long f, diag_list *d)
{
	const model *m = p->model;
	int samples = m->blur_samples >= 2 ? m->blur_samples : 0;
	for (int j = -1; j < samples; j++) {
		double time = j < 0 ? (double)f : shutter_sample_time(m, f, j);
		pose_props_alone(p, time);
		for (size_t i = 0; i < m->prop_count; i++) {
			if (scans[i].verdict > 0 ||
			    affine_within(&p->props[i], MAX_MAGNITUDE))
				continue;
			double bad = affine_first_beyond(&p->props[i], MAX_MAGNITUDE);
			char when[WHEN_MAX];
			say_when(when, f, j, time);
			diag_error(d, prop_written_at(&m->props[i], time),
				   "%s: prop '%s' reaches %g, past the " LIMIT_TEXT(
					   MAX_MAGNITUDE) " that scene text can hold",
				   when, m->props[i].name, bad);
			return false;
		}
	}
	return true;
}

/* Every prop at every frame of `set`: its own place cleared by its bound, a
 * held place posed once, a riding one posed at each frame (pose_props_alone:
 * only the frames it rides). */
static bool check_props_frames(pose *p, const frame_set *set, diag_list *d)
{
	const model *m = p->model;
	if (!m->prop_count || !set->count)
		return true;
	prop_scan *scans = xmalloc(sizeof(*scans) * m->prop_count);
	if (!scans) {
		diag_out_of_memory(d);
		return false;
	}
	for (size_t i = 0; i < m->prop_count; i++)
		scans[i] = (prop_scan){0, -1};
	bool ok = true;
	for (long f = set->first; ok && f <= set->last; f++) {
		if (!frame_set_has(set, f))
			continue;
		bool pose_it = false;
		for (size_t i = 0; i < m->prop_count; i++) {
			const prop *pr = &m->props[i];
			prop_scan *s = &scans[i];
			while (s->span < pr->attach_count &&
			       pr->attach[s->span].frame <= (double)f) {
				s->span++;
				s->verdict = -1;
			}
			if (s->verdict == -1)
				s->verdict = prop_span_verdict(p, i, s, f);
			pose_it = pose_it || s->verdict <= 0;
		}
		ok = !pose_it || props_frame_sound(p, scans, f, d);
		for (size_t i = 0; i < m->prop_count; i++)
			if (scans[i].verdict == -2)
				scans[i].verdict = 1;
	}
	free(scans);
	return ok;
}

bool check_frames_written(const model *m, const frame_list *frames, diag_list *d)
{
	frame_set set;
	if (!frame_set_make(&set, frames, m->frames)) {
		diag_out_of_memory(d);
		return false;
	}
	pose *p = pose_new(m);
	bool ok = p != NULL;
	if (!ok)
		diag_out_of_memory(d);
	ok = ok && check_followed_paths(p, &set, d) && check_camera_frames(p, &set, d) &&
	     check_props_frames(p, &set, d);
	pose_free(p);
	frame_set_free(&set);
	return ok;
}

model *check_load(const char *path, const load_options *options, const frame_list *frames,
		  diag_list *d)
{
	model *m = choreo_load(path, options, d);
	if (m && (!check_spot_angles(m, d) || !check_camera_aim(m, d) ||
		  !check_frames_written(m, frames, d))) {
		model_free(m);
		return NULL;
	}
	return m;
}
