#include "textbuf.h"

#include <stdlib.h>

#include "../arena.h"

bool textbuf_reserve(textbuf *b, size_t more)
{
	if (b->cap - b->length >= more)
		return true;
	size_t cap = b->cap ? b->cap : 4096;
	while (cap - b->length < more)
		cap *= 2;
	char *grown = xrealloc(b->data, cap);
	if (!grown)
		return false;
	b->data = grown;
	b->cap = cap;
	return true;
}

void textbuf_free(textbuf *b)
{
	free(b->data);
	b->data = NULL;
	b->length = b->cap = 0;
}
