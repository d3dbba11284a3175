/*
 * Prints N names (a letter and digits) whose 32-bit FNV-1a hashes agree in
 * their low 10 bits: names that all fall into one bucket of a 1024-bucket
 * table hashed that way, the worst case of a fixed-size table.
 *
 *   collide N
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

static uint32_t fnv1a(const char *s)
{
	uint32_t h = 2166136261u;
	while (*s)
		h = (h ^ (unsigned char)*s++) * 16777619u;
	return h;
}

int main(int argc, char **argv)
{
	long n = argc > 1 ? atol(argv[1]) : 0;
	char name[32];
	for (unsigned long i = 0; n > 0; i++) {
		snprintf(name, sizeof(name), "a%lu", i);
		if ((fnv1a(name) & 1023) == 0) {
			puts(name);
			n--;
		}
	}
	return 0;
}
