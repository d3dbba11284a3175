/*
 * yread: checked reads of ynode trees, the one place each rule of the files
 * is checked (choreo(5) "Rules for every file", "LIMITS"): mapping keys, numbers, counts,
 * vectors, names.
 *
 * Each reader records one diagnostic at the offending node and returns false
 * on bad input; none prints. Strings they return are NUL-terminated and
 * borrowed from the node (its arena). `what` names the value in messages.
 */
#ifndef CHOREO_YREAD_H
#define CHOREO_YREAD_H

#include <stdbool.h>
#include <stddef.h>

#include "../base/diag.h"
#include "../base/xform.h"
#include "ynode.h"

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
bool ymap_key_is_new(const ynode *map, size_t i, const char *what, diag_list *d);
/* Records "missing key 'KEY' in WHAT" at the mapping when absent. */
const ynode *ymap_require(const ynode *map, const char *key, const char *what,
			  diag_list *d);

bool yread_sequence(const ynode *n, const char *what, diag_list *d);
/* A sequence of at least one item; `why_empty` is the message for none. */
bool yread_some(const ynode *n, const char *what, const char *why_empty, diag_list *d);
/* A value that is one number or a pair: the nodes of its two values into
 * both (a single one's twice), or false after "WHAT must be a number or PAIR,
 * not NOT_PREFIX%zu" (the list's length). */
bool yread_one_or_pair(const ynode *n, const char *what, const char *pair,
		       const char *not_prefix, const ynode *both[2], diag_list *d);
bool yread_number(const ynode *n, const char *what, double *out, diag_list *d);
/* A number in [lo, hi]. */
bool yread_number_in(const ynode *n, const char *what, double lo, double hi, double *out,
		     diag_list *d);
/* A number of at least 1e-6 ("positive": sizes, scales, lengths). */
bool yread_positive(const ynode *n, const char *what, double *out, diag_list *d);
/* A whole number in [0, max]. */
bool yread_count(const ynode *n, const char *what, long max, long *out, diag_list *d);
bool yread_bool(const ynode *n, const char *what, bool *out, diag_list *d);
bool yread_vec3(const ynode *n, const char *what, vec3 *out, diag_list *d);
/* A vec3 whose components are each in [lo, hi]: "WHAT components must be
 * between LO and HI, not X" at the first that is not. */
bool yread_vec3_in(const ynode *n, const char *what, double lo, double hi, vec3 *out,
		   diag_list *d);
/* A vec3 whose components are each at least 1e-6, as yread_positive. */
bool yread_vec3_positive(const ynode *n, const char *what, vec3 *out, diag_list *d);
/* Any scalar that is not null. */
bool yread_string(const ynode *n, const char *what, const char **out, diag_list *d);
/* One of two words, any other scalar (a number too) refused with "WHAT
 * must be 'FIRST' or 'SECOND', not 'TEXT'"; *is_second says which. */
bool yread_either(const ynode *n, const char *what, const char *first, const char *second,
		  bool *is_second, diag_list *d);
/* A name: [A-Za-z_][A-Za-z0-9_-]{0,62}. */
bool yread_name(const ynode *n, const char *what, const char **out, diag_list *d);
/* A POV-Ray identifier: [A-Z][A-Za-z0-9_]{0,39}. */
bool yread_ident(const ynode *n, const char *what, const char **out, diag_list *d);

#endif
