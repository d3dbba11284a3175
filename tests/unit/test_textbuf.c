/*
 * textbuf's appenders: the text they make, numbers byte for byte as numfmt
 * writes them, and a failure that is remembered, sticky until textbuf_clear
 * and leaves the text as it was. The failures come from the allocator's
 * test hook (arena_fail_after).
 */
#include <limits.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "../../generator/base/arena.h"
#include "../../generator/base/numfmt.h"
#include "../../generator/base/textbuf.h"

/* The text so far, as a terminated string of the test's (it stays < 4096). */
static const char *text_of(const textbuf *b)
{
	static char copy[4096];
	assert_true(b->length < sizeof(copy));
	memcpy(copy, b->data, b->length);
	copy[b->length] = '\0';
	return copy;
}

static void pieces_append_in_turn(void **state)
{
	(void)state;
	textbuf b = {0};
	textbuf_add(&b, "a");
	textbuf_add_bytes(&b, "bcd", 2);
	textbuf_add_char(&b, '-');
	textbuf_add_long(&b, -42);
	textbuf_add_char(&b, ' ');
	textbuf_add_number(&b, 0.5);
	assert_true(textbuf_ok(&b));
	assert_string_equal(text_of(&b), "abc--42 0.5");
	textbuf_free(&b);
	assert_null(b.data);
	assert_int_equal(b.length, 0);
}

static void numbers_are_numfmt_bytes(void **state)
{
	(void)state;
	const double values[] = {
		0,	 -0.0,	  1,	  -1,	     0.1,
		1.0 / 3, -2.5e-7, 5e-7,	  0.0000005, 123456.0000005,
		1e9,	 -1e15,	  0x1p60, 1e300,     -1.7976931348623157e308,
		4.9e-324};
	for (size_t i = 0; i < sizeof(values) / sizeof(*values); i++) {
		char expected[NUMFMT_MAX];
		size_t n = numfmt(expected, values[i]);
		textbuf b = {0};
		textbuf_add_number(&b, values[i]);
		assert_true(textbuf_ok(&b));
		assert_int_equal(b.length, n);
		assert_memory_equal(b.data, expected, n);
		textbuf_free(&b);
	}
}

static void longs_at_their_limits(void **state)
{
	(void)state;
	char expected[64];
	const long values[] = {0,    7,		  -7,	    10,	      99,	   100,
			       -100, 1234567890L, LONG_MAX, LONG_MIN, LONG_MIN + 1};
	for (size_t i = 0; i < sizeof(values) / sizeof(*values); i++) {
		textbuf b = {0};
		textbuf_add_long(&b, values[i]);
		snprintf(expected, sizeof(expected), "%ld", values[i]);
		assert_string_equal(text_of(&b), expected);
		textbuf_free(&b);
	}
}

static void vectors_and_lists_of_numbers(void **state)
{
	(void)state;
	textbuf b = {0};
	textbuf_add_vector(&b, vec3_make(1, -0.25, 1e-7));
	textbuf_add_char(&b, '|');
	const double m[] = {1, 0, 0.5, -2};
	textbuf_add_numbers(&b, m, 4, ", ");
	textbuf_add_char(&b, '|');
	textbuf_add_numbers(&b, m, 1, " ");
	textbuf_add_numbers(&b, m, 0, " ");
	assert_string_equal(text_of(&b), "<1, -0.25, 0>|1, 0, 0.5, -2|1");
	textbuf_free(&b);
}

static void add_all_appends_each_piece_by_its_type(void **state)
{
	(void)state;
	textbuf b = {0};
	const char *name = "arm";
	long frame = 12;
	textbuf_add_all(&b, "// bone ", name, " frame ", frame, " of ", 96, " at ", 0.125,
			" ", vec3_make(0, 1.5, -2), "\n");
	assert_string_equal(text_of(&b),
			    "// bone arm frame 12 of 96 at 0.125 <0, 1.5, -2>\n");
	textbuf_free(&b);
}

/* Fills b past its first 4096 bytes, with the next allocation failing. */
static void fail_while_growing(textbuf *b)
{
	char block[1000];
	memset(block, 'x', sizeof(block));
	arena_fail_after(1);
	for (int i = 0; i < 6; i++)
		textbuf_add_bytes(b, block, sizeof(block));
	arena_fail_after(0);
}

static void a_failure_is_remembered_and_sticks(void **state)
{
	(void)state;
	textbuf b = {0};
	fail_while_growing(&b);
	assert_false(textbuf_ok(&b));
	assert_null(b.data); /* the first allocation was the one that failed */
	assert_int_equal(b.length, 0);

	textbuf_add(&b, "kept"); /* memory is back, but the failure stays */
	textbuf_add_char(&b, 'c');
	textbuf_add_number(&b, 1);
	textbuf_add_long(&b, 1);
	textbuf_add_all(&b, "x", 1.5, vec3_make(1, 2, 3));
	assert_false(textbuf_ok(&b));
	assert_int_equal(b.length, 0);
	assert_false(textbuf_reserve(&b, 1));
	textbuf_free(&b);
}

static void a_failure_leaves_the_text_as_it_was(void **state)
{
	(void)state;
	textbuf b = {0};
	textbuf_add(&b, "head ");
	assert_true(textbuf_ok(&b));
	fail_while_growing(&b);
	assert_false(textbuf_ok(&b));
	assert_int_equal(b.length, 5 + 4 * 1000); /* the blocks that fitted */
	assert_memory_equal(b.data, "head xxx", 8);
	textbuf_free(&b);
}

static void clear_forgets_the_failure_and_the_text(void **state)
{
	(void)state;
	textbuf b = {0};
	textbuf_add(&b, "old");
	fail_while_growing(&b);
	assert_false(textbuf_ok(&b));
	textbuf_clear(&b);
	assert_true(textbuf_ok(&b));
	assert_int_equal(b.length, 0);
	textbuf_add_all(&b, "new ", 2L);
	assert_true(textbuf_ok(&b));
	assert_string_equal(text_of(&b), "new 2");
	textbuf_free(&b);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(pieces_append_in_turn),
		cmocka_unit_test(numbers_are_numfmt_bytes),
		cmocka_unit_test(longs_at_their_limits),
		cmocka_unit_test(vectors_and_lists_of_numbers),
		cmocka_unit_test(add_all_appends_each_piece_by_its_type),
		cmocka_unit_test(a_failure_is_remembered_and_sticks),
		cmocka_unit_test(a_failure_leaves_the_text_as_it_was),
		cmocka_unit_test(clear_forgets_the_failure_and_the_text),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
