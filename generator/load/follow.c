/* A path's `follow:` (choreo(5) "A path"): contact roles resolved to bones and chains. */
#include "follow.h"

#include <string.h>

#include "yread.h"

/* With follow, `at` only at the start: the static field or the first key. */
static bool check_at_only_first(loader *l, const ynode *path)
{
	const ynode *keys = ymap_get(path, "keys");
	if (!keys)
		return true;
	for (size_t i = 1; i < keys->count; i++) {
		const ynode *at = ymap_get(keys->items[i], "at");
		if (at) {
			diag_error(l->d, ynode_pos(at),
				   "a path that follows contacts takes 'at' only at its "
				   "start, not in a later key");
			return false;
		}
	}
	return true;
}

/* The character bone of the own figure (part 0) playing `role`, or -1. */
static int own_bone(const character *c, int role)
{
	for (size_t i = 0; i < c->bone_count; i++)
		if (c->bones[i].part == 0 && c->bones[i].bone->role == role)
			return (int)i;
	return -1;
}

/* The nearest ancestor of the own figure's bone playing `role` that is in the
 * character: the bone a substitute replaced, which leaves its children out. */
static const char *replaced_above(const character *c, int role)
{
	const figure *f = c->parts[0].figure;
	int b = 0;
	while (b < (int)f->bone_count && f->bones[b].role != role)
		b++;
	for (int up = b < (int)f->bone_count ? f->bones[b].parent : -1; up >= 0;
	     up = f->bones[up].parent)
		if (own_bone(c, f->bones[up].role) >= 0)
			return f->bones[up].name;
	return "?";
}

static bool read_roles(loader *l, const ynode *list, const character *c, int *bones)
{
	const klass *k = c->parts[0].figure->klass;
	for (size_t i = 0; i < list->count; i++) {
		const ynode *item = list->items[i];
		int r = read_class_role(l, item, "contact role", k, "follow (class ",
					k->name, ")");
		if (r < 0)
			return false;
		const char *role = item->text;
		for (size_t j = 0; j < i; j++) {
			if (strcmp(list->items[j]->text, role) == 0) {
				diag_error(l->d, ynode_pos(item),
					   "contact role '%s' is named twice in follow",
					   role);
				return false;
			}
		}
		bones[i] = own_bone(c, r);
		if (bones[i] < 0) {
			diag_error(l->d, ynode_pos(item),
				   "contact role '%s' is not in the character: it hangs "
				   "below '%s', which a substitute replaces",
				   role, replaced_above(c, r));
			return false;
		}
	}
	return true;
}

/* The contact bones and their ancestors, ascending, with parents in chain. */
static bool build_chain(loader *l, character *c, const int *bones, size_t count)
{
	bool *needed = arena_array(l->scratch, c->bone_count, sizeof(*needed));
	int *at = arena_array(l->scratch, c->bone_count, sizeof(*at));
	if (!needed || !at)
		return loader_out_of_memory(l);
	for (size_t i = 0; i < count; i++)
		for (int b = bones[i]; b >= 0 && !needed[b]; b = c->bones[b].parent)
			needed[b] = true;
	size_t n = 0;
	for (size_t b = 0; b < c->bone_count; b++)
		n += needed[b];
	int *chain = arena_array(l->out, n, sizeof(*chain));
	int *parent = arena_array(l->out, n, sizeof(*parent));
	int *contacts = arena_array(l->out, count, sizeof(*contacts));
	if (!chain || !parent || !contacts)
		return loader_out_of_memory(l);
	size_t k = 0;
	for (size_t b = 0; b < c->bone_count; b++) {
		if (!needed[b])
			continue;
		int p = c->bones[b].parent;
		at[b] = (int)k;
		chain[k] = (int)b;
		parent[k++] = p < 0 ? -1 : at[p];
	}
	for (size_t i = 0; i < count; i++)
		contacts[i] = at[bones[i]];
	c->follow.count = count;
	c->follow.contacts = contacts;
	c->follow.chain_count = n;
	c->follow.chain = chain;
	c->follow.chain_parent = parent;
	return true;
}

bool load_follow(loader *l, const ynode *path, character *c)
{
	const ynode *list = path ? ymap_get(path, "follow") : NULL;
	if (!list)
		return true;
	if (!yread_some(list, "follow", "follow must name at least one contact role",
			l->d))
		return false;
	if (!check_at_only_first(l, path))
		return false;
	int *bones = arena_array(l->scratch, list->count, sizeof(*bones));
	c->follow.at = ynode_pos(list);
	c->follow.at.file = arena_strdup(l->out, c->follow.at.file);
	if (!bones || !c->follow.at.file)
		return loader_out_of_memory(l);
	return read_roles(l, list, c, bones) && build_chain(l, c, bones, list->count);
}
