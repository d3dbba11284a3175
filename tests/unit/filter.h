/*
 * filter.h: one unit test at a time, by name. Every test's main calls
 * unit_filter() first: with CHOREO_TEST=PATTERN in the environment
 * (`make check T=PATTERN`, which tests/run_unit.sh passes on), cmocka runs only
 * the tests whose function name matches PATTERN, a glob (`*_key*`). Include
 * it after <cmocka.h>.
 */
#ifndef CHOREO_UNIT_FILTER_H
#define CHOREO_UNIT_FILTER_H

#include <stdlib.h>

static inline void unit_filter(void)
{
	const char *pattern = getenv("CHOREO_TEST");
	if (pattern && *pattern)
		cmocka_set_test_filter(pattern);
}

#endif
