#include "plan.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../base/arena.h"

static bool name_char(unsigned char c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
	       (c >= '0' && c <= '9') || c == '_' || c == '-';
}

void import_make_name(const char *raw, char out[MAX_NAME_LENGTH + 1])
{
	size_t n = 0;
	const unsigned char *s = (const unsigned char *)raw;
	if ((*s >= '0' && *s <= '9') || *s == '-')
		out[n++] = '_';
	while (*s && n < MAX_NAME_LENGTH) {
		out[n++] = name_char(*s) ? (char)*s : '_';
		if (*s++ >= 0xc0) /* the rest of a UTF-8 sequence */
			while ((*s & 0xc0) == 0x80)
				s++;
	}
	if (n == 0)
		out[n++] = '_';
	out[n] = '\0';
}

/* ---- the skeleton ---------------------------------------------------------- */

typedef struct {
	int *first_child, *next_sibling; /* per take node, -1 for none */
} tree;

/* The names no bone may have (import_plan_make_avoiding). */
typedef struct {
	const char *const *names;
	size_t count;
} taken_names;

static bool is_taken(const taken_names *taken, const char *name)
{
	for (size_t i = 0; i < taken->count; i++)
		if (strcmp(taken->names[i], name) == 0)
			return true;
	return false;
}

/* Makes bone i's name from raw, with the smallest free suffix when taken by
 * one of the bones named before (the `named` first ones of `order`) or by a
 * figure of the library. */
static void name_bone(import_plan *p, const int *order, int named, const char *raw,
		      const taken_names *taken)
{
	char base[MAX_NAME_LENGTH + 1];
	import_make_name(raw, base);
	import_bone *b = &p->bones[order[named]];
	memcpy(b->name, base, sizeof(base));
	for (long k = 2;; k++) {
		bool clash = is_taken(taken, b->name);
		for (int i = 0; i < named && !clash; i++)
			clash = strcmp(p->bones[order[i]].name, b->name) == 0;
		if (!clash)
			return;
		char suffix[24];
		int len = snprintf(suffix, sizeof(suffix), "_%ld", k);
		size_t keep = strlen(base);
		if (keep > (size_t)(MAX_NAME_LENGTH - len))
			keep = (size_t)(MAX_NAME_LENGTH - len);
		memcpy(b->name, base, keep);
		memcpy(b->name + keep, suffix, (size_t)len + 1);
	}
}

static vec3 converted(const double offset[3], double scale)
{
	return vec3_make(offset[0] * scale, offset[1] * scale, -offset[2] * scale);
}

/* slot of a rotation axis inside a triple: x tilt, y roll, z swivel */
static const int slot_of_axis[3] = {1, 0, 2};

/* The joint's rotation channels as triples: c1 c2 c3 apply c3 first; a new
 * triple starts whenever the next axis cannot follow inside the current one. */
static void pack_rotations(const bvh_node *n, import_bone *b)
{
	int last_slot = 3;
	for (int i = n->channel_count - 1; i >= 0; i--) {
		const bvh_channel *c = &n->channels[i];
		int column = (int)n->first_column + i;
		if (!c->rotation) {
			b->translate_column[c->axis] = column;
			continue;
		}
		int slot = slot_of_axis[c->axis];
		if (b->triple_count == 0 || slot <= last_slot) {
			import_triple *t = &b->triples[b->triple_count++];
			t->column[0] = t->column[1] = t->column[2] = -1;
		}
		b->triples[b->triple_count - 1].column[slot] = column;
		last_slot = slot;
	}
}

static import_bone *new_bone(import_plan *p, int parent, int node)
{
	import_bone *b = &p->bones[p->bone_count++];
	memset(b, 0, sizeof(*b));
	b->parent = parent;
	b->node = node;
	b->link_to = -1;
	b->translate_column[0] = b->translate_column[1] = b->translate_column[2] = -1;
	return b;
}

static diag_pos node_pos(const import_plan *p, const bvh_node *n)
{
	return (diag_pos){p->path, n->line, n->column};
}

static bool too_many_bones(const import_plan *p, const bvh_node *n, diag_list *d)
{
	diag_error(d, node_pos(p, n),
		   "more than %d bones: the joints and the links to their "
		   "further children",
		   MAX_FIGURE_BONES);
	return false;
}

/* A link bone hangs one below its joint: past the deepest chain choreo reads
 * when the joint is at the deepest the BVH reader allows. */
static bool link_too_deep(const import_plan *p, const bvh_node *joint,
			  const bvh_node *child, diag_list *d)
{
	if (joint->depth + 1 < MAX_CHAIN_DEPTH)
		return false;
	diag_error(d, node_pos(p, child),
		   "a link bone to this further child would nest bones more "
		   "than %d deep",
		   MAX_CHAIN_DEPTH);
	return true;
}

static bool build_bones(import_plan *p, const tree *t, diag_list *d, int *bone_of_node)
{
	const bvh *take = p->take;
	for (size_t i = 0; i < take->node_count; i++) {
		const bvh_node *n = &take->nodes[i];
		bone_of_node[i] = -1;
		if (!n->name)
			continue;
		if (p->bone_count == MAX_FIGURE_BONES)
			return too_many_bones(p, n, d);
		import_bone *b = new_bone(p, n->parent < 0 ? -1 : bone_of_node[n->parent],
					  (int)i);
		bone_of_node[i] = p->bone_count - 1;
		b->position = converted(n->offset, p->scale);
		int first = t->first_child[i];
		if (first >= 0) {
			b->extent = converted(take->nodes[first].offset, p->scale);
			b->ends_in_end_site = take->nodes[first].name == NULL;
		}
		pack_rotations(n, b);
		int self = p->bone_count - 1;
		for (int c = first >= 0 ? t->next_sibling[first] : -1; c >= 0;
		     c = t->next_sibling[c]) {
			vec3 o = converted(take->nodes[c].offset, p->scale);
			vec3 e = p->bones[self].extent;
			if ((o.x == 0 && o.y == 0 && o.z == 0) ||
			    (o.x == e.x && o.y == e.y && o.z == e.z))
				continue;
			if (p->bone_count == MAX_FIGURE_BONES)
				return too_many_bones(p, &take->nodes[c], d);
			if (link_too_deep(p, n, &take->nodes[c], d))
				return false;
			import_bone *link = new_bone(p, self, -1);
			link->link_to = c;
			link->extent = o;
		}
	}
	return true;
}

/* Joints first, in file order, then the links: a joint keeps its own name. */
static bool name_bones(import_plan *p, const taken_names *taken)
{
	int *order = xmalloc(sizeof(int) * (size_t)(p->bone_count + 1));
	if (!order)
		return false;
	int named = 0;
	for (int pass = 0; pass < 2; pass++) {
		for (int i = 0; i < p->bone_count; i++) {
			import_bone *b = &p->bones[i];
			if ((b->node >= 0) != (pass == 0))
				continue;
			order[named] = i;
			if (b->node >= 0) {
				name_bone(p, order, named++, p->take->nodes[b->node].name,
					  taken);
				continue;
			}
			const char *child_name = "End_Site";
			for (int j = 0; j < p->bone_count; j++)
				if (p->bones[j].node == b->link_to)
					child_name = p->bones[j].name;
			char raw[3 * MAX_NAME_LENGTH];
			snprintf(raw, sizeof(raw), "%s_to_%s", p->bones[b->parent].name,
				 child_name);
			name_bone(p, order, named++, raw, taken);
		}
	}
	free(order);
	return true;
}

/* ---- the motion ------------------------------------------------------------ */

static void convert_values(import_plan *p)
{
	const bvh *take = p->take;
	for (size_t i = 0; i < take->node_count; i++) {
		const bvh_node *n = &take->nodes[i];
		vec3 offset = converted(n->offset, p->scale);
		double offset_axis[3] = {offset.x, offset.y, offset.z};
		for (int k = 0; k < n->channel_count; k++) {
			const bvh_channel *c = &n->channels[k];
			size_t column = n->first_column + (size_t)k;
			double previous = 0;
			for (long f = 0; f < take->frame_count; f++) {
				double raw = bvh_value(take, f, column);
				double v;
				if (c->rotation) {
					v = c->axis == 2 ? raw : -raw;
					if (f > 0)
						v += 360 * round((previous - v) / 360);
					previous = v;
				} else {
					v = raw * p->scale * (c->axis == 2 ? -1 : 1) -
					    offset_axis[c->axis];
				}
				p->values[(size_t)f * take->column_count + column] =
					v == 0 ? 0 : v;
			}
		}
	}
}

affine import_bone_local(const import_plan *p, const import_bone *b, long f)
{
	affine m = affine_identity();
	vec3 at = b->position;
	if (f >= 0) {
		for (int t = 0; t < b->triple_count; t++) {
			double a[3];
			for (int s = 0; s < 3; s++) {
				int c = b->triples[t].column[s];
				a[s] = c >= 0 ? import_value(p, f, c) : 0;
			}
			m = affine_then(m, affine_roll_tilt_swivel(a[0], a[1], a[2]));
		}
		double tr[3];
		for (int axis = 0; axis < 3; axis++) {
			int c = b->translate_column[axis];
			tr[axis] = c >= 0 ? import_value(p, f, c) : 0;
		}
		at = vec3_add(at, vec3_make(tr[0], tr[1], tr[2]));
	}
	m.m[3][0] = at.x;
	m.m[3][1] = at.y;
	m.m[3][2] = at.z;
	return m;
}

static void widen(vec3 *lo, vec3 *hi, vec3 v)
{
	lo->x = fmin(lo->x, v.x), lo->y = fmin(lo->y, v.y), lo->z = fmin(lo->z, v.z);
	hi->x = fmax(hi->x, v.x), hi->y = fmax(hi->y, v.y), hi->z = fmax(hi->z, v.z);
}

/* The box of pivots and ends at captured frames [first, last]; -1 the rest. */
static void bounds(const import_plan *p, long first, long last, affine *world, vec3 *lo,
		   vec3 *hi)
{
	*lo = vec3_make(HUGE_VAL, HUGE_VAL, HUGE_VAL);
	*hi = vec3_make(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
	for (long f = first; f <= last; f++) {
		for (int i = 0; i < p->bone_count; i++) {
			const import_bone *b = &p->bones[i];
			affine local = import_bone_local(p, b, b->node >= 0 ? f : -1);
			world[i] = b->parent < 0 ? local
						 : affine_then(local, world[b->parent]);
			widen(lo, hi, affine_apply(world[i], vec3_make(0, 0, 0)));
			widen(lo, hi, affine_apply(world[i], b->extent));
		}
	}
}

int import_bone_named(const import_plan *p, const char *name)
{
	for (int i = 0; i < p->bone_count; i++)
		if (strcmp(p->bones[i].name, name) == 0)
			return i;
	return -1;
}

bool import_default_contacts(const import_plan *p, int *left, int *right)
{
	affine *world = xmalloc(sizeof(affine) * (size_t)p->bone_count);
	if (!world)
		return false;
	*left = *right = -1;
	double low[2] = {HUGE_VAL, HUGE_VAL};
	vec3 root = p->bones[0].position;
	for (int i = 0; i < p->bone_count; i++) {
		const import_bone *b = &p->bones[i];
		affine local = import_bone_local(p, b, -1);
		world[i] = b->parent < 0 ? local : affine_then(local, world[b->parent]);
		if (!b->ends_in_end_site)
			continue;
		vec3 end = affine_apply(world[i], b->extent);
		if (end.x == root.x)
			continue;
		int side = end.x < root.x ? 0 : 1;
		if (end.y < low[side]) {
			low[side] = end.y;
			*(side ? right : left) = i;
		}
	}
	free(world);
	return *left >= 0 && *right >= 0;
}

/* ---- the plan ---------------------------------------------------------------- */

static bool make_tree(const bvh *take, tree *t)
{
	t->first_child = xmalloc(sizeof(int) * (take->node_count + 1));
	t->next_sibling = xmalloc(sizeof(int) * (take->node_count + 1));
	if (!t->first_child || !t->next_sibling)
		return false;
	int *last_child = xmalloc(sizeof(int) * (take->node_count + 1));
	if (!last_child)
		return false;
	for (size_t i = 0; i < take->node_count; i++)
		t->first_child[i] = t->next_sibling[i] = last_child[i] = -1;
	for (size_t i = 0; i < take->node_count; i++) {
		int parent = take->nodes[i].parent;
		if (parent < 0)
			continue;
		if (last_child[parent] < 0)
			t->first_child[parent] = (int)i;
		else
			t->next_sibling[last_child[parent]] = (int)i;
		last_child[parent] = (int)i;
	}
	free(last_child);
	return true;
}

import_plan *import_plan_make(const char *path, const bvh *take, double scale,
			      diag_list *d)
{
	return import_plan_make_avoiding(path, take, scale, NULL, 0, d);
}

import_plan *import_plan_make_avoiding(const char *path, const bvh *take, double scale,
				       const char *const *taken, size_t taken_count,
				       diag_list *d)
{
	taken_names avoid = {taken, taken_count};
	import_plan *p = xmalloc(sizeof(*p));
	if (!p)
		return NULL;
	memset(p, 0, sizeof(*p));
	p->take = take;
	p->path = path;
	p->scale = scale;
	tree t = {NULL, NULL};
	int *bone_of_node = xmalloc(sizeof(int) * (take->node_count + 1));
	p->bones = xmalloc(sizeof(import_bone) * MAX_FIGURE_BONES);
	p->values = xmalloc(sizeof(double) *
			    ((size_t)take->frame_count * take->column_count + 1));
	affine *world = xmalloc(sizeof(affine) * MAX_FIGURE_BONES);
	bool ok = bone_of_node && p->bones && p->values && world && make_tree(take, &t);
	if (!ok) {
		diag_out_of_memory(d);
	}
	ok = ok && build_bones(p, &t, d, bone_of_node);
	if (ok && !name_bones(p, &avoid)) {
		diag_out_of_memory(d);
		ok = false;
	}
	if (ok) {
		convert_values(p);
		bounds(p, 0, take->frame_count - 1, world, &p->lo, &p->hi);
		bounds(p, -1, -1, world, &p->rest_lo, &p->rest_hi);
	}
	free(world);
	free(bone_of_node);
	free(t.first_child);
	free(t.next_sibling);
	if (!ok) {
		import_plan_free(p);
		return NULL;
	}
	return p;
}

void import_plan_free(import_plan *p)
{
	if (!p)
		return;
	free(p->bones);
	free(p->values);
	free(p);
}
