/* Include files: found, read once, and scanned for the identifiers they declare. */
#include <ctype.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../base/infile.h"
#include "../base/povscan.h"
#include "../base/strmap.h"
#include "includes.h"

/* A plain file name that cannot name a folder ('.', '..'). */
static bool is_include_name(const char *s)
{
	return s[0] != '.' && strlen(s) <= 128 && is_file_name(s);
}

typedef struct {
	const char **names;
	size_t *files;
	size_t count, cap;
} declarations;

static bool add_declaration(loader *l, declarations *ds, const char *start, size_t length,
			    size_t file)
{
	if (ds->count == ds->cap) {
		size_t grown = ds->cap ? ds->cap * 2 : 64;
		const char **names = arena_array(l->scratch, grown, sizeof(*names));
		size_t *files = arena_array(l->scratch, grown, sizeof(*files));
		if (!names || !files)
			return loader_out_of_memory(l);
		if (ds->count) {
			memcpy(names, ds->names, ds->count * sizeof(*names));
			memcpy(files, ds->files, ds->count * sizeof(*files));
		}
		ds->names = names;
		ds->files = files;
		ds->cap = grown;
	}
	const char *name = arena_strndup(l->scratch, start, length);
	if (!name)
		return loader_out_of_memory(l);
	ds->names[ds->count] = name;
	ds->files[ds->count++] = file;
	return true;
}

/* Records every `#declare NAME` of an include file's text, outside comments
 * and strings. */
static bool scan_declares(loader *l, const char *text, size_t length, size_t file,
			  declarations *ds)
{
	const char *end = text + length;
	for (const char *p = povscan_directive(text, end); p < end;
	     p = povscan_directive(p, end)) {
		const char *q = ++p;
		while (q < end && (*q == ' ' || *q == '\t'))
			q++;
		if ((size_t)(end - q) < 8 || memcmp(q, "declare", 7) != 0 ||
		    !isspace((unsigned char)q[7]))
			continue;
		q += 8;
		while (q < end && isspace((unsigned char)*q))
			q++;
		const char *start = q;
		while (q < end && (isalnum((unsigned char)*q) || *q == '_'))
			q++;
		if (q != start &&
		    !add_declaration(l, ds, start, (size_t)(q - start), file))
			return false;
		p = q;
	}
	return true;
}

static bool read_text(loader *l, const char *path, const ynode *ref, include_file *out)
{
	infile in;
	const char *why;
	switch (infile_read(path, (size_t)MAX_FILE_SIZE, &in, &why)) {
	case INFILE_OK:
		break;
	case INFILE_NOT_REGULAR:
		diag_error(l->d, ynode_pos(ref),
			   "cannot read include file '%s': '%s' is %s, not a regular "
			   "file",
			   out->name, path, why);
		return false;
	case INFILE_TOO_LARGE:
		diag_error(l->d, ynode_pos(ref),
			   "include file '%s' is larger than %ld MiB", out->name,
			   MAX_FILE_MIB);
		return false;
	case INFILE_ERROR:
		diag_error(l->d, ynode_pos(ref), "cannot read include file '%s': %s",
			   out->name, why);
		return false;
	case INFILE_NO_MEMORY:
		return loader_out_of_memory(l);
	}
	char *copy = arena_strndup(l->out, in.text, in.length);
	free(in.text);
	if (!copy)
		return loader_out_of_memory(l);
	out->path = arena_strdup(l->out, path);
	out->text = copy;
	out->length = in.length;
	out->mode = in.mode;
	return out->path != NULL || loader_out_of_memory(l);
}

bool load_includes(loader *l, const include_request *wanted, size_t count,
		   const char *beside, const char *shapes_dir, include_file *out)
{
	declarations ds = {NULL, NULL, 0, 0};
	strmap *listed = strmap_new(l->scratch); /* name to its index + 1 */
	if (!listed)
		return loader_out_of_memory(l);
	for (size_t i = 0; i < count; i++) {
		const include_request *w = &wanted[i];
		if (!is_include_name(w->name)) {
			diag_error(l->d, ynode_pos(w->ref),
				   "include file '%.64s' must be a plain file name "
				   "(letters, digits, '_', '-', '.')",
				   w->name);
			return false;
		}
		bool fresh;
		void **slot = strmap_slot(listed, w->name, &fresh);
		if (!slot)
			return loader_out_of_memory(l);
		if (fresh) {
			*slot = (void *)(uintptr_t)(i + 1);
		} else {
			if ((uintptr_t)*slot == 1)
				diag_error(l->d, ynode_pos(w->ref),
					   "include file '%s' is always included; leave "
					   "it out of include",
					   w->name);
			else
				diag_error(l->d, ynode_pos(w->ref),
					   "include file '%s' is listed twice", w->name);
			return false;
		}
		const char *path = library_find_file(l->lib, beside, w->name, shapes_dir);
		if (!path) {
			diag_error(l->d, ynode_pos(w->ref),
				   "include file '%s' not found beside the "
				   "choreography, in its library folders or in the "
				   "shapes folder",
				   w->name);
			return false;
		}
		if (!(out[i].name = arena_strdup(l->out, w->name)))
			return loader_out_of_memory(l);
		if (!read_text(l, path, w->ref, &out[i]) ||
		    !scan_declares(l, out[i].text, out[i].length, i, &ds))
			return false;
	}
	l->declared = ds.names;
	l->declared_in = ds.files;
	l->declared_count = ds.count;
	l->includes = out;
	return loader_index_declarations(l);
}
