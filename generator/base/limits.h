/*
 * limits: choreo's limits, written once (choreo(5) "LIMITS", and the numbers
 * beside it). Each is an error past it, at load, at import or on the command
 * line; every message that names one is formatted from here.
 *
 * Macros (Lua's llimits.h), so that a message can also spell a limit the way
 * a user writes it: LIMIT_TEXT(MAX_MAGNITUDE) is "1e9", not printf's "1e+09".
 * Nothing to allocate or free.
 */
#ifndef CHOREO_BASE_LIMITS_H
#define CHOREO_BASE_LIMITS_H

#define MAX_FIGURE_BONES 256	  /* bones in a figure (and joints in a BVH take) */
#define MAX_CHAIN_DEPTH 64	  /* a bone chain's depth */
#define MAX_CHARACTER_BONES 65536 /* bones in a character, after substitution */
#define MAX_DRAWN_BONES 1000000	  /* drawn in one frame, over every character */
#define MAX_FRAMES 10000000	  /* frames of a choreography (and of an import) */
#define MAX_YAML_DEPTH 512	  /* YAML nesting */
#define MAX_LIST_ITEMS 100000	  /* entries in a list (and frames of a BVH take) */
#define MAX_FILE_MIB 64L	  /* a file read (YAML, include, BVH), in MiB */
#define MAX_FILE_SIZE (MAX_FILE_MIB * 1024 * 1024)
#define MAX_IMAGE_SIZE 65536 /* an image's width or height */
#define MAX_NAME_LENGTH 63   /* a name: [A-Za-z_][A-Za-z0-9_-], this long */
/* Every number read, and every number in the scene text, at most this in
 * size: POV-Ray reads it exactly enough, and nothing is `inf` or `nan`. */
#define MAX_MAGNITUDE 1e9

/* A limit spelled as it is written above, for a message's text. */
#define LIMIT_TEXT(limit) LIMIT_TEXT_(limit)
#define LIMIT_TEXT_(limit) #limit

#endif
