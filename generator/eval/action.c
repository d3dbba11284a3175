#include "action.h"

#include <string.h>

#include "ease.h"
#include "search.h"

/* How many entries start at or before `time` (search.h's convention). */
static size_t entries_begun(const subaction_list *list, double time)
{
	if (list->count == 0)
		return 0;
	return search_at_or_before(&list->entries[0].start, list->count,
				   sizeof(list->entries[0]), time);
}

void action_channels(const action *a, int role, double time,
		     double out[CH_COUNT])
{
	const subaction_list *list = &a->by_role[role];
	size_t begun = entries_begun(list, time);
	if (begun == 0) {
		memcpy(out, channel_rest, sizeof(channel_rest));
		return;
	}
	const subaction *e = &list->entries[begun - 1];
	double into = time - e->start;
	if (into >= e->frames) {
		memcpy(out, e->to, sizeof(e->to));
		return;
	}
	double u = ease_apply(e->ease, into / e->frames);
	for (int c = 0; c < CH_COUNT; c++)
		out[c] = e->from[c] + (e->to[c] - e->from[c]) * u;
}
