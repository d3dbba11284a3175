/* `ease: e` or `ease: [in, out]`. */
#include "easing.h"

bool read_easing(loader *l, const ynode *n, easing *out)
{
	if (n->kind != YNODE_SEQUENCE) {
		double e;
		if (!yread_number_in(n, "ease", 0, 1, &e, l->d))
			return false;
		out->in = out->out = e;
		return true;
	}
	if (n->count != 2) {
		diag_error(l->d, ynode_pos(n),
			   "ease must be a number or a pair [in, out], not a list of %zu",
			   n->count);
		return false;
	}
	return yread_number_in(n->items[0], "ease in", 0, 1, &out->in, l->d) &&
	       yread_number_in(n->items[1], "ease out", 0, 1, &out->out, l->d);
}
