/* Class files (choreo(5) "CLASS FILES"): a nested mapping of bone roles. */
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

int read_class_role(loader *l, const ynode *node, const char *what, const klass *k,
		    const char *before, const char *name, const char *after)
{
	const char *role;
	if (!yread_name(node, what, &role, l->d))
		return -1;
	int r = class_role(k, role);
	if (r < 0) {
		char hint[DIAG_HINT_MAX];
		diag_error(l->d, ynode_pos(node), "unknown bone role '%s' in %s'%s'%s%s",
			   role, before, name, after,
			   diag_hint(hint, role, k->roles, k->role_count));
	}
	return r;
}

static bool add_role(role_walk *w, const ynode *key, int parent, int depth)
{
	const char *role;
	if (!yread_name(key, "bone role", &role, w->l->d))
		return false;
	if (depth > MAX_CHAIN_DEPTH) {
		diag_error(w->l->d, ynode_pos(key),
			   "bone chain deeper than %d at role '%s'", MAX_CHAIN_DEPTH,
			   role);
		return false;
	}
	if (w->count == MAX_FIGURE_BONES) {
		diag_error(w->l->d, ynode_pos(key), "more than %d bone roles in a class",
			   MAX_FIGURE_BONES);
		return false;
	}
	for (size_t i = 0; i < w->count; i++) {
		if (strcmp(w->roles[i], role) == 0) {
			diag_error(w->l->d, ynode_pos(key),
				   "role '%s' appears twice (first at line %d)", role,
				   w->nodes[i]->line);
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
static bool walk_roles(role_walk *w, const ynode *children, int parent, int depth)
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

/* A role named in the mirror pairs: a known role, not met in another pair. */
static int mirror_role(loader *l, const klass *k, const ynode *n, const int *partner)
{
	const char *role;
	if (!yread_name(n, "bone role", &role, l->d))
		return -1;
	int r = class_role(k, role);
	if (r < 0) {
		char hint[DIAG_HINT_MAX];
		diag_error(l->d, ynode_pos(n),
			   "unknown bone role '%s' in the mirror pairs of class '%s'%s",
			   role, k->name, diag_hint(hint, role, k->roles, k->role_count));
		return -1;
	}
	if (partner[r] >= 0) {
		diag_error(l->d, ynode_pos(n),
			   "role '%s' is in two mirror pairs of class '%s'", role,
			   k->name);
		return -1;
	}
	return r;
}

/* `mirror: {l_thigh: r_thigh, ...}`: each pair once, a role in at most one
 * pair and never with itself; an unpaired role is its own mirror. */
static bool read_mirror(loader *l, const ynode *pairs, klass *k)
{
	if (pairs->kind != YNODE_MAPPING) {
		diag_error(l->d, ynode_pos(pairs),
			   "mirror must be a mapping of role pairs, not %s",
			   ynode_kind_name(pairs));
		return false;
	}
	int *partner = arena_array(l->out, k->role_count, sizeof(*partner));
	if (!partner)
		return loader_out_of_memory(l);
	for (size_t i = 0; i < k->role_count; i++)
		partner[i] = -1;
	for (size_t i = 0; i < pairs->count; i++) {
		int a = mirror_role(l, k, ymap_key_node(pairs, i), partner);
		if (a < 0)
			return false;
		const ynode *other = ymap_value(pairs, i);
		if (other->kind == YNODE_SCALAR &&
		    strcmp(other->text, k->roles[a]) == 0) {
			diag_error(l->d, ynode_pos(other),
				   "role '%s' is paired with itself in the mirror pairs "
				   "of class '%s'",
				   k->roles[a], k->name);
			return false;
		}
		partner[a] = a; /* taken, while its partner is read */
		int b = mirror_role(l, k, other, partner);
		if (b < 0)
			return false;
		partner[a] = b;
		partner[b] = a;
	}
	for (size_t i = 0; i < k->role_count; i++)
		if (partner[i] < 0)
			partner[i] = (int)i;
	k->mirror_of = partner;
	return true;
}

static const void *parse_class(loader *l, const char *name, const ynode *root)
{
	static const char *const keys[] = {"class", "bones", "mirror", NULL};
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
	const klass *k = make_class(l, name, w->roles, w->parents, w->count);
	const ynode *mirror = ymap_get(root, "mirror");
	if (k && mirror && !read_mirror(l, mirror, (klass *)k))
		return NULL;
	return k;
}

const klass *load_class(loader *l, const char *name, const ynode *ref)
{
	return loader_load(l, &l->classes, LIB_CLASS, name, ref, parse_class);
}
