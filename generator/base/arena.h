/*
 * arena: one owner for a loaded model's memory, freed at once.
 *
 * arena_alloc returns zeroed memory aligned for any type, or NULL when the
 * system (or the test hook) refuses; nothing inside is freed on its own.
 * arena_free takes NULL.
 *
 * Every allocation of choreo goes through these (arena_alloc, xmalloc,
 * xcalloc, xrealloc), so that one test hook reaches every out-of-memory
 * path: arena_fail_after(n) makes the n-th allocation from now fail (each
 * call counts), and arena_fail_after(0) turns it off. tests/unit/test_oom.c
 * walks it over every n of a small load, its pose and one frame's text. The
 * hook is built only with CHOREO_TEST_HOOKS defined (the unit tests' copy of
 * arena.c, see the Makefile): choreo itself has none.
 */
#ifndef CHOREO_ARENA_H
#define CHOREO_ARENA_H

#include <stddef.h>

typedef struct arena arena;

arena *arena_new(void);
void arena_free(arena *a);
void *arena_alloc(arena *a, size_t size);
/* count * size bytes, NULL on overflow as well. */
void *arena_array(arena *a, size_t count, size_t size);
char *arena_strndup(arena *a, const char *s, size_t n);
char *arena_strdup(arena *a, const char *s);

/* malloc/calloc/realloc through the same test hook, for buffers outside an
 * arena. */
void *xmalloc(size_t size);
void *xcalloc(size_t count, size_t size);
void *xrealloc(void *p, size_t size);

#ifdef CHOREO_TEST_HOOKS
void arena_fail_after(unsigned long n);
#endif

#endif
