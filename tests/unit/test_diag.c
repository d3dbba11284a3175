/*
 * diag: `did you mean` suggestions and the one-line diagnostic format.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "../../generator/base/diag.h"

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

static const char *const top_keys[] = {"choreography", "library",    "fps",	"frames",
				       "image",	       "background", "include", "camera",
				       "lights",       "characters"};

static const char *const biped[] = {
	"pelvis",     "spine",	   "neck",   "head",	   "l_eye",	"r_eye",
	"l_upperarm", "l_forearm", "l_hand", "r_upperarm", "r_forearm", "r_hand",
	"l_thigh",    "l_calf",	   "l_foot", "r_thigh",	   "r_calf",	"r_foot"};

/* diag_suggest's guess for `word` among `known` is `want` (NULL: none). */
static void expect_guess(const char *word, const char *const *known, size_t count,
			 const char *want)
{
	const char *s = diag_suggest(word, known, count);
	if (!want && s)
		fail_msg("'%s': guessed '%s', expected no guess", word, s);
	if (want && !s)
		fail_msg("'%s': no guess, expected '%s'", word, want);
	if (want)
		assert_string_equal(s, want);
}

#define guess(word, known, want) expect_guess((word), (known), COUNT(known), (want))

static void suggest_transposition(void **state)
{
	(void)state;
	guess("framse", top_keys, "frames");
	guess("lihgts", top_keys, "lights");
}

/* l_hand is one edit away, r_hand two: the closest one wins. */
static void suggest_closest_of_several(void **state)
{
	(void)state;
	guess("l_hnd", biped, "l_hand");
	guess("r_forarm", biped, "r_forearm");
	guess("pelviss", biped, "pelvis");
}

static void suggest_nothing_for_junk(void **state)
{
	(void)state;
	guess("xyzzy", top_keys, NULL);
	guess("q", top_keys, NULL);
	guess("xyzzy", biped, NULL);
	guess("q", biped, NULL);
	guess("", biped, NULL);
	expect_guess("framse", top_keys, 0, NULL);
}

/* Two names equally close: no guess. */
static void suggest_tie_is_null(void **state)
{
	(void)state;
	const char *const animals[] = {"bat", "hat", "rabbit"};
	guess("cat", animals, NULL);
	/* l_eye and r_eye are both one substitution from x_eye */
	guess("x_eye", biped, NULL);
	/* but the same name listed twice is not a tie */
	const char *const twice[] = {"frames", "frames"};
	guess("framse", twice, "frames");
}

/* Case does not count: a POV-Ray identifier written in lower case finds
 * its declaration, even a short one past the edit distance's reach. */
static void suggest_ignores_case(void **state)
{
	(void)state;
	const char *const shapes[] = {"Limb", "Ball", "Box", "Bell"};
	guess("ball", shapes, "Ball");
	guess("BOX", shapes, "Box");
	guess("lmb", shapes, "Limb");
	const char *const two[] = {"Ab", "aB"};
	guess("ab", two, NULL); /* two names in other cases */
	const char *const twice[] = {"Ab", "Ab"};
	guess("ab", twice, "Ab");
	const char *const names[] = {"stan", "Stan"};
	expect_guess("STAN", names + 1, 1, "Stan");
}

/* None up to 2 letters, 1 up to 4, 2 up to 8, 3 beyond. */
static void suggest_distance_grows_with_the_word(void **state)
{
	(void)state;
	const char *const short_names[] = {"ab", "roll", "swivel", "choreography"};
	guess("ac", short_names, NULL);
	guess("rol", short_names, "roll");
	guess("rxxl", short_names, NULL);
	/* two deletions from swivel, a 4-letter word allows 1 */
	guess("swvl", short_names, NULL);
	guess("swivle", short_names, "swivel");
	guess("swvel", short_names, "swivel");
	guess("sxxxel", short_names, NULL);
	/* 10 letters: 3 edits (delete e, ph -> f) */
	guess("chorografy", short_names, "choreography");
	guess("chrogrfy", short_names, NULL);
}

/* Everything diag_print writes, as one string (caller frees). */
static char *printed(const diag_list *d)
{
	FILE *f = tmpfile();
	assert_non_null(f);
	diag_print(d, f);
	long n = ftell(f);
	assert_true(n >= 0);
	rewind(f);
	char *text = test_malloc((size_t)n + 1);
	assert_int_equal(fread(text, 1, (size_t)n, f), (size_t)n);
	text[n] = '\0';
	fclose(f);
	return text;
}

/* What diag_print writes of d is `want`; d is freed. */
static void expect_printed(diag_list *d, const char *want)
{
	char *text = printed(d);
	assert_string_equal(text, want);
	test_free(text);
	diag_free(d);
}

static void error_with_position(void **state)
{
	(void)state;
	diag_list *d = diag_new();
	assert_non_null(d);
	assert_int_equal(diag_count(d), 0);
	diag_pos at = {"walk.yaml", 12, 5};
	diag_error(d, at, "unknown bone role '%s' in action '%s'; did you mean '%s'?",
		   "l_hnd", "wave", "l_hand");
	assert_int_equal(diag_count(d), 1);
	expect_printed(d, "walk.yaml:12:5: error: unknown bone role 'l_hnd' "
			  "in action 'wave'; did you mean 'l_hand'?\n");
}

static void line_zero_is_the_whole_file(void **state)
{
	(void)state;
	diag_list *d = diag_new();
	diag_pos at = {"library/figures/bobby.yaml", 0, 0};
	diag_error(d, at, "cannot read '%s'", "bobby.yaml");
	expect_printed(d,
		       "library/figures/bobby.yaml: error: cannot read 'bobby.yaml'\n");
}

static void control_characters_print_as_question_marks(void **state)
{
	(void)state;
	diag_list *d = diag_new();
	diag_pos at = {"x.yaml", 3, 1};
	diag_error(d, at, "bad name '%s'",
		   "a\tb\nc\rd\x1b[31m\x7f"
		   "e");
	diag_error(d, at, "kept: caf\xc3\xa9 ~");
	expect_printed(d, "x.yaml:3:1: error: bad name 'a?b?c?d?[31m?e'\n"
			  "x.yaml:3:1: error: kept: caf\xc3\xa9 ~\n");
}

/* C1 controls (U+0080..U+009F: U+009B is a CSI to some terminals) and bytes
 * that are not UTF-8 are replaced too; U+00A0 and other characters stay. */
static void c1_controls_and_broken_utf8_print_as_question_marks(void **state)
{
	(void)state;
	diag_list *d = diag_new();
	diag_pos at = {"x\xc2\x9b"
		       "1m.yaml",
		       3, 1};
	diag_error(d, at, "name '%s'",
		   "a\xc2\x80"
		   "b\xc2\x9f"
		   "c\xc2\xa0"
		   "d");
	diag_error(d, at,
		   "raw \x9b"
		   "2J, cut \xe2\x82, over \xc0\xaf, "
		   "euro \xe2\x82\xac, emoji \xf0\x9f\x98\x80");
	expect_printed(d, "x?1m.yaml:3:1: error: name 'a?b?c\xc2\xa0"
			  "d'\n"
			  "x?1m.yaml:3:1: error: raw ?2J, cut ??, over ??, euro "
			  "\xe2\x82\xac, emoji \xf0\x9f\x98\x80\n");
}

static void errors_print_in_order_one_per_line(void **state)
{
	(void)state;
	diag_list *d = diag_new();
	char big[3001];
	memset(big, 'z', 3000);
	big[3000] = '\0';
	diag_pos a = {"a.yaml", 1, 2}, b = {"b.yaml", 30, 40}, c = {"c.yaml", 0, 9};
	diag_error(d, a, "first");
	diag_error(d, b, "second %d", 2);
	diag_error(d, c, "third");
	for (int i = 0; i < 20; i++) /* past any initial capacity */
		diag_error(d, a, "more %d", i);
	diag_error(d, b, "%s", big);
	assert_int_equal(diag_count(d), 24);
	char *text = printed(d);
	const char *head = "a.yaml:1:2: error: first\n"
			   "b.yaml:30:40: error: second 2\n"
			   "c.yaml: error: third\n"
			   "a.yaml:1:2: error: more 0\n";
	assert_memory_equal(text, head, strlen(head));
	assert_non_null(
		strstr(text, "a.yaml:1:2: error: more 19\nb.yaml:30:40: error: zzz"));
	size_t lines = 0;
	for (const char *p = text; *p; p++)
		lines += *p == '\n';
	assert_int_equal(lines, 24);
	size_t len = strlen(text);
	const char *tail = strrchr(text, ':');
	assert_int_equal(strlen(tail), 3000 + 3); /* ": " + the message + "\n" */
	assert_int_equal(text[len - 1], '\n');
	test_free(text);
	diag_free(d);
	diag_free(NULL);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(suggest_transposition),
		cmocka_unit_test(suggest_closest_of_several),
		cmocka_unit_test(suggest_nothing_for_junk),
		cmocka_unit_test(suggest_tie_is_null),
		cmocka_unit_test(suggest_ignores_case),
		cmocka_unit_test(suggest_distance_grows_with_the_word),
		cmocka_unit_test(error_with_position),
		cmocka_unit_test(line_zero_is_the_whole_file),
		cmocka_unit_test(control_characters_print_as_question_marks),
		cmocka_unit_test(c1_controls_and_broken_utf8_print_as_question_marks),
		cmocka_unit_test(errors_print_in_order_one_per_line),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
