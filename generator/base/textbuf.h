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
 *
 * textbuf_add_all(b, PIECE, PIECE ...) appends pieces in turn, each by its C
 * type: a string as textbuf_add, a double as textbuf_add_number, an int or a
 * long as textbuf_add_long, a vec3 as textbuf_add_vector. It is a list of
 * typed pieces rather than a printf-like format so that the compiler checks
 * every piece (a piece of another type does not compile) and the numbers
 * cannot go around numfmt:
 *
 *     textbuf_add_all(b, "sphere { ", centre, ", ", radius, " }\n");
 *
 * b is evaluated once a piece; up to 24 pieces.
 */
#ifndef CHOREO_TEXTBUF_H
#define CHOREO_TEXTBUF_H

#include <stdbool.h>
#include <stddef.h>

#include "xform.h"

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
/* POV-Ray's vector: "<x, y, z>", each as textbuf_add_number. */
void textbuf_add_vector(textbuf *b, vec3 v);
/* n numbers, `separator` between each two. */
void textbuf_add_numbers(textbuf *b, const double *v, size_t n, const char *separator);

#define textbuf_add_piece(b, x) \
	_Generic((x),                                                          \
		char *: textbuf_add,                                           \
		const char *: textbuf_add,                                     \
		double: textbuf_add_number,                                    \
		int: textbuf_add_long,                                         \
		long: textbuf_add_long,                                        \
		vec3: textbuf_add_vector)((b), (x))

#define textbuf_add_all(b, ...)                                            \
	do {                                                               \
		TEXTBUF_EACH_(TEXTBUF_COUNT_(__VA_ARGS__), b, __VA_ARGS__) \
	} while (0)

/* The machinery of textbuf_add_all: count the pieces, then one
 * textbuf_add_piece each. */
#define TEXTBUF_COUNT_(...)                                                           \
	TEXTBUF_NTH_(__VA_ARGS__, 24, 23, 22, 21, 20, 19, 18, 17, 16, 15, 14, 13, 12, \
		     11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0)
#define TEXTBUF_NTH_(_1, _2, _3, _4, _5, _6, _7, _8, _9, _10, _11, _12, _13, _14, _15, \
		     _16, _17, _18, _19, _20, _21, _22, _23, _24, n, ...)              \
	n
#define TEXTBUF_EACH_(n, b, ...) TEXTBUF_CAT_(TEXTBUF_EACH_, n)(b, __VA_ARGS__)
#define TEXTBUF_CAT_(a, n) a##n
#define TEXTBUF_EACH_1(b, x) textbuf_add_piece(b, x);
#define TEXTBUF_EACH_2(b, x, ...) \
	textbuf_add_piece(b, x);  \
	TEXTBUF_EACH_1(b, __VA_ARGS__)
#define TEXTBUF_EACH_3(b, x, ...) \
	textbuf_add_piece(b, x);  \
	TEXTBUF_EACH_2(b, __VA_ARGS__)
#define TEXTBUF_EACH_4(b, x, ...) \
	textbuf_add_piece(b, x);  \
	TEXTBUF_EACH_3(b, __VA_ARGS__)
#define TEXTBUF_EACH_5(b, x, ...) \
	textbuf_add_piece(b, x);  \
	TEXTBUF_EACH_4(b, __VA_ARGS__)
#define TEXTBUF_EACH_6(b, x, ...) \
	textbuf_add_piece(b, x);  \
	TEXTBUF_EACH_5(b, __VA_ARGS__)
#define TEXTBUF_EACH_7(b, x, ...) \
	textbuf_add_piece(b, x);  \
	TEXTBUF_EACH_6(b, __VA_ARGS__)
#define TEXTBUF_EACH_8(b, x, ...) \
	textbuf_add_piece(b, x);  \
	TEXTBUF_EACH_7(b, __VA_ARGS__)
#define TEXTBUF_EACH_9(b, x, ...) \
	textbuf_add_piece(b, x);  \
	TEXTBUF_EACH_8(b, __VA_ARGS__)
#define TEXTBUF_EACH_10(b, x, ...) \
	textbuf_add_piece(b, x);   \
	TEXTBUF_EACH_9(b, __VA_ARGS__)
#define TEXTBUF_EACH_11(b, x, ...) \
	textbuf_add_piece(b, x);   \
	TEXTBUF_EACH_10(b, __VA_ARGS__)
#define TEXTBUF_EACH_12(b, x, ...) \
	textbuf_add_piece(b, x);   \
	TEXTBUF_EACH_11(b, __VA_ARGS__)
#define TEXTBUF_EACH_13(b, x, ...) \
	textbuf_add_piece(b, x);   \
	TEXTBUF_EACH_12(b, __VA_ARGS__)
#define TEXTBUF_EACH_14(b, x, ...) \
	textbuf_add_piece(b, x);   \
	TEXTBUF_EACH_13(b, __VA_ARGS__)
#define TEXTBUF_EACH_15(b, x, ...) \
	textbuf_add_piece(b, x);   \
	TEXTBUF_EACH_14(b, __VA_ARGS__)
#define TEXTBUF_EACH_16(b, x, ...) \
	textbuf_add_piece(b, x);   \
	TEXTBUF_EACH_15(b, __VA_ARGS__)
#define TEXTBUF_EACH_17(b, x, ...) \
	textbuf_add_piece(b, x);   \
	TEXTBUF_EACH_16(b, __VA_ARGS__)
#define TEXTBUF_EACH_18(b, x, ...) \
	textbuf_add_piece(b, x);   \
	TEXTBUF_EACH_17(b, __VA_ARGS__)
#define TEXTBUF_EACH_19(b, x, ...) \
	textbuf_add_piece(b, x);   \
	TEXTBUF_EACH_18(b, __VA_ARGS__)
#define TEXTBUF_EACH_20(b, x, ...) \
	textbuf_add_piece(b, x);   \
	TEXTBUF_EACH_19(b, __VA_ARGS__)
#define TEXTBUF_EACH_21(b, x, ...) \
	textbuf_add_piece(b, x);   \
	TEXTBUF_EACH_20(b, __VA_ARGS__)
#define TEXTBUF_EACH_22(b, x, ...) \
	textbuf_add_piece(b, x);   \
	TEXTBUF_EACH_21(b, __VA_ARGS__)
#define TEXTBUF_EACH_23(b, x, ...) \
	textbuf_add_piece(b, x);   \
	TEXTBUF_EACH_22(b, __VA_ARGS__)
#define TEXTBUF_EACH_24(b, x, ...) \
	textbuf_add_piece(b, x);   \
	TEXTBUF_EACH_23(b, __VA_ARGS__)

#endif
