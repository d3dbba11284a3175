#include "yread.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../base/names.h"

/* ---- mappings -------------------------------------------------------------- */

static size_t count_known(const char *const *known)
{
	size_t n = 0;
	while (known[n])
		n++;
	return n;
}

enum { KEYS_TEXT_MAX = 1024 };

/* "; the keys here are 'a', 'b' and 'c'": what an unknown key with no close
 * match is told instead (cut short with "..." past KEYS_TEXT_MAX). */
static void allowed_keys(char *out, const char *const *known, size_t n)
{
	size_t at = (size_t)snprintf(out, KEYS_TEXT_MAX, "; the %s here %s ",
				     n == 1 ? "key" : "keys", n == 1 ? "is" : "are");
	for (size_t i = 0; i < n; i++) {
		const char *join = i == 0 ? "" : i + 1 == n ? " and " : ", ";
		size_t need = strlen(join) + strlen(known[i]) + 2;
		if (at + need + 4 >= KEYS_TEXT_MAX) {
			snprintf(out + at, KEYS_TEXT_MAX - at, "...");
			return;
		}
		at += (size_t)snprintf(out + at, KEYS_TEXT_MAX - at, "%s'%s'", join,
				       known[i]);
	}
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
		char hint[DIAG_HINT_MAX], keys[KEYS_TEXT_MAX];
		if (!diag_hint(hint, k->text, known, n)[0])
			allowed_keys(keys, known, n);
		diag_error(d, ynode_pos(k), "unknown key '%.64s' in %s%s", k->text, what,
			   hint[0] ? hint : keys);
		return false;
	}
	return ymap_key_is_new(map, i, what, d);
}

bool ymap_key_is_new(const ynode *map, size_t i, const char *what, diag_list *d)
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
		diag_error(d, ynode_pos(map), "expected a mapping for %s, found %s", what,
			   ynode_kind_name(map));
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

bool yread_some(const ynode *n, const char *what, const char *why_empty, diag_list *d)
{
	if (!yread_sequence(n, what, d))
		return false;
	if (n->count == 0) {
		diag_error(d, ynode_pos(n), "%s", why_empty);
		return false;
	}
	return true;
}

bool yread_one_or_pair(const ynode *n, const char *what, const char *pair,
		       const char *not_prefix, const ynode *both[2], diag_list *d)
{
	if (n->kind != YNODE_SEQUENCE) {
		both[0] = both[1] = n;
		return true;
	}
	if (n->count != 2) {
		diag_error(d, ynode_pos(n), "%s must be a number or %s, not %s%zu", what,
			   pair, not_prefix, n->count);
		return false;
	}
	both[0] = n->items[0];
	both[1] = n->items[1];
	return true;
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
	const char *words[] = {".inf", ".Inf", ".INF", ".nan",	   ".NaN",    ".NAN",
			       "inf",  "nan",  "NaN",  "infinity", "Infinity"};
	for (size_t i = 0; i < sizeof(words) / sizeof(*words); i++)
		if (strcmp(s, words[i]) == 0)
			return true;
	return false;
}

static const char *tag_name(ynode_tag t)
{
	static const char *const names[] = {"",	      "!!str",	"!!int", "!!float",
					    "!!bool", "!!null", "!!seq", "!!map"};
	return names[t];
}

/* A tagged scalar read as another type than its tag says is refused. */
static bool tag_allows(const ynode *n, const char *what, const char *kind, ynode_tag a,
		       ynode_tag b, diag_list *d)
{
	if (n->tag == YNODE_TAG_NONE || n->tag == a || n->tag == b)
		return true;
	diag_error(d, ynode_pos(n), "%s must be %s, not a value tagged '%s'", what, kind,
		   tag_name(n->tag));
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
		diag_error(d, ynode_pos(n),
			   "%s is tagged '!!int' but '%.64s' is not an integer", what,
			   n->text);
		return false;
	}
	if ((n->plain || tagged) && is_nonfinite_word(n->text)) {
		diag_error(d, ynode_pos(n), "%s must be a finite number, not '%s'", what,
			   n->text);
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
			   n->text[0] == '-' ? "-" : "",
			   digits[zeros] ? digits + zeros : "0");
		return false;
	}
	double v = strtod(n->text, NULL);
	if (!isfinite(v) || fabs(v) > MAX_MAGNITUDE) {
		diag_error(d, ynode_pos(n),
			   "%s is out of range: '%.64s' (at most " LIMIT_TEXT(
				   MAX_MAGNITUDE) " in size)",
			   what, n->text);
		return false;
	}
	*out = v == 0 ? 0 : v; /* no -0 from the input */
	return true;
}

/* A range's bound as a user writes it: %g without the exponent's sign and
 * padding (1e7, -1e9, 1e-6; printf's 1e+07, -1e+09, 1e-06). */
static void bound_text(double v, char out[32])
{
	char g[32];
	snprintf(g, sizeof(g), "%g", v);
	char *e = strchr(g, 'e');
	if (!e) {
		memcpy(out, g, sizeof(g));
		return;
	}
	const char *digits = e + 1;
	bool minus = *digits == '-';
	if (*digits == '+' || minus)
		digits++;
	while (*digits == '0' && digits[1])
		digits++;
	snprintf(out, 32, "%.*se%s%s", (int)(e - g), g, minus ? "-" : "", digits);
}

/* "WHAT [PART ]must be between LO and HI, not TEXT" at n. */
static void range_error(const ynode *n, const char *part, const char *what, double lo,
			double hi, diag_list *d)
{
	char los[32], his[32];
	bound_text(lo, los);
	bound_text(hi, his);
	diag_error(d, ynode_pos(n), "%s%s%s must be between %s and %s, not %s", what,
		   part ? " " : "", part ? part : "", los, his, n->text);
}

bool yread_number_in(const ynode *n, const char *what, double lo, double hi, double *out,
		     diag_list *d)
{
	double v;
	if (!yread_number(n, what, &v, d))
		return false;
	if (v < lo || v > hi) {
		range_error(n, NULL, what, lo, hi, d);
		return false;
	}
	*out = v;
	return true;
}

/* A positive number too small for the scene text's 6 decimals (choreo(5)
 * "Rules for every file") is refused as such, not as "not positive". */
static void not_positive(const ynode *n, const char *what, double v, diag_list *d)
{
	if (v > 0)
		diag_error(d, ynode_pos(n),
			   "%s must be at least 0.000001 (the scene text's 6 decimals), "
			   "not %s",
			   what, n->text);
	else
		diag_error(d, ynode_pos(n), "%s must be positive, not %s", what, n->text);
}

bool yread_positive(const ynode *n, const char *what, double *out, diag_list *d)
{
	double v;
	if (!yread_number(n, what, &v, d))
		return false;
	if (v < 1e-6) {
		not_positive(n, what, v, d);
		return false;
	}
	*out = v;
	return true;
}

bool yread_count(const ynode *n, const char *what, long max, long *out, diag_list *d)
{
	double v;
	if (!yread_number(n, what, &v, d))
		return false;
	if (v != floor(v)) {
		diag_error(d, ynode_pos(n), "%s must be a whole number, not %s", what,
			   n->text);
		return false;
	}
	if (v < 0) {
		diag_error(d, ynode_pos(n), "%s must not be negative, not %s", what,
			   n->text);
		return false;
	}
	if (v > (double)max) {
		diag_error(d, ynode_pos(n), "%s must be at most %ld, not %s", what, max,
			   n->text);
		return false;
	}
	*out = (long)v;
	return true;
}

bool yread_bool(const ynode *n, const char *what, bool *out, diag_list *d)
{
	static const char *const yes[] = {"true", "True", "TRUE", "yes", "Yes",
					  "YES",  "on",	  "On",	  "ON"};
	static const char *const no[] = {"false", "False", "FALSE", "no", "No",
					 "NO",	  "off",   "Off",   "OFF"};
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
static bool vec3_components_in(const ynode *n, const char *what, double lo, double hi,
			       bool positive, vec3 v, diag_list *d)
{
	double c[3] = {v.x, v.y, v.z};
	for (int i = 0; i < 3; i++) {
		if (c[i] >= lo && c[i] <= hi)
			continue;
		if (positive && c[i] < lo)
			not_positive(n->items[i], what, c[i], d);
		else
			range_error(n->items[i], "components", what, lo, hi, d);
		return false;
	}
	return true;
}

bool yread_vec3_in(const ynode *n, const char *what, double lo, double hi, vec3 *out,
		   diag_list *d)
{
	return yread_vec3(n, what, out, d) &&
	       vec3_components_in(n, what, lo, hi, false, *out, d);
}

bool yread_vec3_positive(const ynode *n, const char *what, vec3 *out, diag_list *d)
{
	return yread_vec3(n, what, out, d) &&
	       vec3_components_in(n, what, 1e-6, HUGE_VAL, true, *out, d);
}

bool yread_string(const ynode *n, const char *what, const char **out, diag_list *d)
{
	if (!expect_scalar(n, what, "a string", d) ||
	    !tag_allows(n, what, "a string", YNODE_TAG_STR, YNODE_TAG_STR, d))
		return false;
	*out = n->text;
	return true;
}

bool yread_either(const ynode *n, const char *what, const char *first, const char *second,
		  bool *is_second, diag_list *d)
{
	const char *text;
	if (!yread_string(n, what, &text, d))
		return false;
	bool whole = strlen(text) == n->length; /* no NUL inside */
	*is_second = whole && strcmp(text, second) == 0;
	if (*is_second || (whole && strcmp(text, first) == 0))
		return true;
	diag_error(d, ynode_pos(n), "%s must be '%s' or '%s', not '%.64s'", what, first,
		   second, text);
	return false;
}

static bool read_checked(const ynode *n, const char *what, const char **out,
			 bool (*valid)(const char *), const char *rule, diag_list *d)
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

bool yread_name(const ynode *n, const char *what, const char **out, diag_list *d)
{
	return read_checked(n, what, out, is_name, "name (" NAME_RULE ")", d);
}

bool yread_ident(const ynode *n, const char *what, const char **out, diag_list *d)
{
	return read_checked(n, what, out, is_ident,
			    "POV-Ray identifier ([A-Z][A-Za-z0-9_], at most 40)", d);
}
