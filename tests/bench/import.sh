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
if [ "${1:-}" = --once ]; then
	mkdir -p "$3" && once "$2" "$3"
	exit
fi
choreo=${1:?usage: import.sh CHOREO [ROUNDS]}
rounds=${2:-5}
dir=$(mktemp -d "${TMPDIR:-/tmp}/choreo-bench-import.XXXXXX") || exit 3
trap 'rm -rf "$dir"' EXIT
for i in $(seq 1 "$rounds"); do once "$choreo" "$dir"; done >"$dir/rounds"
median() { sort -g | awk '{ v[NR] = $1 } END { printf "%.3g %.3g %.3g", v[int((NR + 1) / 2)], v[1], v[NR] }'; }
read -r r r_min r_max <<<"$(awk '{ print $1 / $2 }' "$dir/rounds" | median)"
read -r a _ <<<"$(awk '{ print $1 }' "$dir/rounds" | median)"
read -r b _ <<<"$(awk '{ print $2 }' "$dir/rounds" | median)"
echo "import of 131_01 / plain read: median $r (min $r_min, max $r_max) over $rounds rounds; import $a s, read $b s (medians)"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
