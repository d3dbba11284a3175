/*
 * reach: how far a character's numbers can go in the scene text.
 *
 * A bound, over every frame, of the size of every number the matrices of a
 * character's drawn bones can hold (choreo(5) "LIMITS": choreo never writes a number
 * past 1e9). Scales multiply down a bone chain and translations add up, so the
 * bound follows the chain: each bone's largest scale over the actions its
 * script plays (and rest, 1), its largest translation (times the entry's k),
 * its position, radius and extent, and the largest coordinate of the
 * character's path keys. It reads a finished character and borrows it.
 */
#ifndef CHOREO_LOAD_REACH_H
#define CHOREO_LOAD_REACH_H

#include "../model.h"

/* Bounds stop growing here, so that they stay finite and comparable. */
#define REACH_HUGE 1e300

typedef struct {
	double bound; /* the largest size a number can reach */
	/* the largest distance from the character's origin of a point of any of
	 * its bones (pivot, end, the matrix's axes), in its own frame: a bound
	 * for a path that follows contacts, which `bound` holds only at its start */
	double body;
	const character_bone *where; /* the drawn bone that reaches it; NULL: none */
} reach;

/* The character's reach into *out; false when out of memory (*out unset). */
bool character_reach(const character *c, reach *out);

#endif
