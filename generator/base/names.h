/*
 * names: the spelling rules of the names in choreo's files and its text
 * (choreo(5) "Rules for every file"), whatever the locale. Pure; nothing allocates.
 */
#ifndef CHOREO_NAMES_H
#define CHOREO_NAMES_H

#include "limits.h"

#include <stdbool.h>

/* A name (figures, bones, classes, actions, characters, lights):
 * [A-Za-z_][A-Za-z0-9_-]{0,MAX_NAME_LENGTH - 1}. */
bool is_name(const char *s);
/* The rule for a name, as messages say it. */
#define NAME_RULE "[A-Za-z_][A-Za-z0-9_-], at most " LIMIT_TEXT(MAX_NAME_LENGTH)
/* A POV-Ray identifier (shapes, textures): [A-Z][A-Za-z0-9_]{0,39}. */
bool is_ident(const char *s);
/* A file name choreo takes or makes (include files, the frames' base name):
 * not empty, only letters, digits, '_', '-' and '.', whatever the locale. */
bool is_file_name(const char *s);

#endif
