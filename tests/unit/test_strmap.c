/*
 * strmap: every key finds its own value, among many and after the table has
 * grown; absent keys find nothing; a key's slot is made once.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "../../generator/base/strmap.h"

static void keys_find_their_values(void **state)
{
	(void)state;
	arena *a = arena_new();
	strmap *m = strmap_new(a);
	assert_non_null(m);
	enum { n = 50000 };
	static char keys[n][16];
	for (int i = 0; i < n; i++) {
		snprintf(keys[i], sizeof(keys[i]), "k%d", i);
		bool added;
		void **slot = strmap_slot(m, keys[i], &added);
		assert_non_null(slot);
		assert_true(added);
		*slot = &keys[i];
	}
	assert_int_equal(strmap_count(m), n);
	for (int i = 0; i < n; i++) {
		char copy[16]; /* found by its bytes, not its address */
		memcpy(copy, keys[i], sizeof(copy));
		assert_ptr_equal(strmap_get(m, copy), &keys[i]);
		bool added;
		void **slot = strmap_slot(m, copy, &added);
		assert_false(added);
		assert_ptr_equal(*slot, &keys[i]);
	}
	assert_int_equal(strmap_count(m), n);
	assert_null(strmap_get(m, "k50000"));
	assert_null(strmap_get(m, ""));
	assert_null(strmap_get(m, "k"));
	arena_free(a);
}

static void empty_key_and_prefixes_are_keys_of_their_own(void **state)
{
	(void)state;
	arena *a = arena_new();
	strmap *m = strmap_new(a);
	const char *keys[] = {"", "a", "ab", "abcdefgh", "abcdefghi", "abcdefg"};
	for (size_t i = 0; i < 6; i++) {
		bool added;
		void **slot = strmap_slot(m, keys[i], &added);
		assert_true(added);
		*slot = (void *)keys[i];
	}
	for (size_t i = 0; i < 6; i++)
		assert_ptr_equal(strmap_get(m, keys[i]), keys[i]);
	arena_free(a);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(keys_find_their_values),
		cmocka_unit_test(empty_key_and_prefixes_are_keys_of_their_own),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
