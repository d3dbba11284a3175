#include "ease.h"

double ease_apply(easing e, double u)
{
	if (e.in == e.out) {
		double k = e.in;
		return (1 - k) * u + k * (3 * u * u - 2 * u * u * u);
	}
	double v = 1 - u;
	return v * v * u * (1 - e.in) + v * u * u * (2 + e.out) + u * u * u;
}
