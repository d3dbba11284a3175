/* Scripts (choreo(5) "A script", "TIMING"): a figure's entries as prefix sums, for
 * eval/script.c. */
#include "script.h"

#include <math.h>
#include <string.h>

/* One script entry as written: NAME, [NAME, F], [NAME, F, H] or a mapping. */
typedef struct {
	const ynode *name;
	const ynode *frames, *hold, *repeat;
	const ynode *mirror, *phase, *reverse, *blend, *clip;
} entry_nodes;

static bool entry_forms(loader *l, const ynode *n, entry_nodes *e)
{
	static const char *const keys[] = {"action", "frames", "hold",	  "repeat",
					   "mirror", "phase",  "reverse", "blend",
					   "clip",   NULL};
	memset(e, 0, sizeof(*e));
	if (n->kind == YNODE_SCALAR) {
		e->name = n;
		return true;
	}
	if (n->kind == YNODE_SEQUENCE) {
		if (n->count < 1 || n->count > 3) {
			diag_error(l->d, ynode_pos(n),
				   "a script entry list is [ACTION, FRAMES, HOLD] "
				   "with 1 to 3 items, not %zu",
				   n->count);
			return false;
		}
		e->name = n->items[0];
		e->frames = n->count > 1 ? n->items[1] : NULL;
		e->hold = n->count > 2 ? n->items[2] : NULL;
		return true;
	}
	if (!ymap_check(n, "a script entry", keys, l->d))
		return false;
	e->name = ymap_require(n, "action", "a script entry", l->d);
	e->frames = ymap_get(n, "frames");
	e->hold = ymap_get(n, "hold");
	e->repeat = ymap_get(n, "repeat");
	e->mirror = ymap_get(n, "mirror");
	e->phase = ymap_get(n, "phase");
	e->reverse = ymap_get(n, "reverse");
	e->blend = ymap_get(n, "blend");
	e->clip = ymap_get(n, "clip");
	return e->name != NULL;
}

/* mirror, phase, reverse and blend of an entry (choreo(5) "A script entry"), checked
 * against its action and its span. */
static bool entry_options(loader *l, const entry_nodes *e, const action *a, double span,
			  play_options *o)
{
	if (e->mirror && !yread_bool(e->mirror, "mirror", &o->mirror, l->d))
		return false;
	if (o->mirror && !a->klass->mirror_of) {
		diag_error(l->d, ynode_pos(e->mirror),
			   "action '%s' cannot play mirrored: class '%s' names no "
			   "mirror pairs",
			   a->name, a->klass->name);
		return false;
	}
	if (e->reverse && !yread_bool(e->reverse, "reverse", &o->reverse, l->d))
		return false;
	if (e->phase) {
		if (!yread_number(e->phase, "phase", &o->phase, l->d))
			return false;
		if (o->phase < 0 || o->phase >= 1) {
			diag_error(l->d, ynode_pos(e->phase),
				   "phase must be at least 0 and less than 1, not %s",
				   e->phase->text);
			return false;
		}
		if (!a->cyclic) {
			diag_error(l->d, ynode_pos(e->phase),
				   "phase needs a cyclic action; action '%s' is not "
				   "marked 'cyclic: true'",
				   a->name);
			return false;
		}
	}
	if (e->blend) {
		if (!yread_number_in(e->blend, "blend", 0, MAX_FRAMES, &o->blend, l->d))
			return false;
		if (o->blend > span) {
			diag_error(l->d, ynode_pos(e->blend),
				   "blend of %s frames is longer than the entry's span "
				   "of %g frames",
				   e->blend->text, span);
			return false;
		}
	}
	return true;
}

/*
 * clip: [A, B], 0 <= A < B <= L (choreo(5) "A script entry"), into o; *frames becomes the
 * default F = B - A (a whole number of frames, else `frames` must be given).
 */
static bool entry_clip(loader *l, const entry_nodes *e, const action *a, play_options *o,
		       long *frames)
{
	const ynode *c = e->clip;
	if (c->kind != YNODE_SEQUENCE || c->count != 2) {
		diag_error(l->d, ynode_pos(c),
			   "clip is a list [A, B] of 2 action frames");
		return false;
	}
	double from, to;
	if (!yread_number(c->items[0], "clip start", &from, l->d) ||
	    !yread_number(c->items[1], "clip end", &to, l->d))
		return false;
	if (from < 0) {
		diag_error(l->d, ynode_pos(c->items[0]),
			   "clip start must be at least 0, not %s", c->items[0]->text);
		return false;
	}
	if (to <= from) {
		diag_error(l->d, ynode_pos(c->items[1]),
			   "clip end must be greater than its start %s, not %s",
			   c->items[0]->text, c->items[1]->text);
		return false;
	}
	if (to > a->length) {
		diag_error(l->d, ynode_pos(c->items[1]),
			   "clip end %s is past the end of action '%s', which lasts "
			   "%g frames",
			   c->items[1]->text, a->name, a->length);
		return false;
	}
	if (!e->frames && to - from != floor(to - from)) {
		diag_error(l->d, ynode_pos(c),
			   "clip [%s, %s] lasts %g action frames, not a whole number: "
			   "give the entry's 'frames'",
			   c->items[0]->text, c->items[1]->text, to - from);
		return false;
	}
	o->clipped = true;
	o->clip_from = from;
	o->clip_to = to;
	if (!e->frames)
		*frames = (long)(to - from);
	return true;
}

typedef struct {
	const action **actions;
	double *frames, *span, *repeat, *start, *k;
	play_options *options;
} script_arrays;

static bool script_entry(loader *l, const ynode *n, const figure *f, script_arrays *s,
			 size_t i, double *total)
{
	entry_nodes e;
	const char *name;
	if (!entry_forms(l, n, &e) || !yread_name(e.name, "action", &name, l->d))
		return false;
	const action *a = load_action(l, name, f->klass, e.name);
	if (!a)
		return false;
	long frames = (long)a->length, hold = 0, repeat = 1;
	if (e.clip && !entry_clip(l, &e, a, &s->options[i], &frames))
		return false;
	if ((e.frames && !yread_count(e.frames, "frames", MAX_FRAMES, &frames, l->d)) ||
	    (e.hold && !yread_count(e.hold, "hold", MAX_FRAMES, &hold, l->d)) ||
	    (e.repeat && !yread_count(e.repeat, "repeat", MAX_FRAMES, &repeat, l->d)))
		return false;
	if (frames + hold < 1) {
		diag_error(l->d, ynode_pos(e.frames ? e.frames : e.name),
			   "script entry '%s' spans 0 frames; a span must be at least 1",
			   name);
		return false;
	}
	if (repeat < 1) {
		diag_error(l->d, ynode_pos(e.repeat), "repeat must be at least 1");
		return false;
	}
	if (!entry_options(l, &e, a, (double)(frames + hold), &s->options[i]))
		return false;
	s->actions[i] = a;
	s->frames[i] = (double)frames;
	s->span[i] = (double)(frames + hold);
	s->repeat[i] = (double)repeat;
	s->start[i] = *total;
	s->k[i] = a->reference > 0 ? f->patriarch_length / a->reference : 1;
	*total += s->span[i] * s->repeat[i];
	if (*total > MAX_FRAMES) {
		diag_error(l->d, ynode_pos(n), "the script lasts more than %d frames",
			   MAX_FRAMES);
		return false;
	}
	return true;
}

bool load_script(loader *l, const ynode *list, const figure *f, script *out)
{
	if (!yread_sequence(list, "a script", l->d))
		return false;
	size_t n = list->count;
	script_arrays s = {
		arena_array(l->out, n + 1, sizeof(*s.actions)),
		arena_array(l->out, n + 1, sizeof(double)),
		arena_array(l->out, n + 1, sizeof(double)),
		arena_array(l->out, n + 1, sizeof(double)),
		arena_array(l->out, n + 1, sizeof(double)),
		arena_array(l->out, n + 1, sizeof(double)),
		arena_array(l->out, n + 1, sizeof(play_options)),
	};
	if (!s.actions || !s.frames || !s.span || !s.repeat || !s.start || !s.k ||
	    !s.options)
		return loader_out_of_memory(l);
	double total = 0;
	for (size_t i = 0; i < n; i++)
		if (!script_entry(l, list->items[i], f, &s, i, &total))
			return false;
	out->count = n;
	out->actions = s.actions;
	out->frames = s.frames;
	out->span = s.span;
	out->repeat = s.repeat;
	out->start = s.start;
	out->k = s.k;
	out->options = s.options;
	out->total = total;
	return true;
}
