#include "action.h"

#include <string.h>

double ease_apply(double u, double e)
{
	return (1 - e) * u + e * (3 * u * u - 2 * u * u * u);
}

/* The last entry whose start is at or before `time`, or -1. */
static long entry_at(const subaction_list *list, double time)
{
	long lo = 0, hi = (long)list->count - 1, found = -1;
	while (lo <= hi) {
		long mid = lo + (hi - lo) / 2;
		if (list->entries[mid].start <= time) {
			found = mid;
			lo = mid + 1;
		} else {
			hi = mid - 1;
		}
	}
	return found;
}

void action_channels(const action *a, int role, double time,
		     double out[CH_COUNT])
{
	const subaction_list *list = &a->by_role[role];
	long i = entry_at(list, time);
	if (i < 0) {
		memcpy(out, channel_rest, sizeof(channel_rest));
		return;
	}
	const subaction *e = &list->entries[i];
	double into = time - e->start;
	if (into >= e->frames) {
		memcpy(out, e->to, sizeof(e->to));
		return;
	}
	double u = ease_apply(into / e->frames, e->ease);
	for (int c = 0; c < CH_COUNT; c++)
		out[c] = e->from[c] + (e->to[c] - e->from[c]) * u;
}
