#include "batches.h"

#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "../base/frames.h"
#include "../base/output.h"
#include "animation.h"

enum { BATCH_LINE_MAX = 4096 };

/* A line's frames into `set`, or a failure that says why. */
static batches_result batch_of(const char *text, const model *m, frame_set *set,
			       batches_failure *failure)
{
	static frame_list list; /* large; one at a time */
	const char *why = frame_list_parse(&list, text);
	for (size_t i = 0; !why && i < list.count; i++)
		if (list.ranges[i].last >= m->frames)
			why = "a frame past the last";
	if (why) {
		failure->why = why;
		return BATCHES_BAD_LINE;
	}
	return frame_set_make(set, &list, m->frames) ? BATCHES_DONE
						     : BATCHES_OUT_OF_MEMORY;
}

/* One batch's master scene written and said. */
static batches_result write_batch(const frame_set *set, const model *m,
				  const char *folder, textbuf *scene, textbuf *said,
				  batches_failure *failure)
{
	animation_batch_scene_name(failure->name, sizeof(failure->name), m->basename,
				   set->first, frame_digits(m->frames - 1));
	if (!animation_batch_scene(scene, m, set))
		return BATCHES_OUT_OF_MEMORY;
	if (!output_write(folder, failure->name, scene->data, scene->length))
		return BATCHES_CANNOT_WRITE;
	textbuf_add(said, "batch ");
	textbuf_add_long(said, set->first);
	textbuf_add_char(said, ' ');
	textbuf_add(said, failure->name);
	textbuf_add_char(said, '\n');
	return textbuf_ok(said) ? BATCHES_DONE : BATCHES_OUT_OF_MEMORY;
}

/* The scenes said so far (`batch N NAME` lines) removed from the folder. */
static void remove_said(const char *folder, const textbuf *said)
{
	char path[OUTPUT_PATH_MAX];
	const char *line = said->data, *end = said->data + said->length;
	size_t word = strlen("batch ");
	while (line && line < end) {
		const char *newline = memchr(line, '\n', (size_t)(end - line));
		if (!newline || (size_t)(newline - line) <= word)
			break;
		const char *name = memchr(line + word, ' ',
					  (size_t)(newline - line) - word);
		if (name &&
		    snprintf(path, sizeof(path), "%s/%.*s", folder,
			     (int)(newline - name - 1), name + 1) < (int)sizeof(path))
			unlink(path);
		line = newline + 1;
	}
}

batches_result batches_write(FILE *in, const model *m, const char *folder, textbuf *said,
			     batches_failure *failure)
{
	char line[BATCH_LINE_MAX];
	textbuf scene = {0};
	batches_result r = BATCHES_DONE;
	memset(failure, 0, sizeof(*failure));
	while (r == BATCHES_DONE && fgets(line, sizeof(line), in)) {
		failure->line++;
		size_t n = strlen(line);
		snprintf(failure->text, sizeof(failure->text), "%.*s",
			 (int)strcspn(line, "\n"), line);
		if (n && line[n - 1] == '\n') {
			line[--n] = '\0';
		} else if (!feof(in)) {
			failure->why = "a line longer than 4095 bytes";
			r = BATCHES_BAD_LINE;
			break;
		}
		if (n == 0)
			continue;
		frame_set set = {0};
		r = batch_of(line, m, &set, failure);
		if (r == BATCHES_DONE)
			r = write_batch(&set, m, folder, &scene, said, failure);
		frame_set_free(&set);
	}
	if (r == BATCHES_DONE && ferror(in))
		r = BATCHES_CANNOT_READ;
	if (r == BATCHES_CANNOT_WRITE)
		remove_said(folder, said);
	textbuf_free(&scene);
	return r;
}
