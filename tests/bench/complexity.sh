#!/usr/bin/env bash
# The cost of loading grows with the input, not its square (README.md "Performance"): for
# each kind of input, `choreo --check` at 10x its size ÷ at 1x (linear is 10):
#
#   lights      10,000 vs 100,000 named lights
#   characters  10,000 vs 100,000 characters
#   anchors     10,000 vs 100,000 YAML anchors whose names all fall into one
#               bucket of a 1024-bucket FNV-1a table (tests/bench/collide.c)
#   bones       10,000 vs 100,000 distinct bone names, each looked up in the
#               library as a would-be substitute (characters of 100 figures of
#               99 bones, substituted into a figure of 101)
#   declares    300,000 vs 3,000,000 `#declare`s in one include file, and a
#               figure of 256 bones whose shapes are among the last declared
#
#   tests/bench/complexity.sh gen DIR                one writes the inputs
#   tests/bench/complexity.sh run DIR CHOREO [TRIES] one round: "KIND RATIO T1 T10"
#   tests/bench/complexity.sh CHOREO                 both, one round, a table
#
# A time is the CPU time (user + system, to the millisecond) of the process,
# the least of TRIES runs (default 2): on a shared machine the wall time measures the others'
# load as much as choreo (the table prints the wall times beside it).
set -u
export LC_ALL=C
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
export CHOREO_SHAPES=${CHOREO_SHAPES:-$repo/shapes}
kinds="lights characters anchors bones declares"

header() { # FILE: a choreography's top, with the stub library
	cat >"$1" <<EOT
choreography: big
library: [lib]
frames: 1
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
EOT
}

gen_lights() { # DIR N
	header "$1/lights_$2.yaml"
	awk -v n="$2" 'BEGIN { print "lights:"; for (i = 1; i <= n; i++) printf "  - {name: l%d, location: [0, 5, %d]}\n", i, i % 100 }' >>"$1/lights_$2.yaml"
}
gen_characters() {
	header "$1/characters_$2.yaml"
	awk -v n="$2" 'BEGIN { print "characters:"; for (i = 1; i <= n; i++) printf "  - {name: c%d, figure: stub}\n", i }' >>"$1/characters_$2.yaml"
}
gen_anchors() {
	header "$1/anchors_$2.yaml"
	echo lights: >>"$1/anchors_$2.yaml"
	"$1/collide" "$2" | awk '{ printf "  - {location: &%s [0, 5, 0]}\n", $1 }' >>"$1/anchors_$2.yaml"
}
gen_bones() { # DIR N: N / 10,000 characters of 10,001 bones, every name distinct
	local c=$(($2 / 10000))
	header "$1/bones_$2.yaml"
	awk -v dir="$1/lib/figures" -v chars="$c" -v tag="$2" 'BEGIN {
		print "characters:"
		for (k = 1; k <= chars; k++) {
			printf "  - {name: c%d, figure: top_%s_%d}\n", k, tag, k
			f = dir "/top_" tag "_" k ".yaml"
			printf "figure: top_%s_%d\npatriarch:\n  name: root\n  extent: [0, 1, 0]\n  children:\n", tag, k > f
			for (j = 1; j <= 100; j++) {
				sub_ = "s_" tag "_" k "_" j
				printf "    - {name: %s, extent: [0, 1, 0]}\n", sub_ > f
				g = dir "/" sub_ ".yaml"
				printf "figure: %s\npatriarch:\n  name: %s_p\n  extent: [0, 1, 0]\n  children:\n", sub_, sub_ > g
				for (b = 2; b <= 99; b++)
					printf "    - {name: %s_%d, extent: [0, 0.01, 0]}\n", sub_, b > g
				close(g)
			}
			close(f)
		}
	}' >>"$1/bones_$2.yaml"
}
gen_declares() {
	awk -v n="$2" 'BEGIN { for (i = 1; i <= n; i++) printf "#declare D%d=1;\n", i }' >"$1/lib/declares_$2.inc"
	awk -v n="$2" -v f="$1/lib/figures/shapes_$2.yaml" 'BEGIN {
		printf "figure: shapes_%d\npatriarch:\n  name: b0\n  extent: [0, 1, 0]\n  shape: D%d\n  children:\n", n, n > f
		for (i = 1; i < 256; i++) printf "    - {name: b%d, extent: [0, 0.01, 0], shape: D%d}\n", i, n - i > f
	}'
	header "$1/declares_$2.yaml"
	printf 'include: [declares_%s.inc]\ncharacters:\n  - {name: c, figure: shapes_%s}\n' "$2" "$2" >>"$1/declares_$2.yaml"
}

sizes() { # KIND: the 1x and 10x sizes
	case $1 in declares) echo 300000 3000000 ;; *) echo 10000 100000 ;; esac
}

gen() { # DIR
	mkdir -p "$1/lib/figures" || return 1
	cc -O2 -o "$1/collide" "$here/collide.c" || return 1
	printf 'figure: stub\npatriarch: {name: pole, extent: [0, 1, 0]}\n' >"$1/lib/figures/stub.yaml"
	local kind n
	for kind in $kinds; do
		for n in $(sizes $kind); do "gen_$kind" "$1" "$n" || return 1; done
	done
}

best_of() { # TRIES CHOREO FILE: "CPU WALL" seconds, the run of least CPU
	local best="" wall="" i t TIMEFORMAT='%3U %3S %3R'
	for ((i = 0; i < $1; i++)); do
		# bash's time: the child's user and system time to the millisecond
		t=$({ time "$2" --check "$3" >/dev/null 2>&1; } 2>&1) || return 1
		read -r u s r <<<"$t"
		t=$(awk -v u="$u" -v s="$s" 'BEGIN { printf "%.3f", u + s }')
		if [ -z "$best" ] || awk -v a="$t" -v b="$best" 'BEGIN { exit !(a < b) }'; then
			best=$t wall=$r
		fi
	done
	echo "$best $wall"
}

run() { # DIR CHOREO [TRIES]: per kind "KIND RATIO CPU1 CPU10 WALL1 WALL10"
	local kind small big c1 c10 w1 w10
	for kind in $kinds; do
		read -r small big <<<"$(sizes $kind)"
		read -r c1 w1 <<<"$(cd "$1" && best_of "${3:-2}" "$2" "${kind}_$small.yaml")" &&
			read -r c10 w10 <<<"$(cd "$1" && best_of "${3:-2}" "$2" "${kind}_$big.yaml")" &&
			[ -n "$c1" ] && [ -n "$c10" ] || { echo "complexity: $kind failed" >&2; return 1; }
		echo "$kind $(awk -v a="$c10" -v b="$c1" 'BEGIN { if (b < 0.001) b = 0.001; printf "%.3g", a / b }') $c1 $c10 $w1 $w10"
	done
}

case ${1:-} in
gen) gen "${2:?DIR}" ;;
run) run "${2:?DIR}" "${3:?CHOREO}" ;;
'') echo "usage: complexity.sh CHOREO | gen DIR | run DIR CHOREO" >&2; exit 2 ;;
*)
	choreo=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
	dir=$(mktemp -d "${TMPDIR:-/tmp}/choreo-complexity.XXXXXX") || exit 3
	trap 'rm -rf "$dir"' EXIT
	echo "complexity: generating in $dir" >&2
	gen "$dir" || exit 3
	echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
	printf '%-11s %6s %8s %8s %8s %8s\n' kind ratio cpu_1x cpu_10x wall_1x wall_10x
	run "$dir" "$choreo" | while read -r k r a b c e; do
		printf '%-11s %6s %8s %8s %8s %8s\n' "$k" "$r" "$a" "$b" "$c" "$e"
	done
	echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
	;;
esac
