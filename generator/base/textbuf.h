/*
 * textbuf: a growing byte buffer for text, reused from frame to frame.
 *
 * A textbuf is owned by its user: start it zeroed ({0}), reuse it with
 * textbuf_clear, free it with textbuf_free (which leaves it zeroed, ready
 * again). Memory comes through the allocator the out-of-memory test fails.
 *
 * The appenders (textbuf_add and its kin) never fail loudly: when memory runs
 * out they leave the text as it was and set `failed`, after which every
 * append does nothing, so a writer appends a whole frame and asks
 * textbuf_ok() once at the end (git's strbuf, Lua's luaL_Buffer). The text is
 * not terminated unless the writer appends a '\0'.
 */
#ifndef CHOREO_TEXTBUF_H
#define CHOREO_TEXTBUF_H

#include <stdbool.h>
#include <stddef.h>

typedef struct {
	char *data;
	size_t length, cap;
	bool failed; /* an append ran out of memory; cleared by textbuf_clear */
} textbuf;

/* Makes room for `more` bytes past `length`, doubling from 4096. False when
 * memory runs out (the buffer is then unchanged and marked failed). */
bool textbuf_reserve(textbuf *b, size_t more);
/* Empties the text and forgets a failure; keeps the memory for reuse. */
void textbuf_clear(textbuf *b);
void textbuf_free(textbuf *b);
/* True when no append has failed since the last clear. */
bool textbuf_ok(const textbuf *b);

void textbuf_add_bytes(textbuf *b, const char *s, size_t n);
/* A terminated string, without its terminator. */
void textbuf_add(textbuf *b, const char *s);
void textbuf_add_char(textbuf *b, char c);
/* v as numfmt writes it (finite v: %.6f's rounding, no trailing zeros). */
void textbuf_add_number(textbuf *b, double v);
/* A whole number in decimal. */
void textbuf_add_long(textbuf *b, long v);

#endif
