#!/usr/bin/env bash
# The layers rows of make bench (choreo(5) "A layer"):
#  - per frame: the CPU time of a frame (pose and scene text, in one process:
#    tests/bench/layers.c) of 20 characters of 50 bones with two layers each
#    (synth.sh ... 2: a replace with a keyed weight and a script of 200
#    entries, an add of a repeated sway) against the same without layers;
#  - seek: frame 1,000,000 against frame 1 of one character with a script of
#    100,000 entries, a followed path and two such layers (its replace of
#    100,000 entries), --stdout, one process each, three pairs summed.
#
#   tests/bench/layers.sh CHOREO [ROUNDS]       medians, min and max
#   tests/bench/layers.sh --gen DIR             the inputs, into DIR
#   tests/bench/layers.sh --once CHOREO DIR     one round (bench.sh):
#       "PLAIN_FRAME_S LAYERED_FRAME_S SEEK_F1_S SEEK_F1M_S"
set -u
repo=$(cd "$(dirname "$0")/../.." && pwd)
. "$repo/tests/bench/lib.sh"
export CHOREO_SHAPES=$repo/shapes
gen() { # DIR
	local dir=$1
	"$repo/tests/bench/synth.sh" "$dir/plain" 20 50 2000 200 || exit 3
	"$repo/tests/bench/synth.sh" "$dir/layered" 20 50 2000 200 "" 2 || exit 3
	"$repo/tests/bench/synth.sh" "$dir/long" 1 60 1100000 100000 b6,b12 2 || exit 3
	# the library of the release build make bench measures, made when missing
	local lib=$repo/build/release/libchoreo.a
	[ -e "$lib" ] || make -s -C "$repo" BUILD=build/release OPT=-O2 build/release/libchoreo.a || exit 3
	[ -x "$dir/layers" ] || cc -O2 -std=c11 -D_POSIX_C_SOURCE=200809L -ffp-contract=off \
		-o "$dir/layers" "$repo/tests/bench/layers.c" "$lib" -lyaml -lm || exit 3
}
once() { # CHOREO DIR
	local choreo=$1 dir=$2 s s1=0 s2=0 i per_frame
	per_frame=$("$dir/layers" "$dir/plain/synth.yaml" "$dir/layered/synth.yaml" 0 199 1 "$CHOREO_SHAPES") || exit 3
	for i in 1 2 3; do
		s=${EPOCHREALTIME/./}
		"$choreo" -q --stdout -f 1 "$dir/long/synth.yaml" >"$dir/f1.pov" || exit 3
		s1=$((s1 + ${EPOCHREALTIME/./} - s))
		s=${EPOCHREALTIME/./}
		"$choreo" -q --stdout -f 1000000 "$dir/long/synth.yaml" >"$dir/f1000000.pov" || exit 3
		s2=$((s2 + ${EPOCHREALTIME/./} - s))
	done
	awk -v f="$per_frame" -v a="$s1" -v b="$s2" 'BEGIN { printf "%s %.6f %.6f\n", f, a / 3e6, b / 3e6 }'
}
bench_rounds "$@"
# shellcheck disable=SC2016 # awk's fields, for rounds_*
echo "layers per frame (two layers on every character / none): median $(rounds_spread '$2 / $1') over $rounds rounds;" \
	"$(rounds_median '$2 * 1e3') ms / $(rounds_median '$1 * 1e3') ms a frame (medians)"
# shellcheck disable=SC2016 # awk's fields, for rounds_*
echo "seek with layers (frame 1,000,000 / frame 1): median $(rounds_spread '$4 / $3') over $rounds rounds;" \
	"$(rounds_median '$4 * 1e3') ms / $(rounds_median '$3 * 1e3') ms (medians)"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
