/*
 * names: the spelling rules of the names in choreo's files and its text
 * (SPEC section 2), whatever the locale. Pure; nothing allocates.
 */
#ifndef CHOREO_NAMES_H
#define CHOREO_NAMES_H

#include <stdbool.h>

/* A name (figures, bones, classes, actions, characters, lights):
 * [A-Za-z_][A-Za-z0-9_-]{0,62}. */
bool is_name(const char *s);
/* A POV-Ray identifier (shapes, textures): [A-Z][A-Za-z0-9_]{0,39}. */
bool is_ident(const char *s);
/* A file name choreo takes or makes (include files, the frames' base name):
 * not empty, only letters, digits, '_', '-' and '.', whatever the locale. */
bool is_file_name(const char *s);

#endif
