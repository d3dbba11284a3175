/* Action files (choreo(5) "ACTION FILES"): each role's SubActions, resolved at load. */
#include <string.h>

#include "easing.h"
#include "loader.h"
#include "rotations.h"

typedef struct {
	action *action;
	const char *class_name;
	const ynode *root;
	bool resolved, failed; /* roles resolved against the class once */
} action_source;

/* Three channels from `first` on (x, y, z of a translation or a scale). */
static void set_channels(double to[CH_COUNT], int first, vec3 v)
{
	to[first] = v.x;
	to[first + 1] = v.y;
	to[first + 2] = v.z;
}

static bool read_scale(loader *l, const ynode *n, double to[CH_COUNT])
{
	if (n->kind == YNODE_SCALAR) {
		double s;
		if (!yread_positive(n, "scale", &s, l->d))
			return false;
		to[CH_SX] = to[CH_SY] = to[CH_SZ] = s;
		return true;
	}
	vec3 v;
	if (!yread_vec3_positive(n, "scale", &v, l->d))
		return false;
	set_channels(to, CH_SX, v);
	return true;
}

static bool read_angles(loader *l, const ynode *n, double to[CH_COUNT])
{
	static const char *const angles[] = {"roll", "tilt", "swivel"};
	const ynode *list = ymap_get(n, "rotations");
	if (!list) {
		for (int c = 0; c < 3; c++) {
			const ynode *v = ymap_get(n, angles[c]);
			if (v && !yread_number(v, angles[c], &to[CH_ROLL + c], l->d))
				return false;
		}
		return true;
	}
	for (int c = 0; c < 3; c++) {
		const ynode *v = ymap_get(n, angles[c]);
		if (v) {
			diag_error(l->d, ynode_pos(v),
				   "'%s' goes inside the first triple of rotations "
				   "when a SubAction has rotations",
				   angles[c]);
			return false;
		}
	}
	double values[ROTATIONS_MAX][3];
	bool given[ROTATIONS_MAX][3];
	int count;
	if (!read_rotation_list(l, list, "rotations", values, given, &count))
		return false;
	for (int t = 0; t < count; t++)
		for (int c = 0; c < 3; c++)
			if (given[t][c])
				to[channel_angle(t, c)] = values[t][c];
	return true;
}

static bool read_targets(loader *l, const ynode *n, double to[CH_COUNT])
{
	if (!read_angles(l, n, to))
		return false;
	const ynode *translate = ymap_get(n, "translate");
	if (translate) {
		vec3 t;
		if (!yread_vec3(translate, "translate", &t, l->d))
			return false;
		set_channels(to, CH_TX, t);
	}
	const ynode *scale = ymap_get(n, "scale");
	return !scale || read_scale(l, scale, to);
}

/* Both ends of a SubAction as quaternions, the target on the shorter arc. */
static void set_quats(subaction *e)
{
	e->from_q = channels_rotation(e->from);
	e->to_q = channels_rotation(e->to);
	if (quat_dot(e->from_q, e->to_q) < 0)
		e->to_q = quat_negate(e->to_q);
}

static bool read_timing(loader *l, const ynode *n, subaction *e)
{
	const ynode *frames = ymap_get(n, "frames");
	const ynode *hold = ymap_get(n, "hold");
	const ynode *ease = ymap_get(n, "ease");
	long f = 0, h = 0;
	if (frames && !yread_count(frames, "frames", MAX_FRAMES, &f, l->d))
		return false;
	if (hold && !yread_count(hold, "hold", MAX_FRAMES, &h, l->d))
		return false;
	e->ease = (easing){0, 0};
	if (ease && !read_easing(l, ease, &e->ease))
		return false;
	e->frames = (double)f;
	e->hold = (double)h;
	return true;
}

static bool read_subactions(loader *l, const ynode *list, subaction_list *out, action *a)
{
	static const char *const keys[] = {"roll",	"tilt",	 "swivel", "rotations",
					   "translate", "scale", "frames", "hold",
					   "ease",	NULL};
	if (!yread_sequence(list, "the SubActions of a role", l->d))
		return false;
	subaction *entries = arena_array(l->out, list->count, sizeof(*entries));
	if (!entries && list->count)
		return loader_out_of_memory(l);
	const double *from = channel_rest;
	double start = 0;
	for (size_t i = 0; i < list->count; i++) {
		const ynode *n = list->items[i];
		subaction *e = &entries[i];
		if (!ymap_check(n, "a SubAction", keys, l->d))
			return false;
		memcpy(e->from, from, sizeof(e->from));
		memcpy(e->to, from, sizeof(e->to));
		if (!read_targets(l, n, e->to) || !read_timing(l, n, e))
			return false;
		if (a->slerp)
			set_quats(e);
		e->start = start;
		start += e->frames + e->hold;
		from = e->to;
	}
	if (start > MAX_FRAMES) {
		diag_error(l->d, ynode_pos(list),
			   "the SubActions of a role last more than %d frames",
			   MAX_FRAMES);
		return false;
	}
	out->entries = entries;
	out->count = list->count;
	if (start > a->length)
		a->length = start;
	return true;
}

static bool read_bones(loader *l, const ynode *bones, const klass *k, action *a)
{
	if (bones->kind != YNODE_MAPPING) {
		diag_error(l->d, ynode_pos(bones),
			   "bones of an action must be a mapping of roles, not %s",
			   ynode_kind_name(bones));
		return false;
	}
	subaction_list *lists = arena_array(l->out, k->role_count + 1, sizeof(*lists));
	if (!lists)
		return loader_out_of_memory(l);
	for (size_t i = 0; i < bones->count; i++) {
		const ynode *key = ymap_key_node(bones, i);
		int r = read_class_role(l, key, "bone role", k, "action ", a->name, "");
		if (r < 0)
			return false;
		if (!ymap_key_is_new(bones, i, "bones", l->d))
			return false;
		if (!read_subactions(l, ymap_value(bones, i), &lists[r], a))
			return false;
	}
	a->by_role = lists;
	return true;
}

static bool read_header(loader *l, const ynode *root, action_source *src)
{
	static const char *const keys[] = {"action", "class",	"reference",
					   "cyclic", "advance", "interpolate",
					   "bones",  NULL};
	if (!ymap_check(root, "an action", keys, l->d))
		return false;
	action *a = src->action;
	const ynode *class_node = ymap_require(root, "class", "an action", l->d);
	const ynode *reference = ymap_get(root, "reference");
	const ynode *cyclic = ymap_get(root, "cyclic");
	const ynode *advance = ymap_get(root, "advance");
	const ynode *interpolate = ymap_get(root, "interpolate");
	return class_node && yread_name(class_node, "class", &src->class_name, l->d) &&
	       ymap_require(root, "bones", "an action", l->d) &&
	       (!reference ||
		yread_positive(reference, "reference", &a->reference, l->d)) &&
	       (!cyclic || yread_bool(cyclic, "cyclic", &a->cyclic, l->d)) &&
	       (!advance || yread_vec3(advance, "advance", &a->advance, l->d)) &&
	       (!interpolate || yread_either(interpolate, "interpolate", "euler", "slerp",
					     &a->slerp, l->d));
}

static action_source *read_action(loader *l, const char *name, const ynode *ref)
{
	const ynode *root = loader_read(l, LIB_ACTION, name, ref);
	if (!root)
		return NULL;
	action_source *src = arena_alloc(l->scratch, sizeof(*src));
	action *a = arena_alloc(l->out, sizeof(*a));
	if (!src || !a || !(a->name = arena_strdup(l->out, name))) {
		loader_out_of_memory(l);
		return NULL;
	}
	src->action = a;
	src->root = root;
	return read_header(l, root, src) ? src : NULL;
}

const action *load_action(loader *l, const char *name, const klass *k, const ynode *ref)
{
	bool seen;
	action_source *src = loader_cached(l, &l->actions, name, &seen);
	if (!seen) {
		src = read_action(l, name, ref);
		if (!loader_cache(l, &l->actions, name, src))
			return NULL;
	}
	if (!src)
		return NULL;
	if (strcmp(src->class_name, k->name) != 0) {
		diag_error(l->d, ynode_pos(ref),
			   "action '%s' is for class '%s', not '%s'", name,
			   src->class_name, k->name);
		return NULL;
	}
	action *a = src->action;
	if (!src->resolved) {
		src->resolved = true;
		a->klass = k;
		src->failed = !read_bones(l, ymap_get(src->root, "bones"), k, a);
	}
	if (src->failed)
		return NULL;
	if (a->klass != k) {
		diag_error(l->d, ynode_pos(ref),
			   "action '%s' is used by two different classes named '%s'",
			   name, k->name);
		return NULL;
	}
	return a;
}
