#include "arena.h"

#include <assert.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

enum { chunk_size = 64 * 1024, align = 16 };

/*
 * Under AddressSanitizer every allocation is followed by a poisoned gap, and
 * what a chunk has not handed out yet is poisoned too, so that a write past
 * the end of an arena allocation is reported as it would be for malloc.
 */
#if defined(__SANITIZE_ADDRESS__)
#define ARENA_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ARENA_ASAN 1
#endif
#endif
#ifdef ARENA_ASAN
#include <sanitizer/asan_interface.h>
enum { redzone = align };
#define poison(p, n) ASAN_POISON_MEMORY_REGION((p), (n))
#define unpoison(p, n) ASAN_UNPOISON_MEMORY_REGION((p), (n))
#else
enum { redzone = 0 };
#define poison(p, n) ((void)(p), (void)(n))
#define unpoison(p, n) ((void)(p), (void)(n))
#endif

struct chunk {
	struct chunk *next;
	size_t used, size;
	_Alignas(16) unsigned char data[];
};

struct arena {
	struct chunk *head;
};

/* The failing-allocator hook exists in the unit tests' build alone
 * (CHOREO_TEST_HOOKS); in choreo itself nothing is refused but by the system. */
#ifdef CHOREO_TEST_HOOKS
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
#else
static int refused(void)
{
	return 0;
}
#endif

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
		unpoison(c->data, c->size);
		free(c);
	}
	free(a);
}

void *arena_alloc(arena *a, size_t size)
{
	if (refused())
		return NULL;
	size_t asked = size;
	if (size > SIZE_MAX - 2 * align)
		return NULL;
	size = ((size + align - 1) & ~(size_t)(align - 1)) + redzone;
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
		poison(c->data, want);
	}
	void *p = c->data + c->used;
	assert(((uintptr_t)p & (align - 1)) == 0 && c->used + size <= c->size);
	c->used += size;
	unpoison(p, asked);
	memset(p, 0, asked);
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
	assert(s);
	char *d = arena_alloc(a, n + 1);
	if (d)
		memcpy(d, s, n);
	return d;
}

char *arena_strdup(arena *a, const char *s)
{
	return arena_strndup(a, s, strlen(s));
}
