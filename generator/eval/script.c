#include "script.h"

#include <math.h>

#include "search.h"

/* The last entry whose start is at or before `frame`; 0 before the first. */
static size_t entry_at(const script *s, double frame)
{
	size_t n = search_at_or_before(s->start, s->count, sizeof(*s->start), frame);
	return n ? n - 1 : 0;
}

script_point script_at(const script *s, double frame)
{
	script_point p = {NULL, 0, 0, 1};
	if (s->count == 0)
		return p;
	size_t k = entry_at(s, frame);
	const action *a = s->actions[k];
	double u = frame - s->start[k];
	double play = floor(u / s->span[k]);
	if (play > s->repeat[k] - 1)
		play = s->repeat[k] - 1;
	if (play > 0)
		u -= play * s->span[k];
	if (u < 0)
		u = 0;
	p.action = a;
	p.entry = k;
	p.k = s->k[k];
	p.time = u < s->frames[k] ? u * a->length / s->frames[k] : a->length;
	return p;
}
