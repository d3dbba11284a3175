/*
 * strmap: strings to pointers, in time that does not depend on the strings.
 *
 * A table with open addressing that doubles as it fills, hashed with
 * SipHash-1-3 under a key drawn once per process, so that no choice of names
 * (anchors, lights, bones, identifiers) can make them collide on purpose: the
 * cost of n insertions and lookups stays O(n) whatever the names ("hash
 * flooding"). The order of entries is never observed, so the output stays
 * the same from run to run.
 *
 * Everything is allocated from the arena given to strmap_new (borrowed; it is
 * freed with the arena). Keys are borrowed too: they must live as long as the
 * map. A NULL return means out of memory.
 */
#ifndef CHOREO_STRMAP_H
#define CHOREO_STRMAP_H

#include <stdbool.h>
#include <stddef.h>

#include "arena.h"

typedef struct strmap strmap;

strmap *strmap_new(arena *a);

/* The value stored under key, or NULL. */
void *strmap_get(const strmap *m, const char *key);

/* The slot of key's value, made (holding NULL, *added true) when key is new;
 * NULL when memory runs out. */
void **strmap_slot(strmap *m, const char *key, bool *added);

size_t strmap_count(const strmap *m);

#endif
