#include "textbuf.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "arena.h"
#include "numfmt.h"

bool textbuf_reserve(textbuf *b, size_t more)
{
	if (b->failed)
		return false;
	if (b->cap - b->length >= more)
		return true;
	size_t cap = b->cap ? b->cap : 4096;
	while (cap - b->length < more) {
		if (cap > SIZE_MAX / 2) {
			b->failed = true;
			return false;
		}
		cap *= 2;
	}
	char *grown = xrealloc(b->data, cap);
	if (!grown) {
		b->failed = true;
		return false;
	}
	b->data = grown;
	b->cap = cap;
	return true;
}

void textbuf_clear(textbuf *b)
{
	b->length = 0;
	b->failed = false;
}

void textbuf_free(textbuf *b)
{
	free(b->data);
	*b = (textbuf){0};
}

bool textbuf_ok(const textbuf *b)
{
	return !b->failed;
}

void textbuf_add_bytes(textbuf *b, const char *s, size_t n)
{
	if (!textbuf_reserve(b, n))
		return;
	memcpy(b->data + b->length, s, n);
	b->length += n;
}

void textbuf_add(textbuf *b, const char *s)
{
	textbuf_add_bytes(b, s, strlen(s));
}

void textbuf_add_char(textbuf *b, char c)
{
	if (!textbuf_reserve(b, 1))
		return;
	b->data[b->length++] = c;
}

void textbuf_add_number(textbuf *b, double v)
{
	if (!textbuf_reserve(b, NUMFMT_MAX))
		return;
	b->length += numfmt(b->data + b->length, v);
}

void textbuf_add_long(textbuf *b, long v)
{
	char digits[24];
	size_t n = 0;
	unsigned long u = v < 0 ? 0UL - (unsigned long)v : (unsigned long)v;
	do
		digits[sizeof digits - ++n] = (char)('0' + u % 10);
	while ((u /= 10) != 0);
	if (v < 0)
		digits[sizeof digits - ++n] = '-';
	textbuf_add_bytes(b, digits + sizeof digits - n, n);
}

void textbuf_add_vector(textbuf *b, vec3 v)
{
	const double xyz[] = {v.x, v.y, v.z};
	textbuf_add_char(b, '<');
	textbuf_add_numbers(b, xyz, 3, ", ");
	textbuf_add_char(b, '>');
}

/* The separator between two numbers: ", " in the scene text, without a call
 * to memcpy for it. */
static char *put_separator(char *at, const char *separator, size_t gap)
{
	if (gap == 2)
		memcpy(at, separator, 2);
	else
		memcpy(at, separator, gap);
	return at + gap;
}

void textbuf_add_numbers(textbuf *b, const double *v, size_t n, const char *separator)
{
	size_t gap = strlen(separator);
	if (n > SIZE_MAX / (NUMFMT_MAX + gap)) {
		b->failed = true;
		return;
	}
	if (n == 0 || !textbuf_reserve(b, n * (NUMFMT_MAX + gap)))
		return;
	char *at = b->data + b->length;
	at += numfmt(at, v[0]);
	for (size_t i = 1; i < n; i++) {
		at = put_separator(at, separator, gap);
		at += numfmt(at, v[i]);
	}
	b->length = (size_t)(at - b->data);
}
