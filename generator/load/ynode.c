#include "ynode.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "../strmap.h"
#include "infile.h"

/* ---- reading the file ---------------------------------------------------- */

static diag_pos file_pos(const char *path)
{
	diag_pos p = {path, 0, 0};
	return p;
}

static unsigned char *read_file(const char *path, size_t *size, diag_list *d)
{
	infile in;
	const char *why;
	switch (infile_read(path, (size_t)YNODE_MAX_FILE, &in, &why)) {
	case INFILE_OK:
		*size = in.length;
		return (unsigned char *)in.text;
	case INFILE_NOT_REGULAR:
		diag_error(d, file_pos(path), "cannot read: %s, not a regular file",
			   why);
		return NULL;
	case INFILE_TOO_LARGE:
		diag_error(d, file_pos(path), "file is larger than 64 MiB");
		return NULL;
	case INFILE_ERROR:
		diag_error(d, file_pos(path), "cannot read: %s", why);
		return NULL;
	case INFILE_NO_MEMORY:
		break;
	}
	diag_out_of_memory(d);
	return NULL;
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
	open_node stack[YNODE_MAX_DEPTH + 1];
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
static bool remember_anchor(builder *b, const char *name, ynode *n,
			    size_t weight)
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
	if (parent->count >= per_entry * (size_t)YNODE_MAX_ITEMS) {
		diag_error(b->d, mark_pos(b, mark),
			   "more than %d entries in one list or mapping",
			   YNODE_MAX_ITEMS);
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
static bool read_tag(builder *b, ynode *n, const yaml_char_t *tag,
		     yaml_mark_t mark)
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
				   n->kind == YNODE_MAPPING  ? "a mapping"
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
	n->text = arena_strndup(b->arena, (const char *)ev->data.scalar.value,
				n->length);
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
	if (b->depth == YNODE_MAX_DEPTH) {
		diag_error(b->d, mark_pos(b, ev->start_mark),
			   "nesting deeper than %d levels", YNODE_MAX_DEPTH);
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
		diag_error(b->d, mark_pos(b, ev->start_mark),
			   "unknown alias '*%s'", name);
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
		return on_start(b, ev, YNODE_SEQUENCE,
				ev->data.sequence_start.anchor,
				ev->data.sequence_start.tag);
	case YAML_MAPPING_START_EVENT:
		return on_start(b, ev, YNODE_MAPPING,
				ev->data.mapping_start.anchor,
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

static void syntax_error(builder *b, const yaml_parser_t *p,
			 const unsigned char *text, size_t size)
{
	if (p->error == YAML_MEMORY_ERROR) {
		out_of_memory(b);
		return;
	}
	if (p->error == YAML_READER_ERROR) {
		size_t at = p->problem_offset < size ? p->problem_offset : size;
		/* a bad trailing byte is reported where its sequence starts */
		for (int back = 0; back < 3 && at > 0 && at < size &&
				   text[at] < 0xc0 && text[at - 1] >= 0x80;
		     back++)
			at--;
		if (at < size)
			diag_error(b->d, mark_pos(b, offset_mark(text, at)),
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

static bool parse_events(builder *b, yaml_parser_t *parser,
			 const unsigned char *text, size_t size)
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

static size_t count_known(const char *const *known)
{
	size_t n = 0;
	while (known[n])
		n++;
	return n;
}

static bool check_key(const ynode *map, size_t i, const char *what,
		      const char *const *known, diag_list *d)
{
	const ynode *k = ymap_key_node(map, i);
	if (k->kind != YNODE_SCALAR) {
		diag_error(d, ynode_pos(k), "a key in %s must be a plain name, not %s",
			   what, ynode_kind_name(k));
		return false;
	}
	size_t n = count_known(known);
	bool listed = false;
	for (size_t j = 0; j < n && !listed; j++)
		listed = strcmp(k->text, known[j]) == 0;
	if (!listed) {
		char hint[DIAG_HINT_MAX];
		diag_error(d, ynode_pos(k), "unknown key '%.64s' in %s%s", k->text,
			   what, diag_hint(hint, k->text, known, n));
		return false;
	}
	return ymap_key_is_new(map, i, what, d);
}

bool ymap_key_is_new(const ynode *map, size_t i, const char *what,
		     diag_list *d)
{
	const char *key = ymap_key(map, i);
	for (size_t j = 0; j < i; j++) {
		if (strcmp(ymap_key(map, j), key) == 0) {
			diag_error(d, ynode_pos(ymap_key_node(map, i)),
				   "duplicate key '%s' in %s", key, what);
			return false;
		}
	}
	return true;
}

bool ymap_check(const ynode *map, const char *what, const char *const *known,
		diag_list *d)
{
	if (map->kind != YNODE_MAPPING) {
		diag_error(d, ynode_pos(map), "expected a mapping for %s, found %s",
			   what, ynode_kind_name(map));
		return false;
	}
	for (size_t i = 0; i < map->count; i++)
		if (!check_key(map, i, what, known, d))
			return false;
	return true;
}

const ynode *ymap_require(const ynode *map, const char *key, const char *what,
			  diag_list *d)
{
	const ynode *v = ymap_get(map, key);
	if (!v)
		diag_error(d, ynode_pos(map), "missing key '%s' in %s", key, what);
	return v;
}

/* ---- typed reads ----------------------------------------------------------- */

static bool expect_scalar(const ynode *n, const char *what, const char *kind,
			  diag_list *d)
{
	if (n->kind == YNODE_SCALAR && !ynode_is_null(n))
		return true;
	diag_error(d, ynode_pos(n), "%s must be %s, not %s", what, kind,
		   ynode_kind_name(n));
	return false;
}

bool yread_sequence(const ynode *n, const char *what, diag_list *d)
{
	if (n->kind == YNODE_SEQUENCE)
		return true;
	diag_error(d, ynode_pos(n), "%s must be a list, not %s", what,
		   ynode_kind_name(n));
	return false;
}

/* YAML 1.1 decimal: [-+]? (digits [. digits?] | . digits) ([eE] [-+]? digits)? */
static bool decimal_syntax(const char *s)
{
	if (*s == '-' || *s == '+')
		s++;
	size_t whole = strspn(s, "0123456789");
	s += whole;
	size_t fraction = 0;
	if (*s == '.') {
		s++;
		fraction = strspn(s, "0123456789");
		s += fraction;
	}
	if (whole == 0 && fraction == 0)
		return false;
	if (*s == 'e' || *s == 'E') {
		s++;
		if (*s == '-' || *s == '+')
			s++;
		size_t exponent = strspn(s, "0123456789");
		if (exponent == 0)
			return false;
		s += exponent;
	}
	return *s == '\0';
}

static bool is_nonfinite_word(const char *s)
{
	if (*s == '-' || *s == '+')
		s++;
	const char *words[] = {".inf", ".Inf", ".INF", ".nan", ".NaN", ".NAN",
			       "inf", "nan", "NaN", "infinity", "Infinity"};
	for (size_t i = 0; i < sizeof(words) / sizeof(*words); i++)
		if (strcmp(s, words[i]) == 0)
			return true;
	return false;
}

static const char *tag_name(ynode_tag t)
{
	static const char *const names[] = {"", "!!str", "!!int", "!!float",
					    "!!bool", "!!null", "!!seq", "!!map"};
	return names[t];
}

/* A tagged scalar read as another type than its tag says is refused. */
static bool tag_allows(const ynode *n, const char *what, const char *kind,
		       ynode_tag a, ynode_tag b, diag_list *d)
{
	if (n->tag == YNODE_TAG_NONE || n->tag == a || n->tag == b)
		return true;
	diag_error(d, ynode_pos(n), "%s must be %s, not a value tagged '%s'", what,
		   kind, tag_name(n->tag));
	return false;
}

/* [-+]? digits */
static bool integer_text(const char *s)
{
	if (*s == '-' || *s == '+')
		s++;
	return *s && strspn(s, "0123456789") == strlen(s);
}

/* [-+]? 0 digit...: an integer with a leading zero, which YAML 1.1 reads as
 * octal (024 is 20) or not as a number at all (089). */
static bool leading_zero(const char *s)
{
	if (*s == '-' || *s == '+')
		s++;
	return s[0] == '0' && s[1] >= '0' && s[1] <= '9' && integer_text(s);
}

bool yread_number(const ynode *n, const char *what, double *out, diag_list *d)
{
	if (!expect_scalar(n, what, "a number", d) ||
	    !tag_allows(n, what, "a number", YNODE_TAG_INT, YNODE_TAG_FLOAT, d))
		return false;
	bool tagged = n->tag == YNODE_TAG_INT || n->tag == YNODE_TAG_FLOAT;
	if (n->tag == YNODE_TAG_INT && !integer_text(n->text)) {
		diag_error(d, ynode_pos(n), "%s is tagged '!!int' but '%.64s' is not an integer",
			   what, n->text);
		return false;
	}
	if ((n->plain || tagged) && is_nonfinite_word(n->text)) {
		diag_error(d, ynode_pos(n), "%s must be a finite number, not '%s'",
			   what, n->text);
		return false;
	}
	if (!n->plain && !tagged) {
		diag_error(d, ynode_pos(n),
			   "%s must be a number, not the quoted string '%.64s'", what,
			   n->text);
		return false;
	}
	if (!decimal_syntax(n->text)) {
		diag_error(d, ynode_pos(n), "%s must be a number, not '%.64s'", what,
			   n->text);
		return false;
	}
	if (leading_zero(n->text)) {
		const char *digits = n->text + (n->text[0] == '-' || n->text[0] == '+');
		size_t zeros = strspn(digits, "0");
		bool octal = strspn(digits, "01234567") == strlen(digits);
		diag_error(d, ynode_pos(n),
			   "%s '%.64s' has a leading zero, which YAML 1.1 %s; write %s%s",
			   what, n->text,
			   octal ? "reads as octal" : "does not read as a number",
			   n->text[0] == '-' ? "-" : "", digits[zeros] ? digits + zeros : "0");
		return false;
	}
	double v = strtod(n->text, NULL);
	if (!isfinite(v) || fabs(v) > YNODE_MAX_MAGNITUDE) {
		diag_error(d, ynode_pos(n),
			   "%s is out of range: '%.64s' (at most 1e9 in size)", what,
			   n->text);
		return false;
	}
	*out = v == 0 ? 0 : v; /* no -0 from the input */
	return true;
}

bool yread_number_in(const ynode *n, const char *what, double lo, double hi,
		     double *out, diag_list *d)
{
	double v;
	if (!yread_number(n, what, &v, d))
		return false;
	if (v < lo || v > hi) {
		char los[32], his[32];
		snprintf(los, sizeof(los), "%g", lo);
		snprintf(his, sizeof(his), "%g", hi);
		diag_error(d, ynode_pos(n), "%s must be between %s and %s, not %s",
			   what, los, his, n->text);
		return false;
	}
	*out = v;
	return true;
}

bool yread_positive(const ynode *n, const char *what, double *out,
		    diag_list *d)
{
	double v;
	if (!yread_number(n, what, &v, d))
		return false;
	if (v < 1e-6) {
		diag_error(d, ynode_pos(n), "%s must be positive, not %s", what,
			   n->text);
		return false;
	}
	*out = v;
	return true;
}

bool yread_count(const ynode *n, const char *what, long max, long *out,
		 diag_list *d)
{
	double v;
	if (!yread_number(n, what, &v, d))
		return false;
	if (v != floor(v)) {
		diag_error(d, ynode_pos(n), "%s must be a whole number, not %s",
			   what, n->text);
		return false;
	}
	if (v < 0) {
		diag_error(d, ynode_pos(n), "%s must not be negative, not %s", what,
			   n->text);
		return false;
	}
	if (v > (double)max) {
		diag_error(d, ynode_pos(n), "%s must be at most %ld, not %s", what,
			   max, n->text);
		return false;
	}
	*out = (long)v;
	return true;
}

bool yread_bool(const ynode *n, const char *what, bool *out, diag_list *d)
{
	static const char *const yes[] = {"true", "True", "TRUE", "yes", "Yes",
					  "YES", "on", "On", "ON"};
	static const char *const no[] = {"false", "False", "FALSE", "no", "No",
					 "NO", "off", "Off", "OFF"};
	if (!expect_scalar(n, what, "true or false", d) ||
	    !tag_allows(n, what, "true or false", YNODE_TAG_BOOL, YNODE_TAG_BOOL, d))
		return false;
	for (size_t i = 0; n->plain && i < sizeof(yes) / sizeof(*yes); i++) {
		if (strcmp(n->text, yes[i]) == 0 || strcmp(n->text, no[i]) == 0) {
			*out = strcmp(n->text, yes[i]) == 0;
			return true;
		}
	}
	diag_error(d, ynode_pos(n), "%s must be true or false, not '%.64s'", what,
		   n->text);
	return false;
}

bool yread_vec3(const ynode *n, const char *what, vec3 *out, diag_list *d)
{
	if (n->kind != YNODE_SEQUENCE || n->count != 3) {
		if (n->kind == YNODE_SEQUENCE)
			diag_error(d, ynode_pos(n),
				   "%s must be a list of 3 numbers, not %zu", what,
				   n->count);
		else
			diag_error(d, ynode_pos(n),
				   "%s must be a list of 3 numbers [x, y, z], not %s",
				   what, ynode_kind_name(n));
		return false;
	}
	double v[3];
	for (int i = 0; i < 3; i++)
		if (!yread_number(n->items[i], what, &v[i], d))
			return false;
	*out = vec3_make(v[0], v[1], v[2]);
	return true;
}

/* Each component of a vec3 read from n in [lo, hi]; `positive` words the
 * message as yread_positive does. */
static bool vec3_components_in(const ynode *n, const char *what, double lo,
			       double hi, bool positive, vec3 v, diag_list *d)
{
	double c[3] = {v.x, v.y, v.z};
	for (int i = 0; i < 3; i++) {
		if (c[i] >= lo && c[i] <= hi)
			continue;
		if (positive)
			diag_error(d, ynode_pos(n->items[i]),
				   "%s must be positive, not %s", what,
				   n->items[i]->text);
		else
			diag_error(d, ynode_pos(n->items[i]),
				   "%s components must be between %g and %g, not %s",
				   what, lo, hi, n->items[i]->text);
		return false;
	}
	return true;
}

bool yread_vec3_in(const ynode *n, const char *what, double lo, double hi,
		   vec3 *out, diag_list *d)
{
	return yread_vec3(n, what, out, d) &&
	       vec3_components_in(n, what, lo, hi, false, *out, d);
}

bool yread_vec3_positive(const ynode *n, const char *what, vec3 *out,
			 diag_list *d)
{
	return yread_vec3(n, what, out, d) &&
	       vec3_components_in(n, what, 1e-6, HUGE_VAL, true, *out, d);
}

bool yread_string(const ynode *n, const char *what, const char **out,
		  diag_list *d)
{
	if (!expect_scalar(n, what, "a string", d) ||
	    !tag_allows(n, what, "a string", YNODE_TAG_STR, YNODE_TAG_STR, d))
		return false;
	*out = n->text;
	return true;
}

static bool name_char(char c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
	       (c >= '0' && c <= '9') || c == '_';
}

bool is_name(const char *s)
{
	if (!((s[0] >= 'a' && s[0] <= 'z') || (s[0] >= 'A' && s[0] <= 'Z') ||
	      s[0] == '_'))
		return false;
	size_t i = 1;
	for (; s[i]; i++)
		if (i > 62 || !(name_char(s[i]) || s[i] == '-'))
			return false;
	return true;
}

bool is_ident(const char *s)
{
	if (!(s[0] >= 'A' && s[0] <= 'Z'))
		return false;
	for (size_t i = 1; s[i]; i++)
		if (i > 39 || !name_char(s[i]))
			return false;
	return true;
}

bool is_file_name(const char *s)
{
	if (!*s)
		return false;
	for (; *s; s++)
		if (!name_char(*s) && *s != '-' && *s != '.')
			return false;
	return true;
}

static bool read_checked(const ynode *n, const char *what, const char **out,
			 bool (*valid)(const char *), const char *rule,
			 diag_list *d)
{
	if (!yread_string(n, what, out, d))
		return false;
	if (strlen(*out) != n->length || !valid(*out)) {
		char shown[44];
		size_t len = n->length > 40 ? 40 : n->length;
		for (size_t i = 0; i < len; i++) /* a NUL must not cut it short */
			shown[i] = n->text[i] ? n->text[i] : '?';
		strcpy(shown + len, n->length > 40 ? "..." : "");
		diag_error(d, ynode_pos(n), "%s '%s' is not a %s", what, shown, rule);
		return false;
	}
	return true;
}

bool yread_name(const ynode *n, const char *what, const char **out,
		diag_list *d)
{
	return read_checked(n, what, out, is_name,
			    "name ([A-Za-z_][A-Za-z0-9_-], at most 63)", d);
}

bool yread_ident(const ynode *n, const char *what, const char **out,
		 diag_list *d)
{
	return read_checked(n, what, out, is_ident,
			    "POV-Ray identifier ([A-Z][A-Za-z0-9_], at most 40)", d);
}
