/*
 * filter.c: one unit test at a time, by name. Linked into every unit test
 * binary with `-Wl,--wrap=_cmocka_run_group_tests` (the Makefile), so that no
 * test's main has to ask: with CHOREO_TEST=PATTERN in the environment
 * (`make check T=PATTERN`, passed on by tests/run_unit.sh), cmocka runs only
 * the tests whose function name matches PATTERN, a glob (`*_key*`).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include <cmocka.h>

int __real__cmocka_run_group_tests(const char *group_name,
				   const struct CMUnitTest *const tests,
				   const size_t num_tests, CMFixtureFunction group_setup,
				   CMFixtureFunction group_teardown);
int __wrap__cmocka_run_group_tests(const char *group_name,
				   const struct CMUnitTest *const tests,
				   const size_t num_tests, CMFixtureFunction group_setup,
				   CMFixtureFunction group_teardown);

int __wrap__cmocka_run_group_tests(const char *group_name,
				   const struct CMUnitTest *const tests,
				   const size_t num_tests, CMFixtureFunction group_setup,
				   CMFixtureFunction group_teardown)
{
	const char *pattern = getenv("CHOREO_TEST");
	if (pattern && *pattern)
		cmocka_set_test_filter(pattern);
	return __real__cmocka_run_group_tests(group_name, tests, num_tests, group_setup,
					      group_teardown);
}
