/* BVH files (choreo(1) "CHOREO IMPORT"): a tokenizer that knows lines and columns, a
 * recursive reader of the hierarchy, and the motion's rows. */
#include "bvh.h"

#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "../base/arena.h"
#include "../base/infile.h"

typedef struct {
	const char *text;
	size_t length; /* 0: no token (end of file, or of the line) */
	int line, column;
} token;

typedef struct {
	const char *path;
	const char *s, *end;
	int line, column;
	diag_list *d;
	bvh *take;
	size_t node_cap;
	size_t joints;
	double length_scale;
	bool *column_is_angle; /* per column of a row, while the rows are read */
} reader;

/* ---- messages ------------------------------------------------------------ */

static bool fail_at(reader *r, int line, int column, const char *fmt, ...)
	__attribute__((format(printf, 4, 5)));

static bool fail_at(reader *r, int line, int column, const char *fmt, ...)
{
	char message[512];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(message, sizeof(message), fmt, ap);
	va_end(ap);
	diag_pos at = {r->path, line, column};
	diag_error(r->d, at, "%s", message);
	return false;
}

static bool out_of_memory(reader *r)
{
	diag_out_of_memory(r->d);
	return false;
}

/* A token as a message shows it: at most 40 characters. */
#define TOKEN_FMT "%.*s%s"
#define TOKEN_ARG(t) \
	(int)((t).length > 40 ? 40 : (t).length), (t).text, ((t).length > 40 ? "..." : "")

static bool fail_token(reader *r, token t, const char *what)
{
	if (t.length == 0)
		return fail_at(r, t.line, t.column, "unexpected end of %s: %s",
			       r->s >= r->end ? "file" : "line", what);
	return fail_at(r, t.line, t.column, "%s, not '" TOKEN_FMT "'", what,
		       TOKEN_ARG(t));
}

/* ---- the tokenizer ---------------------------------------------------------- */

static bool at_line_end(const reader *r)
{
	return r->s < r->end && (*r->s == '\n' || *r->s == '\r');
}

/* Past one line end: LF, CRLF or a lone CR. */
static void take_line_end(reader *r)
{
	if (*r->s == '\r' && r->s + 1 < r->end && r->s[1] == '\n')
		r->s++;
	r->s++;
	r->line++;
	r->column = 1;
}

static bool is_blank(char c)
{
	return c == ' ' || c == '\t' || c == '\f' || c == '\v';
}

static void skip_blanks(reader *r, bool lines_too)
{
	while (r->s < r->end) {
		if (is_blank(*r->s)) {
			r->s++;
			r->column++;
		} else if (lines_too && at_line_end(r)) {
			take_line_end(r);
		} else {
			return;
		}
	}
}

/* The next word, or `{`, or `}`; with lines_too false, not past the line. */
static token next_token(reader *r, bool lines_too)
{
	skip_blanks(r, lines_too);
	token t = {r->s, 0, r->line, r->column};
	if (r->s >= r->end || at_line_end(r))
		return t;
	if (*r->s == '{' || *r->s == '}') {
		t.length = 1;
	} else {
		while (r->s + t.length < r->end) {
			char c = r->s[t.length];
			if (is_blank(c) || c == '\n' || c == '\r' || c == '{' || c == '}')
				break;
			t.length++;
		}
	}
	r->s += t.length;
	r->column += (int)t.length;
	return t;
}

static bool is_word(token t, const char *word)
{
	return t.length == strlen(word) && strncasecmp(t.text, word, t.length) == 0;
}

static bool is_char(token t, char c)
{
	return t.length == 1 && t.text[0] == c;
}

/* ---- numbers ---------------------------------------------------------------- */

/* [-+]? (digits [. digits?] | . digits) ([eE] [-+]? digits)? */
static bool number_syntax(const char *s, size_t n)
{
	size_t i = 0;
	if (i < n && (s[i] == '-' || s[i] == '+'))
		i++;
	size_t digits = 0;
	while (i < n && s[i] >= '0' && s[i] <= '9')
		i++, digits++;
	if (i < n && s[i] == '.') {
		i++;
		while (i < n && s[i] >= '0' && s[i] <= '9')
			i++, digits++;
	}
	if (digits == 0)
		return false;
	if (i < n && (s[i] == 'e' || s[i] == 'E')) {
		i++;
		if (i < n && (s[i] == '-' || s[i] == '+'))
			i++;
		size_t exponent = 0;
		while (i < n && s[i] >= '0' && s[i] <= '9')
			i++, exponent++;
		if (exponent == 0)
			return false;
	}
	return i == n;
}

static bool looks_nonfinite(token t)
{
	const char *s = t.text;
	size_t n = t.length;
	if (n && (*s == '-' || *s == '+'))
		s++, n--;
	if (n && *s == '.')
		s++, n--;
	return (n == 3 &&
		(strncasecmp(s, "nan", 3) == 0 || strncasecmp(s, "inf", 3) == 0)) ||
	       (n == 8 && strncasecmp(s, "infinity", 8) == 0);
}

/* The token as a finite number; `what` says what it is for. */
static bool token_number(reader *r, token t, const char *what, double *out)
{
	char buf[400];
	if (t.length == 0) {
		char expected[160];
		snprintf(expected, sizeof(expected), "expected a number (%s)", what);
		return fail_token(r, t, expected);
	}
	if (!number_syntax(t.text, t.length) && !looks_nonfinite(t))
		return fail_at(r, t.line, t.column,
			       "'" TOKEN_FMT "' is not a number (%s)", TOKEN_ARG(t),
			       what);
	if (t.length >= sizeof(buf))
		return fail_at(r, t.line, t.column,
			       "'" TOKEN_FMT "' is too long for a "
			       "number (%s)",
			       TOKEN_ARG(t), what);
	memcpy(buf, t.text, t.length);
	buf[t.length] = '\0';
	double v = looks_nonfinite(t) ? (double)NAN : strtod(buf, NULL);
	if (!isfinite(v))
		return fail_at(r, t.line, t.column,
			       "'" TOKEN_FMT "' is not a finite number (%s)",
			       TOKEN_ARG(t), what);
	*out = v == 0 ? 0 : v; /* no -0 from the input */
	return true;
}

/* A number that becomes a length (scaled) or an angle, within the bound. */
static bool token_value(reader *r, token t, const char *what, bool angle, double *out)
{
	if (!token_number(r, t, what, out))
		return false;
	double size = fabs(*out) * (angle ? 1 : r->length_scale);
	if (size > BVH_MAX_MAGNITUDE)
		return fail_at(r, t.line, t.column,
			       "'" TOKEN_FMT
			       "' is out of range (%s): at most 5e8 in size%s",
			       TOKEN_ARG(t), what, angle ? "" : " once scaled");
	return true;
}

/* ---- the hierarchy ---------------------------------------------------------- */

static const char *const known_words[] = {"HIERARCHY", "ROOT",	 "JOINT",
					  "End",       "Site",	 "OFFSET",
					  "CHANNELS",  "MOTION", "Frames:"};

static bool unknown_word(reader *r, token t, const char *where)
{
	char word[64], hint[DIAG_HINT_MAX];
	snprintf(word, sizeof(word), "%.*s", (int)(t.length < 63 ? t.length : 63),
		 t.text);
	diag_hint(hint, word, known_words, sizeof(known_words) / sizeof(*known_words));
	return fail_at(r, t.line, t.column, "unknown word '" TOKEN_FMT "' %s%s",
		       TOKEN_ARG(t), where, hint);
}

static bvh_node *add_node(reader *r)
{
	bvh *b = r->take;
	if (b->node_count == r->node_cap) {
		size_t cap = r->node_cap ? 2 * r->node_cap : 32;
		bvh_node *grown = xrealloc(b->nodes, cap * sizeof(*grown));
		if (!grown)
			return NULL;
		b->nodes = grown;
		r->node_cap = cap;
	}
	bvh_node *n = &b->nodes[b->node_count++];
	memset(n, 0, sizeof(*n));
	return n;
}

static bool read_offset(reader *r, size_t node)
{
	static const char *const what[] = {"OFFSET's x", "OFFSET's y", "OFFSET's z"};
	for (int i = 0; i < 3; i++) {
		double v;
		if (!token_value(r, next_token(r, false), what[i], false, &v))
			return false;
		r->take->nodes[node].offset[i] = v;
	}
	return true;
}

static bool channel_named(token t, bvh_channel *c)
{
	static const char *const names[] = {"Xposition", "Yposition", "Zposition",
					    "Xrotation", "Yrotation", "Zrotation"};
	for (int i = 0; i < 6; i++) {
		if (is_word(t, names[i])) {
			c->axis = i % 3;
			c->rotation = i / 3;
			return true;
		}
	}
	return false;
}

static bool read_channels(reader *r, size_t node)
{
	static const char *const channel_names[] = {"Xposition", "Yposition",
						    "Zposition", "Xrotation",
						    "Yrotation", "Zrotation"};
	bvh_node *n = &r->take->nodes[node];
	token count = next_token(r, false);
	if (!is_word(count, "3") && !is_word(count, "6"))
		return fail_token(r, count, "CHANNELS must be 3 or 6");
	n->channel_count = count.text[0] - '0';
	n->first_column = r->take->column_count;
	for (int i = 0; i < n->channel_count; i++) {
		token t = next_token(r, false);
		bvh_channel *c = &n->channels[i];
		if (t.length == 0)
			return fail_at(r, t.line, t.column,
				       "CHANNELS %d lists %d channels", n->channel_count,
				       i);
		if (!channel_named(t, c)) {
			char word_text[64], hint[DIAG_HINT_MAX];
			snprintf(word_text, sizeof(word_text), "%.*s",
				 (int)(t.length < 63 ? t.length : 63), t.text);
			return fail_at(r, t.line, t.column,
				       "unknown channel '" TOKEN_FMT "'%s", TOKEN_ARG(t),
				       diag_hint(hint, word_text, channel_names, 6));
		}
		for (int j = 0; j < i; j++)
			if (n->channels[j].axis == c->axis &&
			    n->channels[j].rotation == c->rotation)
				return fail_at(r, t.line, t.column,
					       "channel '" TOKEN_FMT "' is listed twice",
					       TOKEN_ARG(t));
	}
	r->take->column_count += (size_t)n->channel_count;
	return true;
}

static bool read_node(reader *r, int parent, token word);

/* A word a joint holds once (OFFSET, CHANNELS), t, and what follows it:
 * refused the second time. */
static bool read_once(reader *r, token t, bool *seen, size_t node, const char *label,
		      bool (*read)(reader *, size_t))
{
	if (*seen)
		return fail_at(r, t.line, t.column, "a second " TOKEN_FMT " in %s",
			       TOKEN_ARG(t), label);
	*seen = true;
	return read(r, node);
}

/* The words inside one joint's braces, up to and with its `}`. */
static bool read_body(reader *r, size_t node, const char *label)
{
	bool end_site = r->take->nodes[node].name == NULL;
	bool offset = false, channels = false;
	for (;;) {
		token t = next_token(r, true);
		if (t.length == 0)
			return fail_at(
				r, t.line, t.column,
				"unexpected end of file: %s is not closed with '}'",
				label);
		if (is_char(t, '}')) {
			if (!offset)
				return fail_at(r, t.line, t.column,
					       "missing OFFSET in %s", label);
			if (!channels && !end_site)
				return fail_at(r, t.line, t.column,
					       "missing CHANNELS in %s", label);
			return true;
		}
		if (is_word(t, "OFFSET")) {
			if (!read_once(r, t, &offset, node, label, read_offset))
				return false;
		} else if (is_word(t, "CHANNELS") && !end_site) {
			if (!read_once(r, t, &channels, node, label, read_channels))
				return false;
		} else if ((is_word(t, "JOINT") || is_word(t, "End")) && !end_site) {
			if (!read_node(r, (int)node, t))
				return false;
		} else if (is_word(t, "MOTION") || is_word(t, "ROOT")) {
			return fail_at(r, t.line, t.column,
				       "missing '}': %s is not closed before '" TOKEN_FMT
				       "'",
				       label, TOKEN_ARG(t));
		} else if (end_site && (is_word(t, "CHANNELS") || is_word(t, "JOINT") ||
					is_word(t, "End"))) {
			return fail_at(r, t.line, t.column,
				       "an End Site has only an OFFSET, not '" TOKEN_FMT
				       "'",
				       TOKEN_ARG(t));
		} else if (is_char(t, '{') || number_syntax(t.text, t.length)) {
			return fail_at(r, t.line, t.column,
				       "unexpected '" TOKEN_FMT "' in %s", TOKEN_ARG(t),
				       label);
		} else {
			char where[128];
			snprintf(where, sizeof(where), "in %s", label);
			return unknown_word(r, t, where);
		}
	}
}

/* A ROOT, JOINT or End Site from its first word on. */
static bool read_node(reader *r, int parent, token word)
{
	bool end_site = is_word(word, "End");
	token name = next_token(r, false);
	if (end_site && !is_word(name, "Site"))
		return fail_token(r, name, "expected 'Site' after 'End'");
	if (!end_site && (name.length == 0 || is_char(name, '{') || is_char(name, '}')))
		return fail_token(r, name, "expected a joint name");
	const char *nul = end_site ? NULL : memchr(name.text, '\0', name.length);
	if (nul)
		return fail_at(r, name.line, name.column + (int)(nul - name.text),
			       "a NUL byte in the joint name");
	int depth = parent < 0 ? 0 : r->take->nodes[parent].depth + 1;
	if (!end_site && depth >= MAX_CHAIN_DEPTH)
		return fail_at(r, word.line, word.column,
			       "joints are nested more than %d deep", MAX_CHAIN_DEPTH);
	if (!end_site && r->joints++ == MAX_FIGURE_BONES)
		return fail_at(r, word.line, word.column, "more than %d joints",
			       MAX_FIGURE_BONES);
	size_t index = r->take->node_count;
	bvh_node *n = add_node(r);
	char *copy = n && !end_site ? xmalloc(name.length + 1) : NULL;
	if (!n || (!end_site && !copy)) {
		free(copy);
		return out_of_memory(r);
	}
	if (copy) {
		memcpy(copy, name.text, name.length);
		copy[name.length] = '\0';
	}
	n->name = copy;
	n->parent = parent;
	n->depth = depth;
	n->line = word.line;
	n->column = word.column;
	char label[96];
	if (end_site)
		snprintf(label, sizeof(label), "the End Site of line %d", word.line);
	else
		snprintf(label, sizeof(label), "joint '" TOKEN_FMT "'", TOKEN_ARG(name));
	token open = next_token(r, true);
	if (!is_char(open, '{')) {
		char expected[128];
		snprintf(expected, sizeof(expected), "expected '{' after %s", label);
		return fail_token(r, open, expected);
	}
	return read_body(r, index, label);
}

/* ---- the motion --------------------------------------------------------------- */

/* `WORD:` as one token or two. */
static bool read_label(reader *r, const char *word, const char *shown)
{
	char with_colon[32];
	snprintf(with_colon, sizeof(with_colon), "%s:", word);
	token t = next_token(r, true);
	if (is_word(t, with_colon))
		return true;
	if (is_word(t, word)) {
		token colon = next_token(r, false);
		if (is_char(colon, ':'))
			return true;
		t = colon;
	}
	char expected[64];
	snprintf(expected, sizeof(expected), "expected '%s'", shown);
	return fail_token(r, t, expected);
}

/* `WORD:` (shown as `shown` when it is missing), then the number of `what`
 * into *v, its token into *t. */
static bool labelled_number(reader *r, const char *word, const char *shown,
			    const char *what, token *t, double *v)
{
	if (!read_label(r, word, shown))
		return false;
	*t = next_token(r, false);
	return token_number(r, *t, what, v);
}

static bool read_frame_count(reader *r)
{
	token t;
	double v;
	if (!labelled_number(r, "Frames", "Frames:", "Frames", &t, &v))
		return false;
	if (v != floor(v) || v < 1)
		return fail_at(
			r, t.line, t.column,
			"Frames must be a whole number of at least 1, not '" TOKEN_FMT
			"'",
			TOKEN_ARG(t));
	if (v > MAX_LIST_ITEMS)
		return fail_at(r, t.line, t.column,
			       "Frames must be at most %d, not '" TOKEN_FMT "'",
			       MAX_LIST_ITEMS, TOKEN_ARG(t));
	r->take->frame_count = (long)v;
	return true;
}

static bool read_frame_time(reader *r)
{
	token first = next_token(r, true);
	if (!is_word(first, "Frame"))
		return fail_token(r, first, "expected 'Frame Time:'");
	token t;
	double v;
	if (!labelled_number(r, "Time", "Frame Time:", "Frame Time", &t, &v))
		return false;
	if (v <= 0)
		return fail_at(r, t.line, t.column,
			       "Frame Time must be positive, not '" TOKEN_FMT "'",
			       TOKEN_ARG(t));
	r->take->frame_time = v;
	r->take->frame_time_line = t.line;
	r->take->frame_time_column = t.column;
	token after = next_token(r, false);
	if (after.length)
		return fail_at(r, after.line, after.column,
			       "unexpected '" TOKEN_FMT "' after the Frame Time",
			       TOKEN_ARG(after));
	return true;
}

/* One row from the line's first number `first` to the line's end. */
static bool read_row(reader *r, long row, token first, double *out)
{
	size_t columns = r->take->column_count;
	token t = first;
	for (size_t c = 0; c < columns; c++) {
		if (c > 0)
			t = next_token(r, false);
		if (t.length == 0)
			return fail_at(r, t.line, t.column,
				       "row %ld has %zu numbers, not %zu", row + 1, c,
				       columns);
		char what[64];
		snprintf(what, sizeof(what), "row %ld, number %zu", row + 1, c + 1);
		if (!token_value(r, t, what, r->column_is_angle[c], &out[c]))
			return false;
	}
	token extra = next_token(r, false);
	if (extra.length)
		return fail_at(r, extra.line, extra.column,
			       "row %ld has more than %zu numbers", row + 1, columns);
	return true;
}

static bool read_rows(reader *r)
{
	bvh *b = r->take;
	size_t cap = 0;
	r->column_is_angle = xmalloc(b->column_count * sizeof(bool));
	if (!r->column_is_angle)
		return out_of_memory(r);
	for (size_t i = 0; i < b->node_count; i++)
		for (int k = 0; k < b->nodes[i].channel_count; k++)
			r->column_is_angle[b->nodes[i].first_column + (size_t)k] =
				b->nodes[i].channels[k].rotation;
	for (long row = 0;; row++) {
		token first = next_token(r, true);
		if (first.length == 0) {
			if (row < b->frame_count)
				return fail_at(r, first.line, first.column,
					       "the file ends after %ld rows, fewer than "
					       "Frames (%ld)",
					       row, b->frame_count);
			return true;
		}
		if (row == b->frame_count && !number_syntax(first.text, first.length) &&
		    !looks_nonfinite(first))
			return fail_at(r, first.line, first.column,
				       "text after the last of the Frames (%ld) rows: "
				       "'" TOKEN_FMT "'",
				       b->frame_count, TOKEN_ARG(first));
		if (row == b->frame_count)
			return fail_at(r, first.line, first.column,
				       "more rows than Frames (%ld)", b->frame_count);
		size_t need = (size_t)(row + 1) * b->column_count;
		if (need > cap) {
			size_t grown_cap = cap ? 2 * cap : 64 * b->column_count;
			double *grown = xrealloc(b->motion, grown_cap * sizeof(*grown));
			if (!grown)
				return out_of_memory(r);
			b->motion = grown;
			cap = grown_cap;
		}
		if (!read_row(r, row, first, b->motion + (size_t)row * b->column_count))
			return false;
	}
}

/* ---- the file ------------------------------------------------------------------- */

static bool read_take(reader *r)
{
	token t = next_token(r, true);
	if (t.length == 0)
		return fail_at(r, t.line, t.column, "not a BVH file: it is empty");
	if (!is_word(t, "HIERARCHY"))
		return fail_at(r, t.line, t.column,
			       "not a BVH file: expected 'HIERARCHY', not '" TOKEN_FMT
			       "'",
			       TOKEN_ARG(t));
	t = next_token(r, true);
	if (!is_word(t, "ROOT"))
		return fail_token(r, t, "expected 'ROOT'");
	if (!read_node(r, -1, t))
		return false;
	t = next_token(r, true);
	if (is_word(t, "ROOT"))
		return fail_at(r, t.line, t.column,
			       "a second ROOT: choreo imports one skeleton per file");
	if (!is_word(t, "MOTION")) {
		if (t.length && !is_char(t, '}') && !is_char(t, '{') &&
		    !number_syntax(t.text, t.length) && !is_word(t, "JOINT") &&
		    !is_word(t, "End") && !is_word(t, "OFFSET") &&
		    !is_word(t, "CHANNELS"))
			return unknown_word(r, t, "after the hierarchy");
		return fail_token(r, t, "expected 'MOTION' after the ROOT's '}'");
	}
	return read_frame_count(r) && read_frame_time(r) && read_rows(r);
}

bvh *bvh_parse(const char *path, const char *text, size_t length, double length_scale,
	       diag_list *d)
{
	reader r = {path, text, text + length, 1, 1, d, NULL, 0, 0, length_scale, NULL};
	r.take = xmalloc(sizeof(bvh));
	if (!r.take) {
		diag_out_of_memory(d);
		return NULL;
	}
	memset(r.take, 0, sizeof(bvh));
	/* A UTF-8 byte order mark, as some editors write one, is passed over. */
	if (length >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0)
		r.s += 3;
	bool ok = read_take(&r);
	free(r.column_is_angle);
	if (!ok) {
		bvh_free(r.take);
		return NULL;
	}
	return r.take;
}

void bvh_free(bvh *b)
{
	if (!b)
		return;
	for (size_t i = 0; i < b->node_count; i++)
		free((char *)b->nodes[i].name);
	free(b->nodes);
	free(b->motion);
	free(b);
}

bvh *bvh_read(const char *path, double length_scale, diag_list *d)
{
	size_t n;
	char *text = infile_text(path, (size_t)MAX_FILE_SIZE, &n, d);
	if (!text)
		return NULL;
	bvh *b = bvh_parse(path, text, n, length_scale, d);
	free(text);
	return b;
}
