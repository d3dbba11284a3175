#include "path.h"

#include <assert.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../base/limits.h"
#include "layer.h"
#include "search.h"
#include "skeleton.h"
#include "track.h"

/* Contacts within this of the lowest are tied (choreo(5) "A path"). */
#define TIE 1e-6

/* Where the planted contact changes: at a frame (or a play's u), to `to`. */
typedef struct {
	double at;
	int to;
	vec3 sum; /* the changes' sum up to and with this one */
} change;

typedef struct {
	bool done;
	int out; /* the planted contact after the play */
	size_t count;
	change *changes; /* u within the play; sums in the character frame */
	vec3 total;
} play_walk;

/*
 * One play of an entry, sampled at the frames of a representative play
 * [start, start + span): per u the lowest contact first in follow order, and
 * which contacts tie with it. Walks from each incoming contact are made when
 * first needed.
 */
typedef struct {
	double start;
	long span;
	int *first; /* per u */
	long *ties; /* per u: offset into tie_pool, or -1: no tie */
	unsigned char *tie_pool;
	play_walk *walks; /* per incoming contact */
} play;

/*
 * Frames [start, next block's start). An explicit block's changes are
 * runs->changes[first, first + count) at absolute frames with sums from frame
 * 0; a periodic block is `plays` plays of `p` entered with `state` under the
 * still heading `turn`.
 */
typedef struct {
	double start;
	int state;   /* p(start - 1); for the block at frame 0, p(0) */
	vec3 before; /* the changes' sum over frames before start */
	bool periodic;
	size_t first, count;
	const play *p;
	double plays;
	affine turn;
} block;

struct path_runs {
	const character *ch;
	vec3 origin; /* at + Y(h(0)) c_p(0)(0) */
	double y;
	block *blocks;
	size_t block_count, block_cap;
	change *changes;
	size_t change_count, change_cap;
	play **plays; /* every play made, to free */
	size_t play_count, play_cap;
	double *still_until; /* per heading key, see heading_still_until() */
	affine *chain;	     /* scratch while building */
};

/*
 * Room for item `count` in an array of `*cap` items of `size` bytes: the
 * array itself, or a larger one in its place (*cap updated), or NULL when out
 * of memory (the old array kept). Use: `T *p = grow(a, ...); if (!p) ...; a = p`.
 */
static void *grow(void *items, size_t *cap, size_t count, size_t size)
{
	assert(size > 0 && (items || *cap == 0));
	if (count < *cap)
		return items;
	size_t n = *cap ? *cap * 2 : 16;
	if (n < count + 1)
		n = count + 1;
	if (n > SIZE_MAX / size)
		return NULL;
	void *p = xrealloc(items, n * size);
	if (p)
		*cap = n;
	return p;
}

static vec3 turned(double heading, vec3 v)
{
	return affine_apply(affine_rotate_y(heading), v);
}

/* Contact r's point in the character frame, from a posed chain. */
static vec3 contact(const character *ch, const affine *chain, int r)
{
	assert(r >= 0 && (size_t)r < ch->follow.count);
	int i = ch->follow.contacts[r];
	assert(i >= 0 && (size_t)i < ch->follow.chain_count);
	return affine_apply(chain[i], ch->bones[ch->follow.chain[i]].bone->extent);
}

static vec3 contact_at(const character *ch, affine *chain, int r, double frame)
{
	skeleton_chain(ch, frame, chain);
	return contact(ch, chain, r);
}

/* --- heading spans ------------------------------------------------------- */

/*
 * For key i: the first whole frame past the keys from i on over which the
 * heading stays key i's (HUGE_VAL when it does to the end).
 */
static bool still_spans(path_runs *r)
{
	const track *h = &r->ch->heading;
	r->still_until = xmalloc(sizeof(*r->still_until) * h->count);
	if (!r->still_until)
		return false;
	double until = HUGE_VAL;
	for (size_t i = h->count; i-- > 0;) {
		if (i + 1 < h->count && !track_segment_still(h, i))
			until = h->keys[i].frame + 1;
		r->still_until[i] = until;
	}
	return true;
}

/* The first whole frame after f at which the heading may differ from h(f). */
static double heading_still_until(const path_runs *r, double f)
{
	const track *h = &r->ch->heading;
	const track_key *k = h->keys;
	size_t n = search_at_or_before(&k[0].frame, h->count, sizeof(*k), f);
	if (n == 0)
		return r->still_until[0];
	size_t lo = n - 1;
	if (f == k[lo].frame || lo + 1 == h->count || track_segment_still(h, lo))
		return r->still_until[lo];
	return floor(f) + 1;
}

/* --- plays ---------------------------------------------------------------- */

static play *play_new(path_runs *r, double start, long span)
{
	const character *ch = r->ch;
	size_t n = ch->follow.count;
	play *p = xmalloc(sizeof(*p));
	play **plays = p ? grow(r->plays, &r->play_cap, r->play_count, sizeof(*plays))
			 : NULL;
	if (!plays) {
		free(p);
		return NULL;
	}
	r->plays = plays;
	r->plays[r->play_count++] = p;
	memset(p, 0, sizeof(*p));
	p->start = start;
	p->span = span;
	p->first = xmalloc(sizeof(*p->first) * (size_t)span);
	p->ties = xmalloc(sizeof(*p->ties) * (size_t)span);
	p->walks = xmalloc(sizeof(*p->walks) * n);
	if (p->walks)
		memset(p->walks, 0, sizeof(*p->walks) * n);
	vec3 *c = xmalloc(sizeof(*c) * n);
	size_t pool_count = 0, pool_cap = 0;
	bool ok = p->first && p->ties && p->walks && c;
	for (long u = 0; ok && u < span; u++) {
		skeleton_chain(ch, start + (double)u, r->chain);
		int low = 0;
		for (size_t i = 0; i < n; i++) {
			c[i] = contact(ch, r->chain, (int)i);
			if (c[i].y < c[low].y)
				low = (int)i;
		}
		int first = -1, tied = 0;
		for (size_t i = 0; i < n; i++) {
			if (c[i].y - c[low].y <= TIE) {
				tied++;
				if (first < 0)
					first = (int)i;
			}
		}
		p->first[u] = first;
		p->ties[u] = -1;
		if (tied < 2)
			continue;
		unsigned char *pool = grow(p->tie_pool, &pool_cap, pool_count + n - 1, 1);
		if (!(ok = pool != NULL))
			break;
		p->tie_pool = pool;
		p->ties[u] = (long)pool_count;
		for (size_t i = 0; i < n; i++)
			p->tie_pool[pool_count++] = c[i].y - c[low].y <= TIE;
	}
	free(c);
	return ok ? p : NULL;
}

static bool is_tied(const play *p, long u, int contact_index)
{
	assert(u >= 0 && u < p->span);
	if (p->ties[u] < 0)
		return contact_index == p->first[u];
	return p->tie_pool[p->ties[u] + contact_index];
}

/* The play entered with `in` planted at the frame before (at frame 0: p(0)). */
static const play_walk *play_walk_from(path_runs *r, play *p, int in)
{
	assert(in >= 0 && (size_t)in < r->ch->follow.count);
	play_walk *w = &p->walks[in];
	if (w->done)
		return w;
	size_t cap = 0;
	int q = in;
	vec3 sum = {0, 0, 0};
	for (long u = 0; u < p->span; u++) {
		int next = is_tied(p, u, q) ? q : p->first[u];
		if (next != q) {
			double frame = p->start + (double)u;
			skeleton_chain(r->ch, frame, r->chain);
			vec3 jump = vec3_sub(contact(r->ch, r->chain, next),
					     contact(r->ch, r->chain, q));
			change *c = grow(w->changes, &cap, w->count, sizeof(*c));
			if (!c)
				return NULL;
			w->changes = c;
			sum = vec3_add(sum, jump);
			w->changes[w->count++] = (change){(double)u, next, sum};
		}
		q = next;
	}
	w->out = q;
	w->total = sum;
	w->done = true;
	return w;
}

static const play_options no_options = {false, false, 0, 0, false, 0, 0};

static const play_options *options_of(const script *s, size_t k)
{
	return s->options ? &s->options[k] : &no_options;
}

/*
 * A blending entry's first play starts from the play before it, and its later
 * plays from its own end: its plays are sampled for it alone.
 */
static bool entry_blends(const script *s, size_t k)
{
	return options_of(s, k)->blend > 0;
}

/* Two entries that play the same way (neither blends): their plays sample
 * the same. */
static bool entries_alike(const script *s, size_t a, size_t b)
{
	const play_options *oa = options_of(s, a), *ob = options_of(s, b);
	return s->actions[a] == s->actions[b] && s->frames[a] == s->frames[b] &&
	       s->span[a] == s->span[b] && s->k[a] == s->k[b] &&
	       oa->mirror == ob->mirror && oa->reverse == ob->reverse &&
	       oa->phase == ob->phase && oa->clipped == ob->clipped &&
	       oa->clip_from == ob->clip_from && oa->clip_to == ob->clip_to;
}

/*
 * Plays by entry, shared between alike entries: a small open-addressed table
 * from an entry to the first alike entry's play. A blending entry's plays are
 * its own: the first, and the later ones (kept while its plays are walked).
 */
typedef struct {
	const script *s;
	size_t size; /* a power of two */
	long *entry; /* -1: empty */
	play **made;
	long later_of; /* the blending entry whose later play is `later` */
	play *later;
} play_cache;

static uint64_t entry_hash(const script *s, size_t k)
{
	const play_options *o = options_of(s, k);
	uint64_t h = (uint64_t)(uintptr_t)s->actions[k] * 0x9e3779b97f4a7c15u;
	double v[5] = {s->frames[k], s->span[k], s->k[k],
		       o->phase + 2 * o->mirror + 4 * o->reverse,
		       o->clip_from + 3 * o->clip_to};
	for (int i = 0; i < 5; i++) {
		uint64_t bits;
		memcpy(&bits, &v[i], sizeof(bits));
		h = (h ^ bits) * 0x100000001b3u;
		h ^= h >> 29;
	}
	return h;
}

/* Whether a layer over the follow chain plays in [start, start + span). */
static bool layered(const path_runs *r, double start, double span)
{
	return layer_follow_from(r->ch, start) < start + span;
}

/* The play that plays j of entry k sample; sampled where it plays, and its
 * own when a layer moves the chain during it (layer.h). */
static play *entry_play(path_runs *r, play_cache *pc, size_t k, double j)
{
	const script *s = pc->s;
	long span = (long)s->span[k];
	double start = s->start[k] + j * s->span[k];
	if (layered(r, start, s->span[k]) || (entry_blends(s, k) && j == 0))
		return play_new(r, start, span);
	if (entry_blends(s, k)) {
		if (pc->later_of != (long)k) {
			pc->later = play_new(r, start, span);
			pc->later_of = (long)k;
		}
		return pc->later;
	}
	assert(pc->size > 0 && (pc->size & (pc->size - 1)) == 0);
	size_t i = (size_t)entry_hash(s, k) & (pc->size - 1);
	while (pc->entry[i] >= 0) {
		if (!entry_blends(s, (size_t)pc->entry[i]) &&
		    entries_alike(s, (size_t)pc->entry[i], k))
			return pc->made[i];
		i = (i + 1) & (pc->size - 1);
	}
	play *p = play_new(r, start, span);
	if (p) {
		pc->entry[i] = (long)k;
		pc->made[i] = p;
	}
	return p;
}

/* --- blocks --------------------------------------------------------------- */

static block *block_add(path_runs *r, double start, int state, vec3 before)
{
	block *blocks = grow(r->blocks, &r->block_cap, r->block_count, sizeof(*blocks));
	if (!blocks)
		return NULL;
	r->blocks = blocks;
	block *b = &r->blocks[r->block_count++];
	memset(b, 0, sizeof(*b));
	b->start = start;
	b->state = state;
	b->before = before;
	b->first = r->change_count;
	return b;
}

typedef struct {
	path_runs *r;
	int state; /* p of the last frame walked */
	vec3 sum;  /* the changes' sum so far */
	bool open; /* the last block is explicit and takes more plays */
} walker;

/* One play at `start`, its changes at their own frames and headings. */
static bool walk_explicit(walker *w, play *p, double start)
{
	path_runs *r = w->r;
	const play_walk *pw = play_walk_from(r, p, w->state);
	if (!pw)
		return false;
	if (!w->open && !block_add(r, start, w->state, w->sum))
		return false;
	w->open = true;
	block *b = &r->blocks[r->block_count - 1];
	vec3 before = {0, 0, 0};
	for (size_t i = 0; i < pw->count; i++) {
		const change *c = &pw->changes[i];
		double frame = start + c->at;
		vec3 jump = vec3_sub(c->sum, before);
		before = c->sum;
		w->sum = vec3_add(w->sum,
				  turned(track_at(&r->ch->heading, frame).x, jump));
		change *all = grow(r->changes, &r->change_cap, r->change_count,
				   sizeof(*all));
		if (!all)
			return false;
		r->changes = all;
		r->changes[r->change_count++] = (change){frame, c->to, w->sum};
		b->count++;
	}
	w->state = pw->out;
	return true;
}

/* `plays` plays of p from `start` under a still heading, entered at w->state. */
static bool walk_periodic(walker *w, play *p, double start, double plays,
			  const play_walk *pw)
{
	path_runs *r = w->r;
	block *b = block_add(r, start, w->state, w->sum);
	if (!b)
		return false;
	b->periodic = true;
	b->p = p;
	b->plays = plays;
	b->turn = affine_rotate_y(track_at(&r->ch->heading, start).x);
	w->sum = vec3_add(w->sum, affine_apply(b->turn, vec3_scale(pw->total, plays)));
	w->open = false;
	return true;
}

/*
 * The plays of entry k from play j: as many as can go into one periodic block
 * (the same play, entered with a contact it hands on to the next, under a
 * heading that stays put), or else one explicit play. Returns the plays done,
 * 0 when out of memory.
 */
static double walk_entry_plays(walker *w, play_cache *pc, size_t k, double j)
{
	const script *s = pc->s;
	double span = s->span[k], start = s->start[k] + j * span;
	play *p = entry_play(w->r, pc, k, j);
	if (!p)
		return 0;
	const play_walk *pw = play_walk_from(w->r, p, w->state);
	if (!pw)
		return 0;
	double still = fmin(heading_still_until(w->r, start),
			    layer_follow_from(w->r->ch, start));
	double plays = fmin(s->repeat[k] - j, floor((still - start) / span));
	if (j == 0 && entry_blends(s, k))
		plays = 1; /* the later plays are another play */
	if (pw->out == w->state && plays >= 2)
		return walk_periodic(w, p, start, plays, pw) ? plays : 0;
	return walk_explicit(w, p, start) ? 1 : 0;
}

/* After the script the pose stays: the frame it ends at may change p, no
 * other, but for the frames of the layers over the chain that play on, and
 * the frame after the last of them. */
static bool walk_tail(walker *w, double end)
{
	double layers_end = layer_follow_end(w->r->ch);
	long span = layers_end > end ? (long)(layers_end - end) + 1 : 1;
	play *p = play_new(w->r, end, span);
	return p && walk_explicit(w, p, end);
}

/* The lowest contact, the first in follow order among those tied. */
static int lowest(const character *ch, const affine *chain)
{
	int low = 0;
	for (size_t i = 1; i < ch->follow.count; i++)
		if (contact(ch, chain, (int)i).y < contact(ch, chain, low).y)
			low = (int)i;
	double y = contact(ch, chain, low).y;
	for (size_t i = 0; i < ch->follow.count; i++)
		if (contact(ch, chain, (int)i).y - y <= TIE)
			return (int)i;
	return low;
}

static bool walk_script(path_runs *r)
{
	const script *s = &r->ch->parts[0].script;
	skeleton_chain(r->ch, 0, r->chain);
	walker w = {r, lowest(r->ch, r->chain), {0, 0, 0}, false};
	play_cache pc = {s, 1, NULL, NULL, -1, NULL};
	while (pc.size < 2 * s->count)
		pc.size *= 2;
	pc.entry = xmalloc(sizeof(*pc.entry) * pc.size);
	pc.made = xmalloc(sizeof(*pc.made) * pc.size);
	bool ok = pc.entry && pc.made;
	for (size_t i = 0; ok && i < pc.size; i++)
		pc.entry[i] = -1;
	for (size_t k = 0; ok && k < s->count; k++) {
		for (double j = 0; ok && j < s->repeat[k];) {
			double done = walk_entry_plays(&w, &pc, k, j);
			ok = done > 0;
			j += done;
		}
	}
	free(pc.entry);
	free(pc.made);
	return ok && walk_tail(&w, s->count ? s->total : 0);
}

static void play_free(play *p, size_t contacts)
{
	if (!p)
		return;
	for (size_t i = 0; p->walks && i < contacts; i++)
		free(p->walks[i].changes);
	free(p->first);
	free(p->ties);
	free(p->tie_pool);
	free(p->walks);
	free(p);
}

void path_runs_free(path_runs *r)
{
	if (!r)
		return;
	for (size_t i = 0; i < r->play_count; i++)
		play_free(r->plays[i], r->ch->follow.count);
	free(r->plays);
	free(r->blocks);
	free(r->changes);
	free(r->still_until);
	free(r->chain);
	free(r);
}

path_runs *path_runs_new(const character *ch)
{
	path_runs *r = xmalloc(sizeof(*r));
	if (!r)
		return NULL;
	memset(r, 0, sizeof(*r));
	r->ch = ch;
	r->chain = xmalloc(sizeof(*r->chain) * ch->follow.chain_count);
	if (!r->chain || !still_spans(r) || !walk_script(r)) {
		path_runs_free(r);
		return NULL;
	}
	vec3 at = track_at(&ch->at, 0);
	skeleton_chain(ch, 0, r->chain);
	vec3 c0 = contact(ch, r->chain, r->blocks[0].state);
	r->origin = vec3_add(at, turned(track_at(&ch->heading, 0).x, c0));
	r->y = at.y;
	return r;
}

/* The block that holds frame f (f >= 0): the last that starts at or before it. */
static const block *block_at(const path_runs *r, double f)
{
	assert(r->block_count > 0 && r->blocks[0].start <= f);
	size_t n = search_at_or_before(&r->blocks[0].start, r->block_count,
				       sizeof(*r->blocks), f);
	return &r->blocks[n ? n - 1 : 0];
}

/* The last of `count` changes at or before `at`, or NULL. */
static const change *change_at(const change *c, size_t count, double at)
{
	if (count == 0)
		return NULL;
	size_t n = search_at_or_before(&c[0].at, count, sizeof(*c), at);
	return n ? &c[n - 1] : NULL;
}

/* The changes' sum over frames up to and with f, and p(f). */
static vec3 changes_until(const path_runs *r, double f, int *planted)
{
	const block *b = block_at(r, f);
	*planted = b->state;
	if (!b->periodic) {
		const change *c = b->count ? change_at(r->changes + b->first, b->count, f)
					   : NULL;
		if (!c)
			return b->before;
		*planted = c->to;
		return c->sum;
	}
	double span = (double)b->p->span;
	double n = floor((f - b->start) / span);
	if (n > b->plays - 1)
		n = b->plays - 1;
	assert(b->p->walks[b->state].done); /* walked when the block was made */
	const play_walk *w = &b->p->walks[b->state];
	vec3 within = vec3_scale(w->total, n);
	const change *c = change_at(w->changes, w->count, f - b->start - n * span);
	if (c) {
		*planted = c->to;
		within = vec3_add(within, c->sum);
	}
	return vec3_add(b->before, affine_apply(b->turn, within));
}

int path_planted(const path_runs *r, double frame)
{
	int planted;
	changes_until(r, frame < 0 ? 0 : floor(frame), &planted);
	return planted;
}

vec3 path_at(const character *ch, const path_runs *r, double frame)
{
	if (!r)
		return track_at(&ch->at, frame);
	int planted;
	vec3 sum = changes_until(r, frame < 0 ? 0 : floor(frame), &planted);
	affine chain[MAX_FIGURE_BONES]; /* a chain is bones of one figure */
	assert(ch->follow.chain_count <= MAX_FIGURE_BONES);
	vec3 c = contact_at(ch, chain, planted, frame);
	vec3 p = vec3_sub(vec3_add(r->origin, sum),
			  turned(track_at(&ch->heading, frame).x, c));
	p.y = r->y;
	return p;
}

/* --- bounds --------------------------------------------------------------- */

/* |v| over x and z. */
static double flat_length(vec3 v)
{
	return sqrt(v.x * v.x + v.z * v.z);
}

typedef struct {
	const path_runs *r;
	double last, limit; /* limit less the margin */
} past_search;

/* Whether the point at sum `sum` passes the search's limit. */
static bool passes(const past_search *s, vec3 sum)
{
	return !(flat_length(vec3_add(s->r->origin, sum)) <= s->limit);
}

/* An explicit block: the sum before its first change, then at each. */
static double explicit_first_past(const past_search *s, const block *b)
{
	if (passes(s, b->before))
		return ceil(b->start);
	for (size_t i = 0; i < b->count; i++) {
		const change *c = &s->r->changes[b->first + i];
		if (c->at > s->last)
			break;
		if (passes(s, c->sum))
			return ceil(c->at);
	}
	return -1;
}

/* A periodic block's point at play n with `partial` of the play done. */
static vec3 periodic_sum(const block *b, const play_walk *w, double n, vec3 partial)
{
	return vec3_add(b->before, affine_apply(b->turn, vec3_add(vec3_scale(w->total, n),
								  partial)));
}

/* The first play n of b whose point `partial` into it (at u = at) passes,
 * among the plays up to the search's last frame; -1 when none. */
static double first_play_past(const past_search *s, const block *b, const play_walk *w,
			      vec3 partial, double at)
{
	double span = (double)b->p->span;
	double top = fmin(b->plays - 1, floor((s->last - b->start - at) / span));
	if (top < 0)
		return -1;
	if (passes(s, periodic_sum(b, w, 0, partial)))
		return 0;
	if (!passes(s, periodic_sum(b, w, top, partial)))
		return -1;
	/* convex in n: below the limit on [0, lo], past it at hi */
	double lo = 0, hi = top;
	while (hi - lo > 1) {
		double mid = floor((lo + hi) / 2);
		if (passes(s, periodic_sum(b, w, mid, partial)))
			hi = mid;
		else
			lo = mid;
	}
	return hi;
}

static double periodic_first_past(const past_search *s, const block *b)
{
	const play_walk *w = &b->p->walks[b->state];
	double span = (double)b->p->span, first = -1;
	for (size_t i = 0; i <= w->count; i++) {
		/* i == 0: a play before its first change */
		double at = i ? w->changes[i - 1].at : 0;
		vec3 partial = i ? w->changes[i - 1].sum : vec3_make(0, 0, 0);
		double n = first_play_past(s, b, w, partial, at);
		double frame = n < 0 ? -1 : ceil(b->start + n * span + at);
		if (frame >= 0 && (first < 0 || frame < first))
			first = frame;
	}
	return first;
}

double path_first_past(const path_runs *r, double last, double margin, double limit)
{
	past_search s = {r, last, limit - margin};
	for (size_t i = 0; i < r->block_count && r->blocks[i].start <= last; i++) {
		const block *b = &r->blocks[i];
		double f = b->periodic ? periodic_first_past(&s, b)
				       : explicit_first_past(&s, b);
		if (f >= 0)
			return f;
	}
	return -1;
}
