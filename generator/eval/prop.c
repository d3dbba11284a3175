#include "prop.h"

#include <stdlib.h>

#include "search.h"

affine prop_place(const prop *pr, double frame)
{
	vec3 s = track_at(&pr->scale, frame);
	affine m = affine_scale(s);
	for (int t = 0; t < ROTATIONS_MAX; t++) {
		vec3 r = track_at(&pr->rotate[t], frame);
		if (r.x != 0 || r.y != 0 || r.z != 0)
			m = affine_then(m, affine_roll_tilt_swivel(r.x, r.y, r.z));
	}
	return affine_then(m, affine_translate(track_at(&pr->at, frame)));
}

affine attach_frame(const attach_entry *e, const tracked_world *posed, double frame)
{
	const track_target *t = &e->target;
	if (t->bone >= 0)
		return posed->world[t->world];
	const character *ch = &posed->model->characters[t->character];
	return affine_then(affine_rotate_y(track_at(&ch->heading, frame).x),
			   affine_translate(posed->positions[t->character]));
}

/* Per entry: what W(f) is made from while it is in force. */
typedef struct {
	affine fixed; /* W_before(a), then the inverse bone frame at a when riding */
	bool rides;   /* W(f) = fixed, then the bone frame at f */
} run;

struct prop_runs {
	run *runs; /* one per attach entry */
};

static affine run_at(const prop *pr, const run *r, size_t k, const tracked_world *posed,
		     double frame)
{
	return r->rides
		       ? affine_then(r->fixed, attach_frame(&pr->attach[k], posed, frame))
		       : r->fixed;
}

prop_runs *prop_runs_new(const prop *pr, pose_bodies_fn pose_bodies, void *context,
			 const tracked_world *posed)
{
	prop_runs *r = xmalloc(sizeof(*r));
	run *runs = xmalloc(sizeof(*runs) * (pr->attach_count + 1));
	if (!r || !runs) {
		free(r);
		free(runs);
		return NULL;
	}
	r->runs = runs;
	for (size_t k = 0; k < pr->attach_count; k++) {
		const attach_entry *e = &pr->attach[k];
		bool posed_yet = false;
		affine before;
		if (k == 0) {
			before = prop_place(pr, e->frame);
		} else {
			if (runs[k - 1].rides) {
				pose_bodies(context, e->frame);
				posed_yet = true;
			}
			before = run_at(pr, &runs[k - 1], k - 1, posed, e->frame);
		}
		runs[k].fixed = before;
		runs[k].rides = false;
		if (!e->rides)
			continue;
		if (!posed_yet)
			pose_bodies(context, e->frame);
		affine inverse;
		if (!affine_invert(attach_frame(e, posed, e->frame), &inverse))
			continue;
		runs[k].fixed = affine_then(before, inverse);
		runs[k].rides = true;
	}
	return r;
}

void prop_runs_free(prop_runs *r)
{
	if (!r)
		return;
	free(r->runs);
	free(r);
}

/* How many attach entries have begun at `frame`: the one in force is the
 * last of them; 0: the prop is at its own place. */
static size_t entries_begun(const prop *pr, double frame)
{
	if (pr->attach_count == 0)
		return 0;
	return search_at_or_before(&pr->attach[0].frame, pr->attach_count,
				   sizeof(pr->attach[0]), frame);
}

affine prop_at(const prop *pr, const prop_runs *r, const tracked_world *posed,
	       double frame)
{
	size_t n = entries_begun(pr, frame);
	if (n == 0)
		return prop_place(pr, frame);
	return run_at(pr, &r->runs[n - 1], n - 1, posed, frame);
}

const attach_entry *prop_riding_at(const prop *pr, const prop_runs *r, double frame)
{
	size_t n = entries_begun(pr, frame);
	return n && r->runs[n - 1].rides ? &pr->attach[n - 1] : NULL;
}
