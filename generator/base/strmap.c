#include "strmap.h"

#include <assert.h>
#include <stdint.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

typedef struct {
	const char *key; /* NULL: empty */
	uint64_t hash;
	void *value;
} entry;

struct strmap {
	arena *arena;
	entry *entries;
	size_t cap, count; /* cap a power of two; count <= cap / 2 */
};

/* ---- SipHash-1-3 (Aumasson and Bernstein), 64-bit output ------------------- */

static uint64_t rotl(uint64_t x, int b)
{
	return (x << b) | (x >> (64 - b));
}

#define SIPROUND                   \
	do {                       \
		v0 += v1;          \
		v1 = rotl(v1, 13); \
		v1 ^= v0;          \
		v0 = rotl(v0, 32); \
		v2 += v3;          \
		v3 = rotl(v3, 16); \
		v3 ^= v2;          \
		v0 += v3;          \
		v3 = rotl(v3, 21); \
		v3 ^= v0;          \
		v2 += v1;          \
		v1 = rotl(v1, 17); \
		v1 ^= v2;          \
		v2 = rotl(v2, 32); \
	} while (0)

static uint64_t siphash13(const uint64_t k[2], const unsigned char *s, size_t n)
{
	uint64_t v0 = k[0] ^ 0x736f6d6570736575ull, v1 = k[1] ^ 0x646f72616e646f6dull;
	uint64_t v2 = k[0] ^ 0x6c7967656e657261ull, v3 = k[1] ^ 0x7465646279746573ull;
	size_t whole = n - n % 8;
	for (size_t i = 0; i < whole; i += 8) {
		uint64_t m = 0;
		for (int b = 7; b >= 0; b--)
			m = (m << 8) | s[i + (size_t)b];
		v3 ^= m;
		SIPROUND;
		v0 ^= m;
	}
	uint64_t last = (uint64_t)(n & 0xff) << 56;
	for (size_t i = whole; i < n; i++)
		last |= (uint64_t)s[i] << (8 * (i - whole));
	v3 ^= last;
	SIPROUND;
	v0 ^= last;
	v2 ^= 0xff;
	SIPROUND;
	SIPROUND;
	SIPROUND;
	return v0 ^ v1 ^ v2 ^ v3;
}

/* The per-process key: the clock, the process and where the stack and the
 * code were placed (ASLR), mixed; not guessable from the input alone. */
static const uint64_t *hash_key(void)
{
	static uint64_t key[2];
	static bool ready;
	if (!ready) {
		struct timespec t;
		clock_gettime(CLOCK_REALTIME, &t);
		uint64_t seed[4] = {(uint64_t)t.tv_nsec, (uint64_t)t.tv_sec,
				    (uint64_t)getpid(), (uint64_t)(uintptr_t)&t};
		const uint64_t zero[2] = {0x9e3779b97f4a7c15ull,
					  (uint64_t)(uintptr_t)&hash_key};
		key[0] = siphash13(zero, (const unsigned char *)seed, sizeof(seed));
		seed[0] ^= key[0];
		key[1] = siphash13(zero, (const unsigned char *)seed, sizeof(seed));
		ready = true;
	}
	return key;
}

/* ---- the table --------------------------------------------------------------- */

strmap *strmap_new(arena *a)
{
	strmap *m = arena_alloc(a, sizeof(*m));
	if (!m)
		return NULL;
	m->arena = a;
	m->cap = 16;
	m->entries = arena_array(a, m->cap, sizeof(*m->entries));
	return m->entries ? m : NULL;
}

static entry *find(entry *entries, size_t cap, const char *key, uint64_t hash)
{
	assert(cap > 0 && (cap & (cap - 1)) == 0); /* a power of two, half empty */
	for (size_t i = (size_t)hash & (cap - 1);; i = (i + 1) & (cap - 1)) {
		entry *e = &entries[i];
		if (!e->key || (e->hash == hash && strcmp(e->key, key) == 0))
			return e;
	}
}

static bool grow(strmap *m)
{
	size_t cap = m->cap * 2;
	entry *entries = arena_array(m->arena, cap, sizeof(*entries));
	if (!entries)
		return false;
	for (size_t i = 0; i < m->cap; i++)
		if (m->entries[i].key)
			*find(entries, cap, m->entries[i].key,
			      m->entries[i].hash) = m->entries[i];
	assert(m->count <= cap / 4);
	m->entries = entries; /* the old table stays in the arena */
	m->cap = cap;
	return true;
}

void *strmap_get(const strmap *m, const char *key)
{
	assert(m && key);
	uint64_t hash = siphash13(hash_key(), (const unsigned char *)key, strlen(key));
	return find(m->entries, m->cap, key, hash)->value;
}

void **strmap_slot(strmap *m, const char *key, bool *added)
{
	assert(m && key && added);
	uint64_t hash = siphash13(hash_key(), (const unsigned char *)key, strlen(key));
	entry *e = find(m->entries, m->cap, key, hash);
	*added = !e->key;
	if (e->key)
		return &e->value;
	if (m->count + 1 > m->cap / 2) {
		if (!grow(m))
			return NULL;
		e = find(m->entries, m->cap, key, hash);
	}
	e->key = key;
	e->hash = hash;
	e->value = NULL;
	m->count++;
	return &e->value;
}

size_t strmap_count(const strmap *m)
{
	return m->count;
}
