/*
 * follow: a path's `follow:` list read into character->follow (choreo(5) "A path").
 *
 * Internal to load/. Called once the character's bones are built: each role
 * names a bone of the character's own figure, whose end is a contact point.
 * Checks that `at` is given only at the path's start. Allocates from l->out.
 */
#ifndef CHOREO_FOLLOW_H
#define CHOREO_FOLLOW_H

#include "loader.h"

/* `path` may be NULL (a character without a path). */
bool load_follow(loader *l, const ynode *path, character *c);

#endif
