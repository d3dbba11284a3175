/*
 * character: a choreography's character built from its figures (choreo(5)
 * "SUBSTITUTION") and given its scripts and path.
 *
 * Internal to load/. Everything is allocated from l->out.
 */
#ifndef CHOREO_CHARACTER_H
#define CHOREO_CHARACTER_H

#include "loader.h"

/* Reads one entry of `characters:` into out. */
bool load_character(loader *l, const ynode *n, bool substitute_all, character *out);

#endif
