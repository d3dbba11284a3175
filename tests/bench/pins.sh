#!/usr/bin/env bash
# The pin and prop rows of make bench (choreo(5) "A pin", "A prop").
#
#   tests/bench/pins.sh CHOREO [ROUNDS]    medians, min and max of both ratios
#   tests/bench/pins.sh --gen DIR          the inputs (bench.sh, once)
#   tests/bench/pins.sh --once CHOREO DIR  one round: "COST SEEK F_BARE F_PINNED S1 S1M"
#
# Alone, with valgrind, it also counts the instructions of a frame with and
# without the pins (callgrind: 2,000 frames less one), which no neighbour moves.
#
# cost: the time a frame takes for one character of 60 bones (tests/bench/synth.sh)
# with four pins (two-bone pins to a fixed point and to a point that tracks
# one of its own bones, one with a pole and keep, and an aim), against the
# same character without them: 20,000 frames of --poses each (the pose and its
# numbers, no file system), target at most 1.2.
# seek: frame 1,000,000 against frame 1 of a one-character script of 100,000
# entries over 1,100,000 frames on a followed path, with the four pins and a
# prop attached 10,000 times (every 100 frames, to one bone, another, the
# path frame, let go), --stdout, one process each: at most 1.2.
# Times are CPU seconds (user + system, /usr/bin/time), each run twice or
# three times a round and summed: on a machine shared with other work, wall
# time measures the neighbours.
set -u
repo=$(cd "$(dirname "$0")/../.." && pwd)
. "$repo/tests/bench/lib.sh"

pins_yaml() { # the four pins of a synth character, as YAML under `pins:`
	cat <<'EOF'
    pins:
      - bone: b3
        keys:
          - {frame: 0, target: [0.1, 0.9, 0.2], weight: 0.5}
          - {frame: 1000, target: [0.2, 0.8, 0.1], weight: 1}
      - bone: b9
        target: {character: c0, bone: b4, offset: [0.05, 0, 0]}
        pole: [0, 1, 3]
      - bone: b15
        target: [0.3, 0.7, -0.1]
        keep: true
      - bone: b19
        aim: [0, -1, 0]
        target: {character: c0, bone: b0}
EOF
}

props_yaml() { # FRAMES EVERY: a prop attached every EVERY frames up to FRAMES
	awk -v frames="$1" -v every="$2" 'BEGIN {
		print "props:\n  - name: box\n    shape: Box\n    at: [0.2, 1, 0]\n    scale: 0.05\n    attach:"
		for (f = 0; f < frames; f += every) {
			k = f / every % 4
			if (k == 0) printf "      - {frame: %d, character: c0, bone: b6}\n", f
			else if (k == 1) printf "      - {frame: %d, character: c0, bone: b12}\n", f
			else if (k == 2) printf "      - {frame: %d, character: c0}\n", f
			else printf "      - {frame: %d}\n", f
		}
	}'
}

gen() { # DIR
	local dir=$1
	"$repo/tests/bench/synth.sh" "$dir/bare" 1 60 20000 2000 || exit 3
	cp -R "$dir/bare" "$dir/pinned"
	pins_yaml >>"$dir/pinned/synth.yaml"
	"$repo/tests/bench/synth.sh" "$dir/long" 1 60 1100000 100000 b6,b12 || exit 3
	{ pins_yaml; props_yaml 1000000 100; } >>"$dir/long/synth.yaml"
}

us_of() { # CMD...: runs it (its output to /dev/null), prints its CPU time in µs
	/usr/bin/time -f '%U %S' -o "$cpu_file" "$@" >/dev/null || exit 3
	awk '{ printf "%d\n", ($1 + $2) * 1e6 }' "$cpu_file"
}

once() { # CHOREO DIR
	local choreo=$1 dir=$2 bare=0 pinned=0 s1=0 s2=0 t
	cpu_file=$dir/cpu
	for i in 1 2; do
		t=$(us_of "$choreo" -q --poses -f 0-19999 "$dir/bare/synth.yaml")
		bare=$((bare + t))
		t=$(us_of "$choreo" -q --poses -f 0-19999 "$dir/pinned/synth.yaml")
		pinned=$((pinned + t))
	done
	for i in 1 2 3; do
		t=$(us_of "$choreo" -q --stdout -f 1 "$dir/long/synth.yaml")
		s1=$((s1 + t))
		t=$(us_of "$choreo" -q --stdout -f 1000000 "$dir/long/synth.yaml")
		s2=$((s2 + t))
	done
	awk -v b="$bare" -v p="$pinned" -v s1="$s1" -v s2="$s2" 'BEGIN {
		printf "%.6g %.6g %.6g %.6g %.6g %.6g\n", p / b, s2 / s1, b / 2 / 20000 / 1e6,
			p / 2 / 20000 / 1e6, s1 / 3 / 1e6, s2 / 3 / 1e6 }'
}

bench_rounds "$@"
# shellcheck disable=SC2016 # awk's fields, for rounds_*
echo "pins, cost a frame (four pins / none): median $(rounds_spread '$1') over $rounds rounds;" \
	"$(rounds_median '$4 * 1e6') us / $(rounds_median '$3 * 1e6') us of CPU a frame of --poses"
# shellcheck disable=SC2016 # awk's fields, for rounds_*
echo "seek with pins and 10,000 attach entries (frame 1,000,000 / frame 1): median $(rounds_spread '$2');" \
	"$(rounds_median '$6 * 1e6') us / $(rounds_median '$5 * 1e6') us of CPU, --stdout"
ir() { # YAML FRAMES: user-space instructions of --poses
	valgrind --tool=callgrind --callgrind-out-file=/dev/null "$choreo" -q --poses -f "$2" "$1" 2>&1 >/dev/null |
		sed -n 's/.*Collected : *\([0-9]*\).*/\1/p'
}
if command -v valgrind >/dev/null; then
	b1=$(ir "$dir/bare/synth.yaml" 0) b2=$(ir "$dir/bare/synth.yaml" 0-1999)
	p1=$(ir "$dir/pinned/synth.yaml" 0) p2=$(ir "$dir/pinned/synth.yaml" 0-1999)
	awk -v b1="$b1" -v b2="$b2" -v p1="$p1" -v p2="$p2" 'BEGIN {
		b = (b2 - b1) / 1999; p = (p2 - p1) / 1999
		printf "pins, instructions a frame (callgrind): %.0f / %.0f = %.3f\n", p, b, p / b }'
fi
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
