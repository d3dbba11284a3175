/* A character's layers (choreo(5) "A layer"): masks, modes, starts, scripts, weights. */
#include "layers.h"

#include <math.h>
#include <string.h>

#include "script.h"
#include "tracks.h"

/* The first part of the character whose figure is `name`, or -1. */
static int part_named(const character *c, const char *name)
{
	for (size_t p = 0; p < c->part_count; p++)
		if (strcmp(c->parts[p].figure->name, name) == 0)
			return (int)p;
	return -1;
}

static bool no_figure(loader *l, const ynode *at, const character *c, const char *name)
{
	const char **names = arena_array(l->scratch, c->part_count, sizeof(*names));
	if (!names)
		return loader_out_of_memory(l);
	for (size_t p = 0; p < c->part_count; p++)
		names[p] = c->parts[p].figure->name;
	char hint[DIAG_HINT_MAX];
	diag_error(l->d, ynode_pos(at),
		   "a layer over figure '%s', which the character does not have%s", name,
		   diag_hint(hint, name, names, c->part_count));
	return false;
}

/* roles: per class role, whether the mask holds it (a listed role or one
 * below it); every role when the list is left out. */
static bool read_mask(loader *l, const ynode *list, const klass *k, bool *in)
{
	if (!list) {
		for (size_t r = 0; r < k->role_count; r++)
			in[r] = true;
		return true;
	}
	if (!yread_some(list, "roles",
			"roles must not be empty (leave it out to drive every bone)",
			l->d))
		return false;
	for (size_t i = 0; i < list->count; i++) {
		const ynode *item = list->items[i];
		int r = read_class_role(l, item, "bone role", k,
					"the layer's roles (class ", k->name, ")");
		if (r < 0)
			return false;
		const char *role = item->text;
		if (in[r]) {
			diag_error(l->d, ynode_pos(item),
				   "role '%s' is named twice in the layer's roles", role);
			return false;
		}
		in[r] = true;
	}
	for (size_t r = 0; r < k->role_count; r++) /* parents first */
		if (k->role_parent[r] >= 0 && in[k->role_parent[r]])
			in[r] = true;
	return true;
}

static bool read_mode(loader *l, const ynode *n, layer_mode *out)
{
	bool add;
	if (!yread_either(n, "mode", "replace", "add", &add, l->d))
		return false;
	*out = add ? LAYER_ADD : LAYER_REPLACE;
	return true;
}

static bool read_start(loader *l, const ynode *n, double *out)
{
	if (!yread_number_in(n, "start", -MAX_FRAMES, MAX_FRAMES, out, l->d))
		return false;
	if (*out != floor(*out)) {
		diag_error(l->d, ynode_pos(n),
			   "start must be a whole number of frames, not %s", n->text);
		return false;
	}
	return true;
}

/* The mask: the parts of the layer's figure, the roles `in` holds; whether it
 * drives a bone of the follow chain. */
static void set_mask(const character *c, layer *ly, const figure *f, const bool *in)
{
	ly->figure = f;
	ly->roles = in;
	ly->on_follow = false;
	for (size_t i = 0; i < c->follow.chain_count; i++)
		ly->on_follow |= layer_drives(ly, &c->bones[c->follow.chain[i]],
					      c->parts);
}

/* One layer; *used false when it is over a figure substitution left out. */
static bool read_layer(loader *l, const ynode *n, character *c, layer *ly, bool *used,
		       figure_left_out unused, void *context)
{
	static const field_spec weight[] = {
		{"weight", 1, false, {1, 0, 0}, 0, 1, false},
	};
	static const char *const other[] = {"figure", "roles",	"mode",
					    "start",  "script", NULL};
	if (!read_linear_tracks(l, n, "a layer", weight, 1, other, &ly->weight, NULL))
		return false;
	const ynode *fig = ymap_get(n, "figure");
	const ynode *mode = ymap_get(n, "mode");
	const ynode *start = ymap_get(n, "start");
	const ynode *list = ymap_require(n, "script", "a layer", l->d);
	const char *name = c->parts[0].figure->name;
	if (!list || (fig && !yread_name(fig, "figure", &name, l->d)))
		return false;
	int part = part_named(c, name);
	*used = part >= 0;
	if (part < 0)
		return unused(context, name) || no_figure(l, fig, c, name);
	const figure *f = c->parts[part].figure;
	bool *in = arena_array(l->out, f->klass->role_count + 1, sizeof(*in));
	if (!in)
		return loader_out_of_memory(l);
	ly->mode = LAYER_REPLACE;
	ly->start = 0;
	if (!read_mask(l, ymap_get(n, "roles"), f->klass, in) ||
	    (mode && !read_mode(l, mode, &ly->mode)) ||
	    (start && !read_start(l, start, &ly->start)) ||
	    !load_script(l, list, f, &ly->script))
		return false;
	set_mask(c, ly, f, in);
	return true;
}

bool load_layers(loader *l, const ynode *list, character *c, figure_left_out unused,
		 void *context)
{
	c->layers.items = NULL;
	c->layers.count = 0;
	if (!list)
		return true;
	if (!yread_sequence(list, "layers", l->d))
		return false;
	layer *items = arena_array(l->out, list->count + 1, sizeof(*items));
	if (!items)
		return loader_out_of_memory(l);
	size_t count = 0;
	for (size_t i = 0; i < list->count; i++) {
		bool used;
		memset(&items[count], 0, sizeof(items[count]));
		if (!read_layer(l, list->items[i], c, &items[count], &used, unused,
				context))
			return false;
		count += used;
	}
	c->layers.items = items;
	c->layers.count = count;
	return true;
}
