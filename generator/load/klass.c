/* Class files (SPEC 2.1): a nested mapping of bone roles. */
#include <string.h>

#include "loader.h"

typedef struct {
	loader *l;
	const char *roles[MAX_FIGURE_BONES];
	const ynode *nodes[MAX_FIGURE_BONES];
	int parents[MAX_FIGURE_BONES];
	size_t count;
} role_walk;

int class_role(const klass *k, const char *role)
{
	for (size_t i = 0; i < k->role_count; i++)
		if (strcmp(k->roles[i], role) == 0)
			return (int)i;
	return -1;
}

static bool add_role(role_walk *w, const ynode *key, int parent, int depth)
{
	const char *role;
	if (!yread_name(key, "bone role", &role, w->l->d))
		return false;
	if (depth > MAX_CHAIN_DEPTH) {
		diag_error(w->l->d, ynode_pos(key),
			   "bone chain deeper than %d at role '%s'",
			   MAX_CHAIN_DEPTH, role);
		return false;
	}
	if (w->count == MAX_FIGURE_BONES) {
		diag_error(w->l->d, ynode_pos(key),
			   "more than %d bone roles in a class", MAX_FIGURE_BONES);
		return false;
	}
	for (size_t i = 0; i < w->count; i++) {
		if (strcmp(w->roles[i], role) == 0) {
			diag_error(w->l->d, ynode_pos(key),
				   "role '%s' appears twice (first at line %d)",
				   role, w->nodes[i]->line);
			return false;
		}
	}
	w->roles[w->count] = role;
	w->nodes[w->count] = key;
	w->parents[w->count] = parent;
	w->count++;
	return true;
}

/* `children` is null (a leaf) or a mapping of roles to their children. */
static bool walk_roles(role_walk *w, const ynode *children, int parent,
		       int depth)
{
	if (ynode_is_null(children))
		return true;
	if (children->kind != YNODE_MAPPING) {
		diag_error(w->l->d, ynode_pos(children),
			   "the children of a role must be a mapping of roles, not %s",
			   ynode_kind_name(children));
		return false;
	}
	for (size_t i = 0; i < children->count; i++) {
		int self = (int)w->count;
		if (!add_role(w, ymap_key_node(children, i), parent, depth) ||
		    !walk_roles(w, ymap_value(children, i), self, depth + 1))
			return false;
	}
	return true;
}

const klass *make_class(loader *l, const char *name, const char *const *roles,
			const int *parents, size_t count)
{
	klass *k = arena_alloc(l->out, sizeof(*k));
	const char **r = arena_array(l->out, count, sizeof(*r));
	int *p = arena_array(l->out, count, sizeof(*p));
	if (!k || !r || !p || !(k->name = arena_strdup(l->out, name))) {
		loader_out_of_memory(l);
		return NULL;
	}
	for (size_t i = 0; i < count; i++) {
		if (!(r[i] = arena_strdup(l->out, roles[i]))) {
			loader_out_of_memory(l);
			return NULL;
		}
		p[i] = parents[i];
	}
	k->roles = r;
	k->role_parent = p;
	k->role_count = count;
	return k;
}

static const klass *parse_class(loader *l, const char *name, const ynode *root)
{
	static const char *const keys[] = {"class", "bones", NULL};
	if (!ymap_check(root, "a class", keys, l->d))
		return NULL;
	const ynode *bones = ymap_require(root, "bones", "a class", l->d);
	if (!bones)
		return NULL;
	if (bones->kind != YNODE_MAPPING || bones->count != 1) {
		diag_error(l->d, ynode_pos(bones),
			   "bones of a class must be a mapping with one root role");
		return NULL;
	}
	role_walk *w = arena_alloc(l->scratch, sizeof(*w));
	if (!w) {
		loader_out_of_memory(l);
		return NULL;
	}
	w->l = l;
	if (!walk_roles(w, bones, -1, 1))
		return NULL;
	return make_class(l, name, w->roles, w->parents, w->count);
}

const klass *load_class(loader *l, const char *name, const ynode *ref)
{
	bool seen;
	const klass *k = loader_cached(l, &l->classes, name, &seen);
	if (seen)
		return k;
	const ynode *root = loader_read(l, LIB_CLASS, name, ref);
	k = root ? parse_class(l, name, root) : NULL;
	return loader_cache(l, &l->classes, name, (void *)k) ? k : NULL;
}
