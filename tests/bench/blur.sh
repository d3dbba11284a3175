#!/bin/bash
# Motion blur's cost (make bench, row 11; runs alone too): choreo-render on
# frames 40-47 of the demo at 320x240, once without blur and once with N
# samples a frame (--motion-blur N,0.5), interleaved over ROUNDS rounds, in
# fresh folders. Prints one line a round:
#   blur N RATIO PLAIN_S BLUR_S MEAN_S WALL_RATIO PLAIN_WALL_S BLUR_WALL_S
# RATIO is the blurred render's CPU time (choreo-render and every process it
# ran, user and system) over the plain one's: what a blurred frame costs in
# frames of render time (target: at most N + 0.5), the figure that a machine
# shared with other work leaves alone; WALL_RATIO the same of the wall times.
# MEAN_S is choreo-mean's wall time for one frame's N samples, alone.
#
#   tests/bench/blur.sh CHOREO [ROUNDS [N]]     (choreo-mean beside CHOREO)
set -u
choreo=${1:?usage: blur.sh CHOREO [ROUNDS [N]]}
rounds=${2:-5} n=${3:-4}
case $choreo in /*) ;; *) choreo=$PWD/$choreo ;; esac
repo=$(cd "$(dirname "$0")/../.." && pwd)
export CHOREO_SHAPES=${CHOREO_SHAPES:-$repo/shapes}
work=$(mktemp -d "${TMPDIR:-/tmp}/choreo-bench-blur.XXXXXX") || exit 3
trap 'rm -rf "$work"' EXIT
frames=40-47
mkdir -p "$work/src"
sed 's/^image: .*/image: {width: 320, height: 240}/' "$repo/choreos/walk.yaml" >"$work/src/walk.yaml"
ln -s "$repo/choreos/library" "$work/src/library"
grep -q '^image: {width: 320, height: 240}' "$work/src/walk.yaml" || { echo "bench blur: cannot resize the demo" >&2; exit 3; }
seconds() { # COMMAND...: its wall time in seconds into $s, its CPU time into $cpu
	local t0=${EPOCHREALTIME/./}
	/usr/bin/time -f '%U %S' -o "$work/cpu" "$@" || { echo "bench blur: $* failed" >&2; exit 3; }
	s=$(awk -v t=$((${EPOCHREALTIME/./} - t0)) 'BEGIN { printf "%.3f", t / 1e6 }')
	cpu=$(awk '{ printf "%.3f", $1 + $2 }' "$work/cpu")
}
render() { # FOLDER [OPTIONS...]: timed by seconds
	local out=$1
	shift
	rm -rf "$out"
	seconds "$repo/tools/choreo-render" --choreo "$choreo" -q -f "$frames" -o "$out" "$@" "$work/src/walk.yaml"
}
for round in $(seq 1 "$rounds"); do
	if [ $((round % 2)) = 1 ]; then
		render "$work/plain"; plain=$s plain_cpu=$cpu
		render "$work/blur" --motion-blur "$n,0.5"; blur=$s blur_cpu=$cpu
	else
		render "$work/blur" --motion-blur "$n,0.5"; blur=$s blur_cpu=$cpu
		render "$work/plain"; plain=$s plain_cpu=$cpu
	fi
	# choreo-mean alone on frame 40's samples, rendered once at 16 bits
	if [ "$round" = 1 ]; then
		for ((j = 0; j < n; j++)); do
			(cd "$work/blur" && povray +Iwalk_0040_s$j.pov +O"$work/s$j.png" +W320 +H240 +A0.3 +AM2 \
				-D -V +FN16 >/dev/null 2>&1) || { echo "bench blur: POV-Ray failed" >&2; exit 3; }
		done
	fi
	samples=()
	for ((j = 0; j < n; j++)); do samples+=("$work/s$j.png"); done
	seconds "${choreo%/*}/choreo-mean" "$work/mean.png" "${samples[@]}"; mean=$s
	ratio() { awk -v b="$1" -v p="$2" 'BEGIN { printf "%.4f", b / p }'; }
	echo "blur $n $(ratio "$blur_cpu" "$plain_cpu") $plain_cpu $blur_cpu $mean $(ratio "$blur" "$plain") $plain $blur"
done
