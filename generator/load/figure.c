/* Figure files (choreo(5) "FIGURE FILES"): a tree of bones, mapped onto its
 * class by role. */
#include <assert.h>
#include <string.h>

#include "loader.h"
#include "rotations.h"

typedef struct {
	loader *l;
	bone *bones; /* MAX_FIGURE_BONES, an allocation of its own */
	const ynode *names[MAX_FIGURE_BONES];
	const ynode *roles[MAX_FIGURE_BONES]; /* the `as` node, or the name */
	const char *role_names[MAX_FIGURE_BONES];
	size_t count;
} bone_walk;

static const char *const bone_keys[] = {
	"name",	 "as",	    "position", "extent",   "radius",  "rotate",   "shape",
	"color", "texture", "diffuse",	"specular", "visible", "children", NULL};

static bool is_zero(vec3 v)
{
	return v.x == 0 && v.y == 0 && v.z == 0;
}

/* The rest triples' product; a zero triple is left out, so that one triple
 * gives its own matrix exactly. */
static void set_rest_matrix(bone *b)
{
	b->rest_matrix = affine_roll_tilt_swivel(b->rest[0].x, b->rest[0].y,
						 b->rest[0].z);
	b->rest_is_identity = is_zero(b->rest[0]);
	for (int t = 1; t < ROTATIONS_MAX; t++) {
		if (is_zero(b->rest[t]))
			continue;
		affine r = affine_roll_tilt_swivel(b->rest[t].x, b->rest[t].y,
						   b->rest[t].z);
		b->rest_matrix = b->rest_is_identity ? r : affine_then(b->rest_matrix, r);
		b->rest_is_identity = false;
	}
}

static bool read_color(loader *l, const ynode *n, const char *what, double max, vec3 *out)
{
	return yread_vec3_in(n, what, 0, max, out, l->d);
}

/* A shape or texture: a POV-Ray identifier. One written in another case
 * than its declaration ('ball') is not one, and is told which it is. */
static bool read_declared(loader *l, const ynode *n, const char *what, const char **out)
{
	char hint[DIAG_HINT_MAX];
	if (n->kind == YNODE_SCALAR && !is_ident(n->text) &&
	    diag_hint(hint, n->text, l->declared, l->declared_count)[0]) {
		diag_error(
			l->d, ynode_pos(n),
			"%s '%.40s' is not a POV-Ray identifier ([A-Z][A-Za-z0-9_], at "
			"most 40)%s",
			what, n->text, hint);
		return false;
	}
	return yread_ident(n, what, out, l->d);
}

bool read_surface(loader *l, const ynode *n, const char *what, surface *out)
{
	const ynode *shape = ymap_get(n, "shape");
	const ynode *texture = ymap_get(n, "texture");
	const ynode *color = ymap_get(n, "color");
	const ynode *diffuse = ymap_get(n, "diffuse");
	const ynode *specular = ymap_get(n, "specular");
	surface *b = out;
	*b = (surface){"Limb", NULL, {0.8, 0.8, 0.8}, 0.6, 0, false};
	if (shape && !read_declared(l, shape, "shape", &b->shape))
		return false;
	if (texture && color) {
		diag_error(l->d, ynode_pos(color), "%s takes color or texture, not both",
			   what);
		return false;
	}
	if (texture && !read_declared(l, texture, "texture", &b->texture))
		return false;
	if (color && !read_color(l, color, "color", 1, &b->color))
		return false;
	if (diffuse && !yread_number_in(diffuse, "diffuse", 0, 1, &b->diffuse, l->d))
		return false;
	if (specular && !yread_number_in(specular, "specular", 0, 1, &b->specular, l->d))
		return false;
	b->finish_given = diffuse || specular;
	char hint[DIAG_HINT_MAX];
	if (!loader_declared(l, b->shape)) {
		diag_error(l->d, ynode_pos(shape ? shape : n),
			   "shape '%s' is not declared by any included file%s", b->shape,
			   diag_hint(hint, b->shape, l->declared, l->declared_count));
		return false;
	}
	loader_uses_shape(l, b->shape);
	if (b->texture && !loader_declared(l, b->texture)) {
		diag_error(l->d, ynode_pos(texture),
			   "texture '%s' is not declared by any included file%s",
			   b->texture,
			   diag_hint(hint, b->texture, l->declared, l->declared_count));
		return false;
	}
	return true;
}

static affine shape_to_bone(const bone *b)
{
	double length = vec3_length(b->extent);
	if (length == 0)
		return affine_identity();
	return affine_then(affine_scale(vec3_make(b->radius_x, length, b->radius_z)),
			   affine_align_y(b->extent));
}

/* `radius`: one positive number, or [x, z], the half-widths along the bone's
 * own x and z (a plate, a visor). */
static bool read_radius(loader *l, const ynode *n, bone *b)
{
	const ynode *v[2];
	return yread_one_or_pair(n, "radius", "a list of 2 numbers [x, z]", "", v,
				 l->d) &&
	       yread_positive(v[0], "radius", &b->radius_x, l->d) &&
	       yread_positive(v[1], "radius", &b->radius_z, l->d);
}

static bool read_geometry(loader *l, const ynode *n, bone *b, const bone *parent)
{
	const ynode *position = ymap_get(n, "position");
	const ynode *extent = ymap_get(n, "extent");
	const ynode *radius = ymap_get(n, "radius");
	const ynode *rotate = ymap_get(n, "rotate");
	const ynode *visible = ymap_get(n, "visible");
	b->position = parent ? parent->extent : vec3_make(0, 0, 0);
	b->radius_x = b->radius_z = 0.05;
	b->visible = true;
	if (position && !yread_vec3(position, "position", &b->position, l->d))
		return false;
	if (extent && !yread_vec3(extent, "extent", &b->extent, l->d))
		return false;
	if (radius && !read_radius(l, radius, b))
		return false;
	if (rotate && !read_rotate(l, rotate, b->rest))
		return false;
	if (visible && !yread_bool(visible, "visible", &b->visible, l->d))
		return false;
	b->to_bone = shape_to_bone(b);
	set_rest_matrix(b);
	return true;
}

static bool walk_bone(bone_walk *w, const ynode *n, int parent, int depth);

static bool walk_children(bone_walk *w, const ynode *children, int self, int depth)
{
	if (!yread_sequence(children, "children", w->l->d))
		return false;
	for (size_t i = 0; i < children->count; i++)
		if (!walk_bone(w, children->items[i], self, depth + 1))
			return false;
	return true;
}

static bool add_bone(bone_walk *w, const ynode *n, int parent, int depth)
{
	loader *l = w->l;
	const ynode *name = ymap_require(n, "name", "a bone", l->d);
	if (!name)
		return false;
	if (w->count == MAX_FIGURE_BONES || depth > MAX_CHAIN_DEPTH) {
		diag_error(l->d, ynode_pos(name),
			   w->count == MAX_FIGURE_BONES ? "more than %d bones in a figure"
							: "bone chain deeper than %d",
			   w->count == MAX_FIGURE_BONES ? MAX_FIGURE_BONES
							: MAX_CHAIN_DEPTH);
		return false;
	}
	assert(parent < (int)w->count); /* parents first */
	bone *b = &w->bones[w->count];
	if (!yread_name(name, "bone name", &b->name, l->d))
		return false;
	for (size_t i = 0; i < w->count; i++) {
		if (strcmp(w->bones[i].name, b->name) == 0) {
			diag_error(l->d, ynode_pos(name),
				   "bone name '%s' is used twice (first at line %d)",
				   b->name, w->names[i]->line);
			return false;
		}
	}
	const ynode *as = ymap_get(n, "as");
	w->roles[w->count] = as ? as : name;
	w->role_names[w->count] = b->name;
	if (as && !yread_name(as, "as", &w->role_names[w->count], l->d))
		return false;
	w->names[w->count] = name;
	b->parent = parent;
	return read_geometry(l, n, b, parent < 0 ? NULL : &w->bones[parent]) &&
	       read_surface(l, n, "a bone", &b->look);
}

static bool walk_bone(bone_walk *w, const ynode *n, int parent, int depth)
{
	if (!ymap_check(n, "a bone", bone_keys, w->l->d) ||
	    !add_bone(w, n, parent, depth))
		return false;
	int self = (int)w->count++;
	const ynode *children = ymap_get(n, "children");
	return !children || ynode_is_null(children) ||
	       walk_children(w, children, self, depth);
}

static const char *role_of(const klass *k, int role)
{
	assert(role < 0 || (size_t)role < k->role_count);
	return role < 0 ? "(none)" : k->roles[role];
}

/* Every bone plays one role of k, once, under the role's parent; all covered. */
static bool map_roles(bone_walk *w, const klass *k, const ynode *class_node)
{
	loader *l = w->l;
	int played_by[MAX_FIGURE_BONES];
	for (size_t r = 0; r < k->role_count; r++)
		played_by[r] = -1;
	for (size_t i = 0; i < w->count; i++) {
		bone *b = &w->bones[i];
		int role = class_role(k, w->role_names[i]);
		if (role < 0) {
			char hint[DIAG_HINT_MAX];
			diag_error(l->d, ynode_pos(w->roles[i]),
				   "bone '%s': class '%s' has no role '%s'%s", b->name,
				   k->name, w->role_names[i],
				   diag_hint(hint, w->role_names[i], k->roles,
					     k->role_count));
			return false;
		}
		if (played_by[role] >= 0) {
			diag_error(l->d, ynode_pos(w->roles[i]),
				   "bone '%s' plays role '%s', already played by '%s'",
				   b->name, k->roles[role],
				   w->bones[played_by[role]].name);
			return false;
		}
		played_by[role] = (int)i;
		b->role = role;
		int parent_role = b->parent < 0 ? -1 : w->bones[b->parent].role;
		if (parent_role != k->role_parent[role]) {
			diag_error(l->d, ynode_pos(w->names[i]),
				   "bone '%s' (role '%s') hangs from %s%s%s (role '%s'), "
				   "but class '%s' hangs role '%s' from '%s'",
				   b->name, k->roles[role], b->parent < 0 ? "" : "'",
				   b->parent < 0 ? "the figure"
						 : w->bones[b->parent].name,
				   b->parent < 0 ? "" : "'", role_of(k, parent_role),
				   k->name, k->roles[role],
				   role_of(k, k->role_parent[role]));
			return false;
		}
	}
	for (size_t r = 0; r < k->role_count; r++) {
		if (played_by[r] < 0) {
			diag_error(l->d, ynode_pos(class_node),
				   "no bone plays role '%s' of class '%s'", k->roles[r],
				   k->name);
			return false;
		}
	}
	return true;
}

static const klass *figure_class(bone_walk *w, const char *name, const ynode *class_node)
{
	loader *l = w->l;
	if (class_node) {
		const char *class_name;
		if (!yread_name(class_node, "class", &class_name, l->d))
			return NULL;
		const klass *k = load_class(l, class_name, class_node);
		return k && map_roles(w, k, class_node) ? k : NULL;
	}
	int parents[MAX_FIGURE_BONES];
	for (size_t i = 0; i < w->count; i++) {
		parents[i] = w->bones[i].parent;
		w->bones[i].role = (int)i;
		for (size_t j = 0; j < i; j++) {
			if (strcmp(w->role_names[i], w->role_names[j]) == 0) {
				diag_error(l->d, ynode_pos(w->roles[i]),
					   "bones '%s' and '%s' both play role '%s'",
					   w->bones[j].name, w->bones[i].name,
					   w->role_names[i]);
				return NULL;
			}
		}
	}
	return make_class(l, name, w->role_names, parents, w->count);
}

static bone_walk *new_walk(loader *l)
{
	bone_walk *w = arena_alloc(l->scratch, sizeof(*w));
	if (w &&
	    !(w->bones = arena_array(l->scratch, MAX_FIGURE_BONES, sizeof(*w->bones))))
		return NULL;
	return w;
}

static const void *parse_figure(loader *l, const char *name, const ynode *root)
{
	static const char *const keys[] = {"figure", "class", "patriarch", NULL};
	if (!ymap_check(root, "a figure", keys, l->d))
		return NULL;
	const ynode *patriarch = ymap_require(root, "patriarch", "a figure", l->d);
	/* one walk for every figure: 256 bones' room, reused, not one per
	 * figure; the bones apart, so that a sanitizer sees past their end */
	if (!l->figure_walk && !(l->figure_walk = new_walk(l))) {
		loader_out_of_memory(l);
		return NULL;
	}
	bone_walk *w = l->figure_walk;
	bone *room = w->bones;
	memset(w, 0, sizeof(*w));
	memset(room, 0, MAX_FIGURE_BONES * sizeof(*room));
	w->bones = room;
	w->l = l;
	if (!patriarch || !walk_bone(w, patriarch, -1, 1))
		return NULL;
	const klass *k = figure_class(w, name, ymap_get(root, "class"));
	figure_source *src = arena_alloc(l->out, sizeof(*src));
	bone *bones = arena_array(l->out, w->count, sizeof(*bones));
	const ynode **names = arena_array(l->scratch, w->count, sizeof(*names));
	if (!k)
		return NULL;
	if (!src || !bones || !names ||
	    !(src->figure.name = arena_strdup(l->out, name))) {
		loader_out_of_memory(l);
		return NULL;
	}
	for (size_t i = 0; i < w->count; i++) {
		bones[i] = w->bones[i];
		names[i] = w->names[i];
		bones[i].name = arena_strdup(l->out, w->bones[i].name);
		surface *look = &bones[i].look;
		look->shape = arena_strdup(l->out, look->shape);
		if (look->texture)
			look->texture = arena_strdup(l->out, look->texture);
		if (!bones[i].name || !look->shape ||
		    (w->bones[i].look.texture && !look->texture)) {
			loader_out_of_memory(l);
			return NULL;
		}
	}
	src->figure.klass = k;
	src->figure.bones = bones;
	src->figure.bone_count = w->count;
	src->figure.patriarch_length = vec3_length(bones[0].extent);
	src->figure.ordinal = l->figures_loaded++;
	src->bone_names = names;
	return src;
}

const figure_source *load_figure(loader *l, const char *name, const ynode *ref)
{
	return loader_load(l, &l->figures, LIB_FIGURE, name, ref, parse_figure);
}
