/*
 * infile: a whole input file read into memory, checked before it is opened.
 *
 * What the path names is looked at first: a folder, a FIFO, a device or a
 * socket is never opened (opening a FIFO would wait for a writer, and a
 * device may do anything), and is reported as what it is. A regular file is
 * opened without blocking, checked again, and read to its end. The text is
 * malloc'd and NUL-terminated; the caller frees it.
 */
#ifndef CHOREO_LOAD_INFILE_H
#define CHOREO_LOAD_INFILE_H

#include <stddef.h>
#include <sys/types.h>

#include "diag.h"

typedef enum {
	INFILE_OK,
	INFILE_NOT_REGULAR, /* *why: what it is ("a folder", "a FIFO" ...) */
	INFILE_TOO_LARGE,   /* more than `max` bytes */
	INFILE_ERROR,	    /* *why: the system's message */
	INFILE_NO_MEMORY,
} infile_status;

typedef struct {
	char *text; /* length bytes and a NUL */
	size_t length;
	mode_t mode; /* the file's permission bits */
} infile;

infile_status infile_read(const char *path, size_t max, infile *out, const char **why);

/* The whole text of an input file the user named (a choreography, a library
 * file, a BVH take), or NULL after recording the one message each failure
 * gets at `path` ("cannot read: ...", "file is larger than 64 MiB" for
 * max = MAX_FILE_SIZE (base/limits.h), or out of memory). The caller frees the text. */
char *infile_text(const char *path, size_t max, size_t *length, diag_list *d);

/* What a file of this st_mode is, for messages: "a folder", "a FIFO",
 * "a device", "a socket", "a regular file". */
const char *infile_kind(mode_t mode);

#endif
