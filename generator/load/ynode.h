/*
 * ynode: a YAML file read with libyaml into a small tree of nodes.
 *
 * ydoc_read() parses one file with libyaml into nodes allocated from the
 * caller's arena (the caller frees the arena; nothing else to free). Aliases
 * are kept as shared nodes, never copied; a document whose alias expansion
 * passes YNODE_MAX_EXPANDED nodes, nesting deeper than MAX_YAML_DEPTH, or a
 * file larger than MAX_FILE_SIZE is refused. Every node knows its file and its
 * 1-based line and column, so that every reader (yread.h) can report where.
 * The queries below only look: they check nothing and record nothing.
 */
#ifndef CHOREO_YNODE_H
#define CHOREO_YNODE_H

#include <stdbool.h>
#include <stddef.h>

#include "../base/arena.h"
#include "../base/diag.h"
#include "../base/limits.h"

enum { YNODE_MAX_EXPANDED = 1 << 24 };

typedef enum { YNODE_SCALAR, YNODE_SEQUENCE, YNODE_MAPPING } ynode_kind;

/* The type an explicit tag claims (`!!str 24`), checked by the reads (yread.h);
 * YNODE_TAG_NONE without a tag. Other tags are refused when read. */
typedef enum {
	YNODE_TAG_NONE,
	YNODE_TAG_STR, /* !!str, or the non-specific ! */
	YNODE_TAG_INT,
	YNODE_TAG_FLOAT,
	YNODE_TAG_BOOL,
	YNODE_TAG_NULL,
	YNODE_TAG_SEQ,
	YNODE_TAG_MAP,
} ynode_tag;

typedef struct ynode ynode;
struct ynode {
	ynode_kind kind;
	ynode_tag tag;
	const char *file;
	int line, column;
	bool plain;	  /* a scalar written without quotes */
	const char *text; /* scalar, NUL-terminated */
	size_t length;
	ynode **items; /* sequence: items; mapping: key, value, key, value ... */
	size_t count;  /* items in a sequence, pairs in a mapping */
};

/* NULL after recording why (cannot read, syntax, limits, empty). */
ynode *ydoc_read(arena *a, const char *path, diag_list *d);

diag_pos ynode_pos(const ynode *n);
/* An empty plain scalar, `~` or `null`. */
bool ynode_is_null(const ynode *n);
const char *ynode_kind_name(const ynode *n);

/* Mapping entries by index: key text and value. */
const char *ymap_key(const ynode *map, size_t i);
const ynode *ymap_key_node(const ynode *map, size_t i);
const ynode *ymap_value(const ynode *map, size_t i);
/* The value of `key`, or NULL. */
const ynode *ymap_get(const ynode *map, const char *key);

#endif
