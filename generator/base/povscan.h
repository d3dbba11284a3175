/*
 * povscan: POV-Ray's text as its tokenizer sees it, for the two readers of
 * include files (the declarations load/includes.c collects, the #include
 * lines emit/povtext.c inlines): both skip comments and strings the same way.
 *
 * A `// ...` comment runs to the end of its line; a block comment nests, each
 * `/ *` inside opening one more level; a string ends at a quote that no
 * backslash escapes; a comment or string that is not closed runs to the end
 * of the text, as POV-Ray would stop there. Pure: reads [p, end) only.
 */
#ifndef CHOREO_BASE_POVSCAN_H
#define CHOREO_BASE_POVSCAN_H

/* The first '#' at or after p outside comments and strings, or end. p must
 * itself be outside any comment or string (the text's start, or just past
 * what an earlier call returned). */
const char *povscan_directive(const char *p, const char *end);

#endif
