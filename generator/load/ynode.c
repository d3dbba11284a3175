#include "ynode.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "../base/infile.h"
#include "../base/strmap.h"

/* ---- reading the file ---------------------------------------------------- */

static diag_pos file_pos(const char *path)
{
	diag_pos p = {path, 0, 0};
	return p;
}

static unsigned char *read_file(const char *path, size_t *size, diag_list *d)
{
	return (unsigned char *)infile_text(path, (size_t)MAX_FILE_SIZE, size, d);
}

/* ---- building the tree from libyaml's events ------------------------------ */

typedef struct {
	ynode *node;
	ynode **items;
	size_t count, cap;
	size_t weight; /* nodes once aliases are expanded, saturating */
	char *anchor;
} open_node;

typedef struct {
	ynode *node;
	size_t weight;
} anchor_entry;

typedef struct {
	arena *arena;
	const char *path;
	diag_list *d;
	open_node stack[MAX_YAML_DEPTH + 1];
	int depth;
	ynode *root;
	size_t root_weight;
	int documents;
	strmap *anchors; /* name to anchor_entry: any names, linear time */
} builder;

static diag_pos mark_pos(const builder *b, yaml_mark_t m)
{
	diag_pos p = {b->path, (int)m.line + 1, (int)m.column + 1};
	return p;
}

static bool out_of_memory(builder *b)
{
	diag_out_of_memory(b->d);
	return false;
}

/* A name given again names the newer node from here on (YAML 1.1). */
static bool remember_anchor(builder *b, const char *name, ynode *n, size_t weight)
{
	anchor_entry *e = arena_alloc(b->arena, sizeof(*e));
	char *key = arena_strdup(b->arena, name);
	bool added;
	void **slot = e && key ? strmap_slot(b->anchors, key, &added) : NULL;
	if (!slot)
		return out_of_memory(b);
	e->node = n;
	e->weight = weight;
	*slot = e;
	return true;
}

static size_t add_weight(size_t a, size_t b)
{
	return a > SIZE_MAX - b ? SIZE_MAX : a + b;
}

/* Hands a finished node to the collection that holds it, or makes it root. */
static bool attach(builder *b, ynode *n, size_t weight, yaml_mark_t mark)
{
	if (b->depth == 0) {
		b->root = n;
		b->root_weight = weight;
		return true;
	}
	open_node *parent = &b->stack[b->depth - 1];
	if (parent->count == parent->cap) {
		size_t cap = parent->cap ? parent->cap * 2 : 8;
		ynode **grown = xrealloc(parent->items, cap * sizeof(*grown));
		if (!grown)
			return out_of_memory(b);
		parent->items = grown;
		parent->cap = cap;
	}
	size_t per_entry = parent->node->kind == YNODE_MAPPING ? 2 : 1;
	if (parent->count >= per_entry * (size_t)MAX_LIST_ITEMS) {
		diag_error(b->d, mark_pos(b, mark),
			   "more than %d entries in one list or mapping", MAX_LIST_ITEMS);
		return false;
	}
	parent->items[parent->count++] = n;
	parent->weight = add_weight(parent->weight, weight);
	if (parent->weight > YNODE_MAX_EXPANDED) {
		diag_error(b->d, mark_pos(b, mark),
			   "the document expands to more than %d nodes through aliases",
			   YNODE_MAX_EXPANDED);
		return false;
	}
	return true;
}

static ynode *new_node(builder *b, ynode_kind kind, yaml_mark_t mark)
{
	ynode *n = arena_alloc(b->arena, sizeof(*n));
	if (!n) {
		out_of_memory(b);
		return NULL;
	}
	n->kind = kind;
	n->file = b->path;
	n->line = (int)mark.line + 1;
	n->column = (int)mark.column + 1;
	return n;
}

/* "!!str" for YAML's own tags, the tag itself otherwise. */
static const char *shown_tag(const char *tag, char *buf, size_t n)
{
	static const char core[] = "tag:yaml.org,2002:";
	if (strncmp(tag, core, sizeof(core) - 1) == 0) {
		snprintf(buf, n, "!!%.40s", tag + sizeof(core) - 1);
		return buf;
	}
	snprintf(buf, n, "%.40s", tag);
	return buf;
}

/* The node's explicit tag, when it is one of those choreo reads and fits a
 * node of its kind; false after recording why otherwise. */
static bool read_tag(builder *b, ynode *n, const yaml_char_t *tag, yaml_mark_t mark)
{
	static const struct {
		const char *name;
		ynode_tag tag;
		ynode_kind kind;
	} known[] = {
		{"!", YNODE_TAG_STR, YNODE_SCALAR},
		{"tag:yaml.org,2002:str", YNODE_TAG_STR, YNODE_SCALAR},
		{"tag:yaml.org,2002:int", YNODE_TAG_INT, YNODE_SCALAR},
		{"tag:yaml.org,2002:float", YNODE_TAG_FLOAT, YNODE_SCALAR},
		{"tag:yaml.org,2002:bool", YNODE_TAG_BOOL, YNODE_SCALAR},
		{"tag:yaml.org,2002:null", YNODE_TAG_NULL, YNODE_SCALAR},
		{"tag:yaml.org,2002:seq", YNODE_TAG_SEQ, YNODE_SEQUENCE},
		{"tag:yaml.org,2002:map", YNODE_TAG_MAP, YNODE_MAPPING},
	};
	n->tag = YNODE_TAG_NONE;
	if (!tag)
		return true;
	char shown[64];
	for (size_t i = 0; i < sizeof(known) / sizeof(*known); i++) {
		if (strcmp((const char *)tag, known[i].name) != 0)
			continue;
		if (known[i].kind != n->kind && !(n->kind != YNODE_SCALAR && i == 0)) {
			diag_error(b->d, mark_pos(b, mark), "tag '%s' on %s",
				   shown_tag((const char *)tag, shown, sizeof(shown)),
				   n->kind == YNODE_MAPPING    ? "a mapping"
				   : n->kind == YNODE_SEQUENCE ? "a list"
							       : "a scalar");
			return false;
		}
		n->tag = n->kind == YNODE_SCALAR ? known[i].tag : YNODE_TAG_NONE;
		return true;
	}
	diag_error(b->d, mark_pos(b, mark),
		   "tag '%s' is not one choreo reads (!!str, !!int, !!float, "
		   "!!bool, !!null, !!seq, !!map)",
		   shown_tag((const char *)tag, shown, sizeof(shown)));
	return false;
}

static bool on_scalar(builder *b, const yaml_event_t *ev)
{
	ynode *n = new_node(b, YNODE_SCALAR, ev->start_mark);
	if (!n)
		return false;
	n->length = ev->data.scalar.length;
	n->text = arena_strndup(b->arena, (const char *)ev->data.scalar.value, n->length);
	if (!n->text)
		return out_of_memory(b);
	n->plain = ev->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
	if (!read_tag(b, n, ev->data.scalar.tag, ev->start_mark))
		return false;
	if (ev->data.scalar.anchor &&
	    !remember_anchor(b, (const char *)ev->data.scalar.anchor, n, 1))
		return false;
	return attach(b, n, 1, ev->start_mark);
}

static bool on_start(builder *b, const yaml_event_t *ev, ynode_kind kind,
		     yaml_char_t *anchor, yaml_char_t *tag)
{
	if (b->depth == MAX_YAML_DEPTH) {
		diag_error(b->d, mark_pos(b, ev->start_mark),
			   "nesting deeper than %d levels", MAX_YAML_DEPTH);
		return false;
	}
	ynode *n = new_node(b, kind, ev->start_mark);
	if (!n || !read_tag(b, n, tag, ev->start_mark))
		return false;
	open_node *o = &b->stack[b->depth++];
	memset(o, 0, sizeof(*o));
	o->node = n;
	o->weight = 1;
	if (anchor && !(o->anchor = arena_strdup(b->arena, (char *)anchor)))
		return out_of_memory(b);
	return true;
}

static bool on_end(builder *b, const yaml_event_t *ev)
{
	open_node *o = &b->stack[--b->depth];
	ynode *n = o->node;
	n->items = arena_array(b->arena, o->count + 1, sizeof(*n->items));
	if (!n->items) {
		free(o->items);
		return out_of_memory(b);
	}
	if (o->count)
		memcpy(n->items, o->items, o->count * sizeof(*n->items));
	free(o->items);
	n->count = n->kind == YNODE_MAPPING ? o->count / 2 : o->count;
	if (o->anchor && !remember_anchor(b, o->anchor, n, o->weight))
		return false;
	return attach(b, n, o->weight, ev->start_mark);
}

static bool on_alias(builder *b, const yaml_event_t *ev)
{
	const char *name = (const char *)ev->data.alias.anchor;
	for (int i = 0; i < b->depth; i++) {
		if (b->stack[i].anchor && strcmp(b->stack[i].anchor, name) == 0) {
			diag_error(b->d, mark_pos(b, ev->start_mark),
				   "alias '*%s' is used inside the node it names", name);
			return false;
		}
	}
	anchor_entry *e = strmap_get(b->anchors, name);
	if (!e) {
		diag_error(b->d, mark_pos(b, ev->start_mark), "unknown alias '*%s'",
			   name);
		return false;
	}
	return attach(b, e->node, e->weight, ev->start_mark);
}

static bool on_event(builder *b, const yaml_event_t *ev)
{
	switch (ev->type) {
	case YAML_DOCUMENT_START_EVENT:
		if (++b->documents > 1) {
			diag_error(b->d, mark_pos(b, ev->start_mark),
				   "more than one document in the file");
			return false;
		}
		return true;
	case YAML_SCALAR_EVENT:
		return on_scalar(b, ev);
	case YAML_SEQUENCE_START_EVENT:
		return on_start(b, ev, YNODE_SEQUENCE, ev->data.sequence_start.anchor,
				ev->data.sequence_start.tag);
	case YAML_MAPPING_START_EVENT:
		return on_start(b, ev, YNODE_MAPPING, ev->data.mapping_start.anchor,
				ev->data.mapping_start.tag);
	case YAML_SEQUENCE_END_EVENT:
	case YAML_MAPPING_END_EVENT:
		return on_end(b, ev);
	case YAML_ALIAS_EVENT:
		return on_alias(b, ev);
	default:
		return true;
	}
}

/* libyaml's reader reports a byte offset: the line and column it falls on. */
static yaml_mark_t offset_mark(const unsigned char *text, size_t offset)
{
	yaml_mark_t m = {offset, 0, 0};
	for (size_t i = 0; i < offset; i++) {
		if (text[i] == '\n') {
			m.line++;
			m.column = 0;
		} else if ((text[i] & 0xc0) != 0x80) {
			m.column++;
		}
	}
	return m;
}

static void syntax_error(builder *b, const yaml_parser_t *p, const unsigned char *text,
			 size_t size)
{
	if (p->error == YAML_MEMORY_ERROR) {
		out_of_memory(b);
		return;
	}
	if (p->error == YAML_READER_ERROR) {
		size_t at = p->problem_offset < size ? p->problem_offset : size;
		/* a bad trailing byte is reported where its sequence starts */
		for (int back = 0; back < 3 && at > 0 && at < size && text[at] < 0xc0 &&
				   text[at - 1] >= 0x80;
		     back++)
			at--;
		if (at < size)
			diag_error(
				b->d, mark_pos(b, offset_mark(text, at)),
				"byte 0x%02x is not valid UTF-8; save the file as UTF-8",
				text[at]);
		else
			diag_error(b->d, mark_pos(b, offset_mark(text, at)),
				   "the file ends inside a UTF-8 character");
		return;
	}
	size_t at = p->problem_mark.index;
	if (at < size && text[at] == '\t') {
		diag_error(b->d, mark_pos(b, p->problem_mark),
			   "a tab character here; YAML indents with spaces only");
		return;
	}
	const char *problem = p->problem ? p->problem : "malformed YAML";
	if (p->context)
		diag_error(b->d, mark_pos(b, p->problem_mark), "%s %s", problem,
			   p->context);
	else
		diag_error(b->d, mark_pos(b, p->problem_mark), "%s", problem);
}

static bool parse_events(builder *b, yaml_parser_t *parser, const unsigned char *text,
			 size_t size)
{
	for (;;) {
		yaml_event_t ev;
		if (!yaml_parser_parse(parser, &ev)) {
			syntax_error(b, parser, text, size);
			return false;
		}
		bool ok = on_event(b, &ev);
		bool done = ev.type == YAML_STREAM_END_EVENT;
		yaml_event_delete(&ev);
		if (!ok)
			return false;
		if (done)
			return true;
	}
}

ynode *ydoc_read(arena *a, const char *path, diag_list *d)
{
	size_t size;
	unsigned char *text = read_file(path, &size, d);
	if (!text)
		return NULL;
	builder *b = xmalloc(sizeof(*b));
	yaml_parser_t parser;
	if (!b || !yaml_parser_initialize(&parser)) {
		diag_out_of_memory(d);
		free(b);
		free(text);
		return NULL;
	}
	memset(b, 0, sizeof(*b));
	b->arena = a;
	b->path = path;
	b->d = d;
	b->anchors = strmap_new(a);
	yaml_parser_set_input_string(&parser, text, size);
	bool ok = b->anchors ? parse_events(b, &parser, text, size) : out_of_memory(b);
	yaml_parser_delete(&parser);
	while (b->depth > 0)
		free(b->stack[--b->depth].items);
	ynode *root = ok ? b->root : NULL;
	if (ok && (!root || ynode_is_null(root))) {
		diag_error(d, file_pos(path), "the file is empty");
		root = NULL;
	}
	free(b);
	free(text);
	return root;
}

/* ---- node queries ---------------------------------------------------------- */

diag_pos ynode_pos(const ynode *n)
{
	diag_pos p = {n->file, n->line, n->column};
	return p;
}

bool ynode_is_null(const ynode *n)
{
	if (n->kind == YNODE_SCALAR && n->tag == YNODE_TAG_NULL)
		return true;
	return n->kind == YNODE_SCALAR && n->plain && n->tag == YNODE_TAG_NONE &&
	       (n->length == 0 || strcmp(n->text, "~") == 0 ||
		strcmp(n->text, "null") == 0 || strcmp(n->text, "Null") == 0 ||
		strcmp(n->text, "NULL") == 0);
}

const char *ynode_kind_name(const ynode *n)
{
	if (n->kind == YNODE_MAPPING)
		return "a mapping";
	if (n->kind == YNODE_SEQUENCE)
		return "a list";
	return ynode_is_null(n) ? "nothing" : "a scalar";
}

const ynode *ymap_key_node(const ynode *map, size_t i)
{
	return map->items[2 * i];
}

const char *ymap_key(const ynode *map, size_t i)
{
	return map->items[2 * i]->text;
}

const ynode *ymap_value(const ynode *map, size_t i)
{
	return map->items[2 * i + 1];
}

const ynode *ymap_get(const ynode *map, const char *key)
{
	for (size_t i = 0; i < map->count; i++) {
		const ynode *k = ymap_key_node(map, i);
		if (k->kind == YNODE_SCALAR && strcmp(k->text, key) == 0)
			return ymap_value(map, i);
	}
	return NULL;
}
