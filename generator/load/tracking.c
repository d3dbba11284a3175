#include "tracking.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A name in a sorted table: what it names and where. */
typedef struct {
	const char *name;
	int part; /* bones: the figure part; characters: 0 */
	size_t index;
} entry;

static int by_name_part_index(const void *x, const void *y)
{
	const entry *a = x, *b = y;
	int order = strcmp(a->name, b->name);
	if (order)
		return order;
	if (a->part != b->part)
		return a->part < b->part ? -1 : 1;
	return (a->index > b->index) - (a->index < b->index);
}

/* The first entry of (name, part), part -1 for any part; NULL if none. */
static const entry *find(const entry *table, size_t count, const char *name, int part)
{
	size_t lo = 0, hi = count;
	entry key = {name, part, 0};
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (by_name_part_index(&table[mid], &key) < 0)
			lo = mid + 1;
		else
			hi = mid;
	}
	if (lo == count || strcmp(table[lo].name, name) != 0 ||
	    (part >= 0 && table[lo].part != part))
		return NULL;
	return &table[lo];
}

struct resolver {
	loader *l;
	const model *m;
	entry *characters;
	entry **bones;	     /* per character, built when first needed */
	size_t *first_world; /* per character: its first bone's world index */
};

static bool make_tables(resolver *r)
{
	const model *m = r->m;
	r->characters = arena_array(r->l->scratch, m->character_count + 1, sizeof(entry));
	r->bones = arena_array(r->l->scratch, m->character_count + 1, sizeof(entry *));
	r->first_world = arena_array(r->l->scratch, m->character_count + 1,
				     sizeof(size_t));
	if (!r->characters || !r->bones || !r->first_world)
		return loader_out_of_memory(r->l);
	size_t world = 0;
	for (size_t i = 0; i < m->character_count; i++) {
		r->characters[i] = (entry){m->characters[i].name, 0, i};
		r->first_world[i] = world;
		world += m->characters[i].bone_count;
	}
	qsort(r->characters, m->character_count, sizeof(entry), by_name_part_index);
	return true;
}

static const entry *bone_table(resolver *r, size_t c)
{
	const character *ch = &r->m->characters[c];
	if (r->bones[c])
		return r->bones[c];
	entry *t = arena_array(r->l->scratch, ch->bone_count + 1, sizeof(*t));
	if (!t) {
		loader_out_of_memory(r->l);
		return NULL;
	}
	for (size_t i = 0; i < ch->bone_count; i++)
		t[i] = (entry){ch->bones[i].bone->name, ch->bones[i].part, i};
	qsort(t, ch->bone_count, sizeof(*t), by_name_part_index);
	return r->bones[c] = t;
}

/* Names in file order, for a did-you-mean (an error's path only). */
static const char **character_names(resolver *r)
{
	const char **names = arena_array(r->l->scratch, r->m->character_count + 1,
					 sizeof(*names));
	for (size_t i = 0; names && i < r->m->character_count; i++)
		names[i] = r->m->characters[i].name;
	return names;
}

static const char **part_names(resolver *r, const character *ch)
{
	const char **names = arena_array(r->l->scratch, ch->part_count + 1,
					 sizeof(*names));
	for (size_t i = 0; names && i < ch->part_count; i++)
		names[i] = ch->parts[i].figure->name;
	return names;
}

static const char **bone_names(resolver *r, const character *ch, int part, size_t *count)
{
	const char **names = arena_array(r->l->scratch, ch->bone_count + 1,
					 sizeof(*names));
	*count = 0;
	for (size_t i = 0; names && i < ch->bone_count; i++)
		if (ch->bones[i].part == part)
			names[(*count)++] = ch->bones[i].bone->name;
	return names;
}

static bool find_character(resolver *r, const ynode *n, size_t *out)
{
	const char *name;
	if (!yread_name(n, "character", &name, r->l->d))
		return false;
	const entry *e = find(r->characters, r->m->character_count, name, -1);
	if (e) {
		*out = e->index;
		return true;
	}
	const char **names = character_names(r);
	if (!names)
		return loader_out_of_memory(r->l);
	char hint[DIAG_HINT_MAX];
	diag_error(r->l->d, ynode_pos(n), "unknown character '%s'%s", name,
		   diag_hint(hint, name, names, r->m->character_count));
	return false;
}

/* FIGURE/BONE or BONE into its two names (figure NULL without one). */
static bool split_bone(resolver *r, const ynode *n, char *figure_name, char *bone_name)
{
	const char *text;
	if (!yread_string(n, "bone", &text, r->l->d))
		return false;
	const char *slash = strchr(text, '/');
	size_t figure_length = slash ? (size_t)(slash - text) : 0;
	const char *rest = slash ? slash + 1 : text;
	bool ok = figure_length <= MAX_NAME_LENGTH && strlen(rest) <= MAX_NAME_LENGTH;
	if (ok) {
		memcpy(figure_name, text, figure_length);
		figure_name[figure_length] = '\0';
		strcpy(bone_name, rest);
		ok = (!slash || is_name(figure_name)) && is_name(bone_name);
	}
	if (!ok)
		diag_error(r->l->d, ynode_pos(n),
			   "bone must be FIGURE/BONE or BONE, each a name "
			   "(" NAME_RULE "), not '%s'",
			   text);
	return ok;
}

/* The part of character c whose figure is `figure`, or -1 (reported). With
 * substitution off, a bone named like the figure stands in: *stand_in. */
static int find_part(resolver *r, size_t c, const ynode *n, const char *figure_name,
		     long *stand_in)
{
	const character *ch = &r->m->characters[c];
	*stand_in = -1;
	for (size_t i = 0; i < ch->part_count; i++)
		if (strcmp(ch->parts[i].figure->name, figure_name) == 0)
			return (int)i;
	const entry *table = bone_table(r, c);
	if (!table)
		return -1;
	const entry *e = ch->substitute ? NULL
					: find(table, ch->bone_count, figure_name, -1);
	if (e) {
		*stand_in = (long)e->index;
		return -1;
	}
	const char **names = part_names(r, ch);
	if (!names) {
		loader_out_of_memory(r->l);
		return -1;
	}
	char hint[DIAG_HINT_MAX];
	diag_error(r->l->d, ynode_pos(n), "character '%s' has no figure '%s'%s", ch->name,
		   figure_name, diag_hint(hint, figure_name, names, ch->part_count));
	return -1;
}

/* The first bone of the figure `substitute` in the character, or NULL. */
static const char *substitute_root(const character *ch, const char *substitute, int part)
{
	for (size_t j = 0; j < ch->bone_count; j++) {
		int k = ch->bones[j].part;
		if (k != part && strcmp(ch->parts[k].figure->name, substitute) == 0)
			return ch->bones[j].bone->name;
	}
	return NULL;
}

/* A hint for a name too far from every bone for diag_hint: the part's bone
 * whose name ends in `_WORD` (`robo_head` for `head`) and, when a substitute
 * stands in its place, that figure's first bone (`robo_head/dome`). */
static const char *suffix_hint(const character *ch, int part, const char *word, char *out)
{
	size_t n = strlen(word);
	const char *prefix = part ? ch->parts[part].figure->name : "";
	out[0] = '\0';
	for (size_t i = 0; i < ch->bone_count; i++) {
		const char *name = ch->bones[i].bone->name;
		size_t len = strlen(name);
		if (ch->bones[i].part != part || len <= n + 1 ||
		    name[len - n - 1] != '_' || strcmp(name + len - n, word) != 0)
			continue;
		const char *root = substitute_root(ch, name, part);
		if (root)
			snprintf(out, DIAG_HINT_MAX,
				 "; did you mean '%s%s%s' or '%s/%s'?", prefix,
				 part ? "/" : "", name, name, root);
		else
			snprintf(out, DIAG_HINT_MAX, "; did you mean '%s%s%s'?", prefix,
				 part ? "/" : "", name);
		break;
	}
	return out;
}

static bool find_bone(resolver *r, size_t c, const ynode *n, long *out)
{
	char figure_name[MAX_NAME_LENGTH + 1], bone_name[MAX_NAME_LENGTH + 1];
	if (!split_bone(r, n, figure_name, bone_name))
		return false;
	int part = 0;
	if (figure_name[0]) {
		part = find_part(r, c, n, figure_name, out);
		if (part < 0)
			return *out >= 0;
	}
	const character *ch = &r->m->characters[c];
	const entry *table = bone_table(r, c);
	if (!table)
		return false;
	const entry *e = find(table, ch->bone_count, bone_name, part);
	if (e) {
		*out = (long)e->index;
		return true;
	}
	size_t count;
	const char **names = bone_names(r, ch, part, &count);
	if (!names)
		return loader_out_of_memory(r->l);
	char hint[DIAG_HINT_MAX];
	if (!*diag_hint(hint, bone_name, names, count))
		suffix_hint(ch, part, bone_name, hint);
	diag_error(r->l->d, ynode_pos(n),
		   "figure '%s' of character '%s' has no bone '%s'%s",
		   ch->parts[part].figure->name, ch->name, bone_name, hint);
	return false;
}

bool resolve_target(resolver *r, const ynode *n, bool to_patriarch, track_target *t)
{
	const ynode *bone_node = ymap_get(n, "bone");
	if (!find_character(r, ymap_get(n, "character"), &t->character))
		return false;
	t->bone = to_patriarch ? 0 : -1; /* the patriarch's end, the path position */
	if (bone_node && !find_bone(r, t->character, bone_node, &t->bone))
		return false;
	t->world = r->first_world[t->character] + (size_t)(t->bone < 0 ? 0 : t->bone);
	return true;
}

bool resolve_bone(resolver *r, size_t c, const ynode *n, long *out)
{
	return find_bone(r, c, n, out);
}

resolver *resolver_new(loader *l, const model *m)
{
	resolver *r = arena_alloc(l->scratch, sizeof(*r));
	if (!r) {
		loader_out_of_memory(l);
		return NULL;
	}
	r->l = l;
	r->m = m;
	return make_tables(r) ? r : NULL;
}

bool resolve_field(resolver *r, const ynode *camera_node, const char *field,
		   const track *t, bool to_patriarch)
{
	const ynode *keys = ymap_get(camera_node, "keys");
	const ynode *const *items = keys ? (const ynode *const *)keys->items
					 : &camera_node;
	size_t count = keys ? keys->count : 1, j = 0;
	for (size_t i = 0; i < count; i++) {
		const ynode *v = ymap_get(items[i], field);
		if (!v)
			continue;
		const track_key *key = &t->keys[j++];
		/* the loader's own key, still being filled */
		track_target *target = (track_target *)key->target;
		if (target && !resolve_target(r, v, to_patriarch, target))
			return false;
	}
	return true;
}

bool resolve_camera_tracking(resolver *r, const ynode *camera_node, model *m)
{
	return resolve_field(r, camera_node, "location", &m->camera.location, false) &&
	       resolve_field(r, camera_node, "look_at", &m->camera.look_at, true);
}
