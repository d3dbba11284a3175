#include "diag.h"

#include <assert.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "arena.h"

struct diag_list {
	char **lines;
	size_t count, cap;
	bool out_of_memory;
};

diag_list *diag_new(void)
{
	return xcalloc(1, sizeof(diag_list));
}

void diag_free(diag_list *d)
{
	if (!d)
		return;
	for (size_t i = 0; i < d->count; i++)
		free(d->lines[i]);
	free(d->lines);
	free(d);
}

static char *vformat(const char *fmt, va_list ap) __attribute__((format(printf, 1, 0)));

static char *vformat(const char *fmt, va_list ap)
{
	va_list again;
	va_copy(again, ap);
	int n = vsnprintf(NULL, 0, fmt, again);
	va_end(again);
	if (n < 0)
		return NULL;
	char *s = xmalloc((size_t)n + 1);
	if (s)
		vsnprintf(s, (size_t)n + 1, fmt, ap);
	return s;
}

static char *join_position(diag_pos at, const char *message)
{
	size_t n = strlen(at.file) + strlen(message) + 48;
	char *s = xmalloc(n);
	if (!s)
		return NULL;
	if (at.line > 0)
		snprintf(s, n, "%s:%d:%d: error: %s", at.file, at.line, at.column,
			 message);
	else
		snprintf(s, n, "%s: error: %s", at.file, message);
	return s;
}

/* The length of the well-formed UTF-8 sequence at s, or 0. */
static size_t utf8_length(const unsigned char *s)
{
	size_t n = s[0] < 0x80	 ? 1
		   : s[0] < 0xc2 ? 0
		   : s[0] < 0xe0 ? 2
		   : s[0] < 0xf0 ? 3
		   : s[0] < 0xf5 ? 4
				 : 0;
	for (size_t i = 1; i < n; i++)
		if ((s[i] & 0xc0) != 0x80)
			return 0;
	if ((n == 3 && s[0] == 0xe0 && s[1] < 0xa0) ||	/* overlong */
	    (n == 3 && s[0] == 0xed && s[1] >= 0xa0) || /* surrogate */
	    (n == 4 && s[0] == 0xf0 && s[1] < 0x90) ||
	    (n == 4 && s[0] == 0xf4 && s[1] >= 0x90))
		return 0;
	return n;
}

/*
 * One diagnostic, one line, and nothing a terminal obeys: each control
 * character (C0, DEL, and C1, U+0080 to U+009F, which some terminals take as
 * escapes) and each byte that is not well-formed UTF-8 becomes '?', in place.
 */
static void make_printable(char *line)
{
	unsigned char *in = (unsigned char *)line, *out = in;
	while (*in) {
		size_t n = utf8_length(in);
		bool control = n == 0 || (n == 1 && (*in < 0x20 || *in == 0x7f)) ||
			       (n == 2 && in[0] == 0xc2 && in[1] < 0xa0);
		if (control) {
			*out++ = '?';
			in += n ? n : 1;
		} else {
			memmove(out, in, n);
			out += n;
			in += n;
		}
	}
	*out = '\0';
}

void diag_error(diag_list *d, diag_pos at, const char *fmt, ...)
{
	assert(d && fmt && at.file);
	assert(at.line >= 0 && at.column >= 0); /* 1-based, or 0: the whole file */
	va_list ap;
	va_start(ap, fmt);
	char *message = vformat(fmt, ap);
	va_end(ap);
	char *line = message ? join_position(at, message) : NULL;
	free(message);
	if (line)
		make_printable(line);
	if (d->count == d->cap) {
		size_t cap = d->cap ? d->cap * 2 : 8;
		char **grown = xrealloc(d->lines, cap * sizeof(*grown));
		if (!grown) {
			free(line);
			line = NULL;
		} else {
			d->lines = grown;
			d->cap = cap;
		}
	}
	if (!line) {
		diag_out_of_memory(d);
		return;
	}
	d->lines[d->count++] = line;
}

void diag_out_of_memory(diag_list *d)
{
	d->out_of_memory = true;
}

bool diag_ran_out_of_memory(const diag_list *d)
{
	return d->out_of_memory;
}

size_t diag_count(const diag_list *d)
{
	return d->count + (d->out_of_memory ? 1 : 0);
}

void diag_print(const diag_list *d, FILE *to)
{
	for (size_t i = 0; i < d->count; i++)
		fprintf(to, "%s\n", d->lines[i]);
	if (d->out_of_memory)
		fprintf(to, "choreo: error: out of memory\n");
}

static char lower(char c)
{
	return c >= 'A' && c <= 'Z' ? (char)(c - 'A' + 'a') : c;
}

/* Letters compared without their case: 'ball' is one typo from 'Bell'. */
static bool same_letter(char a, char b)
{
	return lower(a) == lower(b);
}

static bool same_but_case(const char *a, const char *b)
{
	while (*a && same_letter(*a, *b))
		a++, b++;
	return *a == '\0' && *b == '\0';
}

/* The one known name that is the word in another case, or NULL. */
static const char *other_case(const char *word, const char *const *known, size_t count)
{
	const char *found = NULL;
	size_t names = 0;
	for (size_t i = 0; i < count; i++) {
		if (strcmp(word, known[i]) == 0 || !same_but_case(word, known[i]) ||
		    (found && strcmp(found, known[i]) == 0))
			continue;
		found = known[i];
		names++;
	}
	return names == 1 ? found : NULL;
}

/* Optimal string alignment distance, letters without their case, capped:
 * returns limit + 1 when farther. */
static size_t edit_distance(const char *a, const char *b, size_t limit)
{
	size_t la = strlen(a), lb = strlen(b);
	if (la > 64 || lb > 64)
		return limit + 1;
	if ((la > lb ? la - lb : lb - la) > limit)
		return limit + 1;
	size_t d[65][65];
	for (size_t i = 0; i <= la; i++)
		d[i][0] = i;
	for (size_t j = 0; j <= lb; j++)
		d[0][j] = j;
	for (size_t i = 1; i <= la; i++) {
		for (size_t j = 1; j <= lb; j++) {
			size_t cost = same_letter(a[i - 1], b[j - 1]) ? 0 : 1;
			size_t best = d[i - 1][j - 1] + cost;
			if (d[i - 1][j] + 1 < best)
				best = d[i - 1][j] + 1;
			if (d[i][j - 1] + 1 < best)
				best = d[i][j - 1] + 1;
			if (i > 1 && j > 1 && same_letter(a[i - 1], b[j - 2]) &&
			    same_letter(a[i - 2], b[j - 1]) && d[i - 2][j - 2] + 1 < best)
				best = d[i - 2][j - 2] + 1;
			d[i][j] = best;
		}
	}
	return d[la][lb];
}

const char *diag_suggest(const char *word, const char *const *known, size_t count)
{
	const char *recased = other_case(word, known, count);
	if (recased)
		return recased;
	size_t len = strlen(word);
	size_t limit = len <= 2 ? 0 : len <= 4 ? 1 : len <= 8 ? 2 : 3;
	const char *best = NULL;
	size_t best_distance = limit + 1;
	bool tie = false;
	for (size_t i = 0; i < count; i++) {
		if (strcmp(word, known[i]) == 0)
			continue; /* never "did you mean" the word itself */
		size_t dist = edit_distance(word, known[i], limit);
		if (dist < best_distance) {
			best = known[i];
			best_distance = dist;
			tie = false;
		} else if (dist == best_distance && best && strcmp(best, known[i]) != 0) {
			tie = true;
		}
	}
	return tie || best_distance > limit ? NULL : best;
}

const char *diag_hint(char *out, const char *word, const char *const *known, size_t count)
{
	const char *close = diag_suggest(word, known, count);
	out[0] = '\0';
	if (close)
		snprintf(out, DIAG_HINT_MAX, "; did you mean '%s'?", close);
	return out;
}
