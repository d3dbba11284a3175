/* `ease: e` or `ease: [in, out]`. */
#include "easing.h"

bool read_easing(loader *l, const ynode *n, easing *out)
{
	const ynode *v[2];
	if (!yread_one_or_pair(n, "ease", "a pair [in, out]", "a list of ", v, l->d))
		return false;
	bool one = v[0] == v[1];
	return yread_number_in(v[0], one ? "ease" : "ease in", 0, 1, &out->in, l->d) &&
	       yread_number_in(v[1], one ? "ease" : "ease out", 0, 1, &out->out, l->d);
}
