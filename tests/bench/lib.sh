# shellcheck shell=bash
# tests/bench/lib.sh: what the row scripts of make bench (import.sh, layers.sh,
# pins.sh) share. A script sources it, defines
#
#   once CHOREO DIR    one round: one line of numbers on stdout (bench.sh reads it)
#   gen DIR            the inputs into DIR (a script without inputs has none)
#
# and then calls `bench_rounds "$@"` for its command line:
#
#   --gen DIR          the inputs into DIR; exits
#   --once CHOREO DIR  one round into DIR; exits
#   CHOREO [ROUNDS]    the inputs into a fresh $dir (removed on exit), then
#                      ROUNDS rounds (5), one line each, in $dir/rounds;
#                      $choreo and $rounds are set for the script's report.
#
# The report reads the rounds' numbers ($1, $2 ... of a line) through an awk
# expression: rounds_median EXPR is its median over the rounds, rounds_spread
# EXPR "MEDIAN (min MIN, max MAX)", each to 3 digits.

bench_rounds() {
	local name _
	name=$(basename "$0" .sh)
	case ${1:-} in
	--gen) mkdir -p "$2" && bench_gen "$2"; exit ;;
	--once) mkdir -p "$3" && once "$2" "$3"; exit ;;
	esac
	choreo=${1:?usage: $name.sh CHOREO [ROUNDS]}
	rounds=${2:-5}
	dir=$(mktemp -d "${TMPDIR:-/tmp}/choreo-bench-$name.XXXXXX") || exit 3
	trap 'rm -rf "$dir"' EXIT
	bench_gen "$dir"
	for _ in $(seq 1 "$rounds"); do once "$choreo" "$dir"; done >"$dir/rounds"
}

# bench_gen DIR: the script's gen, when it has one.
bench_gen() { if declare -F gen >/dev/null; then gen "$1"; fi; }

# rounds_stats EXPR: "MEDIAN MIN MAX" of EXPR over $dir/rounds.
rounds_stats() {
	awk "{ print $1 }" "$dir/rounds" | sort -g |
		awk '{ v[NR] = $1 } END { printf "%.3g %.3g %.3g", v[int((NR + 1) / 2)], v[1], v[NR] }'
}
rounds_median() {
	local m
	read -r m _ <<<"$(rounds_stats "$1")"
	echo "$m"
}
rounds_spread() {
	local m lo hi
	read -r m lo hi <<<"$(rounds_stats "$1")"
	echo "$m (min $lo, max $hi)"
}
