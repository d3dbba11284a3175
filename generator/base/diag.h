/*
 * diag: positioned diagnostics, collected in order. The floors below the
 * commands only record them; the commands (cmd_*.c) print them, once the load
 * or the read has failed (cli_diagnostics, or diag_print).
 *
 * A diag_list owns copies of every message and file name it is given; callers
 * keep ownership of what they pass. Positions are 1-based (libyaml's marks are
 * 0-based: callers add 1). A line of 0 means "the whole file" and prints as
 * `FILE: error: ...`. Out of memory, whether a loader ran out
 * (diag_out_of_memory) or recording itself did, is remembered and printed as
 * one final `choreo: error: out of memory` line, without a position. Control
 * characters in a message print as `?`, so that one diagnostic is always one
 * line.
 */
#ifndef CHOREO_DIAG_H
#define CHOREO_DIAG_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

typedef struct {
	const char *file; /* shown as given */
	int line, column;
} diag_pos;

typedef struct diag_list diag_list;

diag_list *diag_new(void);
void diag_free(diag_list *d);

/* Records `FILE:LINE:COLUMN: error: MESSAGE` (printf-style message). */
void diag_error(diag_list *d, diag_pos at, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
/* Records that memory ran out: the load stops, and it is not the input's fault. */
void diag_out_of_memory(diag_list *d);
bool diag_ran_out_of_memory(const diag_list *d);
size_t diag_count(const diag_list *d);
/* Writes every recorded error, one per line, in the order recorded. */
void diag_print(const diag_list *d, FILE *to);

/*
 * The one candidate among `known` (count names) within a small edit distance
 * of `word`, or NULL when none is close or two are equally close. The distance
 * allowed grows with the word: none up to 2 letters, 1 up to 4, 2 up to 8, 3 beyond.
 * Case does not count: the one name that is the word in another case wins
 * ('ball' finds 'Ball'), and letters are compared without their case.
 */
const char *diag_suggest(const char *word, const char *const *known, size_t count);

/* A hint to end a message with: "; did you mean 'NAME'?" when diag_suggest
 * finds one, else "". Written into `out` (DIAG_HINT_MAX bytes) and returned. */
enum { DIAG_HINT_MAX = 96 };
const char *diag_hint(char *out, const char *word, const char *const *known,
		      size_t count);

#endif
