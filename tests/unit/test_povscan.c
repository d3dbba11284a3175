/*
 * base/povscan.h: the directives POV-Ray's tokenizer sees, outside comments
 * (line, block, nested block) and strings (with escaped quotes), in the text
 * both include readers scan.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "../../generator/base/povscan.h"

/* The offsets of every directive of `text`, -1 after the last. */
static void expect_directives(const char *text, const long *want)
{
	const char *end = text + strlen(text);
	const char *p = povscan_directive(text, end);
	for (; *want >= 0; want++) {
		assert_true(p < end);
		assert_int_equal(p - text, *want);
		p = povscan_directive(p + 1, end);
	}
	assert_true(p == end);
}

static void plain_directives_are_found(void **state)
{
	(void)state;
	expect_directives("#declare A = 1;\n#include \"b.inc\"\n",
			  (const long[]){0, 16, -1});
}

static void comments_hide_directives(void **state)
{
	(void)state;
	expect_directives("// #declare A\n#x", (const long[]){14, -1});
	expect_directives("/* #a /* #b */ #c */ #d", (const long[]){21, -1});
	expect_directives("a / b #c", (const long[]){6, -1});
}

static void strings_hide_directives(void **state)
{
	(void)state;
	expect_directives("\"#a \\\" #b\" #c", (const long[]){11, -1});
	expect_directives("#include \"#x.inc\"", (const long[]){0, -1});
}

static void unclosed_runs_to_the_end(void **state)
{
	(void)state;
	expect_directives("#a /* #b", (const long[]){0, -1});
	expect_directives("\"#b", (const long[]){-1});
	expect_directives("", (const long[]){-1});
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(plain_directives_are_found),
		cmocka_unit_test(comments_hide_directives),
		cmocka_unit_test(strings_hide_directives),
		cmocka_unit_test(unclosed_runs_to_the_end),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
