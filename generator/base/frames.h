/*
 * frames: the frame list of `-f` (choreo(1) "OPTIONS"): 12 | 0-95 | 0-95/4 |
 * 0,12,37, items combined with commas.
 *
 * A frame_list is a plain value the caller owns (it holds its ranges; nothing
 * allocates). frame_list_parse() fills it from the text, or leaves it
 * unspecified and says what is wrong, in words fit for "bad frame list 'TEXT':
 * WHY" (a static string). Items keep the order written; each is first..last by
 * step, with first <= last and step >= 1. Whether a frame is past the end of a
 * choreography is the caller's to check.
 */
#ifndef CHOREO_FRAMES_H
#define CHOREO_FRAMES_H

#include <stdbool.h>
#include <stddef.h>

enum { FRAMES_MAX_RANGES = 4096 };

typedef struct {
	long first, last, step;
} frame_range;

typedef struct {
	frame_range ranges[FRAMES_MAX_RANGES];
	size_t count; /* at least 1 after a parse that succeeded */
} frame_list;

/* NULL when `text` is a frame list, else what is wrong with it. */
const char *frame_list_parse(frame_list *out, const char *text);

/* How many frames the list asks for, counting a frame each time it is named;
 * LONG_MAX when there are more. */
long frame_list_count(const frame_list *l);

/* The frames of one range, and its k-th frame (0 <= k < the count), so that
 * a loop over them never steps past last (a step may be near LONG_MAX). */
long frame_range_count(const frame_range *r);
long frame_range_at(const frame_range *r, long k);

/*
 * A frame_set is the set of frames a run writes (each once, in increasing
 * order), made from a -f list over a choreography of `total` frames; the
 * caller owns it and frees it with frame_set_free (which takes a zeroed one).
 * It is "even" when it is exactly first, first + step, ..., last.
 * frame_set_make() is false when memory runs out.
 */
typedef struct {
	unsigned char *bits; /* one bit per frame of the choreography */
	long total;	     /* the choreography's frames */
	long first, last, step, count;
	bool even;
} frame_set;

/* The frames of `asked` (NULL or count 0: every frame), each below total. */
bool frame_set_make(frame_set *s, const frame_list *asked, long total);
bool frame_set_has(const frame_set *s, long frame);
void frame_set_free(frame_set *s);

#endif
