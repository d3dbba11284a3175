#!/usr/bin/env bash
# The import row of make bench: `choreo import` of CMU 131_01 (scaled, 995
# frames of 31 joints, at its own 120 fps, into a fresh folder) against a
# plain read of the same numbers (tests/bench/bvhread.c: the file into memory
# and every number through strtod).
#
#   tests/bench/import.sh CHOREO [ROUNDS]   median, min and max of the ratio
#   tests/bench/import.sh --once CHOREO DIR one round: "IMPORT_S READ_S" (bench.sh)
set -u
repo=$(cd "$(dirname "$0")/../.." && pwd)
. "$repo/tests/bench/lib.sh"
take=$repo/choreos/mocap/scaled_131_01.bvh
once() { # CHOREO DIR
	local choreo=$1 dir=$2 s t_import t_read
	[ -x "$dir/bvhread" ] || cc -O2 -std=c11 -o "$dir/bvhread" "$repo/tests/bench/bvhread.c" || exit 3
	rm -rf "$dir/lib"
	sync
	s=${EPOCHREALTIME/./}
	"$choreo" import -o "$dir/lib" --fps 120 "$take" || exit 3
	t_import=$((${EPOCHREALTIME/./} - s))
	s=${EPOCHREALTIME/./}
	"$dir/bvhread" "$take" >/dev/null || exit 3
	t_read=$((${EPOCHREALTIME/./} - s))
	awk -v a="$t_import" -v b="$t_read" 'BEGIN { printf "%.6f %.6f\n", a / 1e6, b / 1e6 }'
}
bench_rounds "$@"
# shellcheck disable=SC2016 # awk's fields, for rounds_*
echo "import of 131_01 / plain read: median $(rounds_spread '$1 / $2') over $rounds rounds;" \
	"import $(rounds_median '$1') s, read $(rounds_median '$2') s (medians)"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
