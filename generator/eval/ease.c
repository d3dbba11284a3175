#include "ease.h"

#include <assert.h>

double ease_apply(easing e, double u)
{
	assert(e.in == e.out); /* the loaders give one number */
	double k = e.in;
	return (1 - k) * u + k * (3 * u * u - 2 * u * u * u);
}
