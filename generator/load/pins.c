#include "pins.h"

#include "../base/limits.h"
#include "tracks.h"

static const field_spec pin_fields[] = {
	VECTOR_FIELD("target", true, 0, 0, 0, true),
	VECTOR_FIELD("pole", false, 0, 0, 0, true),
	{"weight", 1, false, {1, 0, 0}, 0, 1, false},
};
static const char *const pin_keys[] = {"bone", "aim", "keep", NULL};

static bool read_pin(loader *l, const ynode *n, pin *out)
{
	track tracks[3];
	bool given[3];
	if (!read_tracks(l, n, "a pin", pin_fields, 3, pin_keys, tracks, given))
		return false;
	if (!ymap_require(n, "bone", "a pin", l->d))
		return false;
	out->target = tracks[0];
	out->pole = tracks[1];
	out->weight = tracks[2];
	out->weight.spline = false; /* linear in [0, 1]: choreo(5) "A pin" */
	out->has_pole = given[1];
	const ynode *aim = ymap_get(n, "aim");
	const ynode *keep = ymap_get(n, "keep");
	out->aims = aim != NULL;
	if (aim && !yread_vec3(aim, "aim", &out->aim, l->d))
		return false;
	if (aim && vec3_length(out->aim) < 1e-9) {
		diag_error(l->d, ynode_pos(aim),
			   "aim must be a direction of nonzero length");
		return false;
	}
	if (keep && !yread_bool(keep, "keep", &out->keep, l->d))
		return false;
	return true;
}

bool load_pins(loader *l, const ynode *list, character *out)
{
	if (!yread_sequence(list, "pins", l->d))
		return false;
	pin *pins = arena_array(l->out, list->count + 1, sizeof(*pins));
	if (!pins)
		return loader_out_of_memory(l);
	for (size_t i = 0; i < list->count; i++)
		if (!read_pin(l, list->items[i], &pins[i]))
			return false;
	out->pins = pins;
	out->pin_count = list->count;
	return true;
}

/* One past the last descendant of bone i: the bones are depth-first. */
static size_t subtree_end(const character *ch, size_t i)
{
	size_t end = i + 1;
	while (end < ch->bone_count && ch->bones[end].parent >= (int)i)
		end++;
	return end;
}

static bool resolve_pin(loader *l, resolver *r, size_t c, const character *ch,
			const ynode *n, pin *p)
{
	const ynode *bone_node = ymap_get(n, "bone");
	long b;
	if (!resolve_bone(r, c, bone_node, &b))
		return false;
	const character_bone *cb = &ch->bones[b];
	p->bone = (size_t)b;
	p->bone_end = subtree_end(ch, p->bone);
	if (!p->aims) {
		if (cb->parent < 0 || ch->bones[cb->parent].part != cb->part) {
			diag_error(l->d, ynode_pos(bone_node),
				   "a two-bone pin needs a bone with a parent in its own "
				   "figure: '%s' is the patriarch of figure '%s'",
				   cb->bone->name, ch->parts[cb->part].figure->name);
			return false;
		}
		p->parent = (size_t)cb->parent;
		p->parent_end = subtree_end(ch, p->parent);
	}
	return resolve_field(r, n, "target", &p->target, true) &&
	       (!p->has_pole || resolve_field(r, n, "pole", &p->pole, true));
}

bool resolve_pins(loader *l, resolver *r, const ynode *characters, model *m)
{
	for (size_t c = 0; c < m->character_count; c++) {
		const character *ch = &m->characters[c];
		const ynode *list = ymap_get(characters->items[c], "pins");
		for (size_t i = 0; i < ch->pin_count; i++)
			if (!resolve_pin(l, r, c, ch, list->items[i],
					 (pin *)&ch->pins[i])) /* the loader's own */
				return false;
	}
	return true;
}
