/*
 * textbuf: a growing byte buffer for text, reused from frame to frame.
 *
 * A textbuf is owned by its user: start it zeroed ({NULL, 0, 0}), reuse it
 * (writers set length to 0 and append), free it with textbuf_free (which
 * leaves it zeroed, ready again). textbuf_reserve makes room for `more` bytes
 * past `length`, doubling from 4096, through the allocator the out-of-memory
 * test fails; after it succeeds, `more` bytes may be appended unchecked.
 */
#ifndef CHOREO_TEXTBUF_H
#define CHOREO_TEXTBUF_H

#include <stdbool.h>
#include <stddef.h>

typedef struct {
	char *data;
	size_t length, cap;
} textbuf;

/* False when memory runs out (the buffer is then unchanged). */
bool textbuf_reserve(textbuf *b, size_t more);
void textbuf_free(textbuf *b);

#endif
