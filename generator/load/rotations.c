/* Rotation triples and lists of them (choreo(5) "A rotation"). */
#include "rotations.h"

static const char *const angle_names[] = {"roll", "tilt", "swivel", NULL};

bool read_rotation_triple(loader *l, const ynode *n, const char *what, double angles[3],
			  bool given[3])
{
	if (!ymap_check(n, what, angle_names, l->d))
		return false;
	for (int i = 0; i < 3; i++) {
		const ynode *v = ymap_get(n, angle_names[i]);
		if (given)
			given[i] = v != NULL;
		if (v && !yread_number(v, angle_names[i], &angles[i], l->d))
			return false;
	}
	return true;
}

bool read_rotation_list(loader *l, const ynode *n, const char *what,
			double angles[ROTATIONS_MAX][3], bool given[ROTATIONS_MAX][3],
			int *count)
{
	if (!yread_sequence(n, what, l->d))
		return false;
	if (n->count < 1 || n->count > ROTATIONS_MAX) {
		diag_error(l->d, ynode_pos(n),
			   "%s must list 1 to %d triples of roll, tilt, swivel, not %zu",
			   what, ROTATIONS_MAX, n->count);
		return false;
	}
	for (size_t t = 0; t < n->count; t++)
		if (!read_rotation_triple(l, n->items[t], "a rotation triple", angles[t],
					  given ? given[t] : NULL))
			return false;
	for (size_t t = n->count; given && t < ROTATIONS_MAX; t++)
		given[t][0] = given[t][1] = given[t][2] = false;
	*count = (int)n->count;
	return true;
}

bool read_rotate(loader *l, const ynode *n, vec3 out[ROTATIONS_MAX])
{
	double angles[ROTATIONS_MAX][3] = {{0}};
	int count = 1;
	if (n->kind == YNODE_SEQUENCE
		    ? !read_rotation_list(l, n, "rotate", angles, NULL, &count)
		    : !read_rotation_triple(l, n, "rotate", angles[0], NULL))
		return false;
	for (int t = 0; t < ROTATIONS_MAX; t++)
		out[t] = vec3_make(angles[t][0], angles[t][1], angles[t][2]);
	return true;
}
