#include "arena.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

enum { chunk_size = 64 * 1024, align = 16 };

struct chunk {
	struct chunk *next;
	size_t used, size;
	_Alignas(16) unsigned char data[];
};

struct arena {
	struct chunk *head;
};

static unsigned long fail_countdown;

void arena_fail_after(unsigned long n)
{
	fail_countdown = n;
}

static int refused(void)
{
	if (fail_countdown == 0)
		return 0;
	return --fail_countdown == 0;
}

void *xmalloc(size_t size)
{
	return refused() ? NULL : malloc(size ? size : 1);
}

void *xcalloc(size_t count, size_t size)
{
	return refused() ? NULL : calloc(count ? count : 1, size ? size : 1);
}

void *xrealloc(void *p, size_t size)
{
	return refused() ? NULL : realloc(p, size ? size : 1);
}

arena *arena_new(void)
{
	arena *a = xmalloc(sizeof(*a));
	if (a)
		a->head = NULL;
	return a;
}

void arena_free(arena *a)
{
	if (!a)
		return;
	for (struct chunk *c = a->head, *next; c; c = next) {
		next = c->next;
		free(c);
	}
	free(a);
}

void *arena_alloc(arena *a, size_t size)
{
	if (refused())
		return NULL;
	size = (size + align - 1) & ~(size_t)(align - 1);
	if (size == 0)
		size = align;
	struct chunk *c = a->head;
	if (!c || c->size - c->used < size) {
		size_t want = size > chunk_size ? size : chunk_size;
		if (want > SIZE_MAX - sizeof(*c))
			return NULL;
		c = malloc(sizeof(*c) + want);
		if (!c)
			return NULL;
		c->size = want;
		c->used = 0;
		c->next = a->head;
		a->head = c;
	}
	void *p = c->data + c->used;
	c->used += size;
	memset(p, 0, size);
	return p;
}

void *arena_array(arena *a, size_t count, size_t size)
{
	if (size && count > SIZE_MAX / size)
		return NULL;
	return arena_alloc(a, count * size);
}

char *arena_strndup(arena *a, const char *s, size_t n)
{
	char *d = arena_alloc(a, n + 1);
	if (d)
		memcpy(d, s, n);
	return d;
}

char *arena_strdup(arena *a, const char *s)
{
	return arena_strndup(a, s, strlen(s));
}
