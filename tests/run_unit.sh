#!/bin/sh
# The cmocka unit tests: runs each test binary given, and counts its tests.
#
#   tests/run_unit.sh build/tests/test_*
#
# A test counts as passed when cmocka says `[       OK ] NAME`, skipped when
# `[  SKIPPED ] NAME`; every other test a binary began (`[ RUN      ]`)
# failed, and a binary that ends in a
# failure without a failed test (a crash, a setup that failed) counts one
# failure more. CHOREO_TEST=PATTERN (make check T=PATTERN) runs only the tests
# whose name matches the glob (tests/unit/filter.c).
. "$(dirname "$0")/lib.sh"
suite=unit
[ $# -gt 0 ] || { echo "usage: tests/run_unit.sh TEST_BINARY..." >&2; exit 2; }
make_tmp
for t in "$@"; do
	"$t" >"$tmp/out" 2>&1
	status=$?
	# Quiet when the pattern picks none of this binary's tests.
	ran=$(grep -c '^\[ RUN      \]' "$tmp/out")
	ok=$(grep -c '^\[       OK \]' "$tmp/out")
	# cmocka names a skipped test twice: when it runs, and in its summary.
	skips=$(grep '^\[  SKIPPED \] ' "$tmp/out" | grep -v ' test(s)' | sort -u | wc -l)
	[ "$ran" -gt 0 ] || [ "$status" != 0 ] || continue
	cat "$tmp/out"
	bad_ones=$((ran - ok - skips))
	passed=$((passed + ok))
	skipped=$((skipped + skips))
	failed=$((failed + bad_ones))
	if [ "$status" != 0 ] && [ "$bad_ones" = 0 ]; then
		fail "$(basename "$t") ended with status $status"
	elif [ "$bad_ones" != 0 ]; then
		echo "unit: FAIL $(basename "$t"): $bad_ones of $ran tests"
	fi
done
summary
