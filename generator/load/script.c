/* Scripts (SPEC 3): a figure's entries as prefix sums, for eval/script.c. */
#include "script.h"

#include <string.h>

/* One script entry as written: NAME, [NAME, F], [NAME, F, H] or a mapping. */
typedef struct {
	const ynode *name;
	const ynode *frames, *hold, *repeat;
} entry_nodes;

static bool entry_forms(loader *l, const ynode *n, entry_nodes *e)
{
	static const char *const keys[] = {"action", "frames", "hold", "repeat",
					   NULL};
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
	return e->name != NULL;
}

typedef struct {
	const action **actions;
	double *frames, *span, *repeat, *start, *k;
} script_arrays;

static bool script_entry(loader *l, const ynode *n, const figure *f,
			 script_arrays *s, size_t i, double *total)
{
	entry_nodes e;
	const char *name;
	if (!entry_forms(l, n, &e) || !yread_name(e.name, "action", &name, l->d))
		return false;
	const action *a = load_action(l, name, f->klass, e.name);
	if (!a)
		return false;
	long frames = (long)a->length, hold = 0, repeat = 1;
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
	};
	if (!s.actions || !s.frames || !s.span || !s.repeat || !s.start || !s.k)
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
	out->total = total;
	return true;
}
