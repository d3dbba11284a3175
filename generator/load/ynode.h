/*
 * ynode: a YAML file read into a small tree of checked nodes, and typed reads.
 *
 * ydoc_read() parses one file with libyaml into nodes allocated from the
 * caller's arena (the caller frees the arena; nothing else to free). Aliases
 * are kept as shared nodes, never copied; a document whose alias expansion
 * passes YNODE_MAX_EXPANDED nodes, nesting deeper than YNODE_MAX_DEPTH, or a
 * file larger than YNODE_MAX_FILE is refused. Every node knows its file and its
 * 1-based line and column, so that every reader below can report where.
 *
 * The readers record a diagnostic at the offending node and return false on bad
 * input; they never print. Strings they return are NUL-terminated and borrowed
 * from the node (the arena).
 */
#ifndef CHOREO_YNODE_H
#define CHOREO_YNODE_H

#include <stdbool.h>
#include <stddef.h>

#include "../arena.h"
#include "../diag.h"
#include "../xform.h"

enum {
	YNODE_MAX_DEPTH = 512,
	YNODE_MAX_ITEMS = 100000,
	YNODE_MAX_EXPANDED = 1 << 24,
};
#define YNODE_MAX_FILE (64L * 1024 * 1024)

typedef enum { YNODE_SCALAR, YNODE_SEQUENCE, YNODE_MAPPING } ynode_kind;

/* The type an explicit tag claims (`!!str 24`), checked by the reads below;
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
	bool plain;       /* a scalar written without quotes */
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

/*
 * Checks that `map` is a mapping (`what` names it in the message), and that
 * its keys are plain scalars, unique, and among `known` (NULL-terminated);
 * an unknown key gets a `did you mean` when one known key is close.
 */
bool ymap_check(const ynode *map, const char *what, const char *const *known,
		diag_list *d);
/*
 * For mappings whose keys are the user's (bone roles, figure names), checked
 * key by key as they are read: false after recording "duplicate key 'KEY' in
 * WHAT" when key i repeats one of the keys before it.
 */
bool ymap_key_is_new(const ynode *map, size_t i, const char *what,
		     diag_list *d);
/* Records "missing key 'KEY' in WHAT" at the mapping when absent. */
const ynode *ymap_require(const ynode *map, const char *key, const char *what,
			  diag_list *d);

bool yread_sequence(const ynode *n, const char *what, diag_list *d);
bool yread_number(const ynode *n, const char *what, double *out, diag_list *d);
/* A number in [lo, hi]. */
bool yread_number_in(const ynode *n, const char *what, double lo, double hi,
		     double *out, diag_list *d);
/* A number of at least 1e-6 ("positive": sizes, scales, lengths). */
bool yread_positive(const ynode *n, const char *what, double *out,
		    diag_list *d);
/* A whole number in [0, max]. */
bool yread_count(const ynode *n, const char *what, long max, long *out,
		 diag_list *d);
bool yread_bool(const ynode *n, const char *what, bool *out, diag_list *d);
bool yread_vec3(const ynode *n, const char *what, vec3 *out, diag_list *d);
/* A vec3 whose components are each in [lo, hi]: "WHAT components must be
 * between LO and HI, not X" at the first that is not. */
bool yread_vec3_in(const ynode *n, const char *what, double lo, double hi,
		   vec3 *out, diag_list *d);
/* A vec3 whose components are each at least 1e-6, as yread_positive. */
bool yread_vec3_positive(const ynode *n, const char *what, vec3 *out,
			 diag_list *d);
/* Any scalar that is not null. */
bool yread_string(const ynode *n, const char *what, const char **out,
		  diag_list *d);
/* A name: [A-Za-z_][A-Za-z0-9_-]{0,62}. */
bool yread_name(const ynode *n, const char *what, const char **out,
		diag_list *d);
/* A POV-Ray identifier: [A-Z][A-Za-z0-9_]{0,39}. */
bool yread_ident(const ynode *n, const char *what, const char **out,
		 diag_list *d);

bool is_name(const char *s);
bool is_ident(const char *s);
/* A file name choreo takes or makes (include files, the frames' base name):
 * not empty, only letters, digits, '_', '-' and '.', whatever the locale. */
bool is_file_name(const char *s);

/* Absolute value bound for every number read: keeps scenes in POV-Ray's range. */
#define YNODE_MAX_MAGNITUDE 1e9

#endif
