#!/bin/sh
# Every frame of every example parsed (and traced, tiny) by the real POV-Ray,
# and one frame checked to show the figure, not only the stage.
choreo=${1:?usage: povray.sh CHOREO}
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
passed=0 failed=0
fail() { echo "povray: FAIL $*"; failed=$((failed + 1)); }

# POV-Ray's animation loop parses frame after frame in one process: a master
# scene includes the frame file named by frame_number.
parse_all() { # CHOREOGRAPHY
	name=$(basename "$1" .yaml)
	dir="$tmp/$name"
	"$choreo" -q -o "$dir" "$1" || { fail "choreo could not write $1"; return; }
	frames=$(ls "$dir" | grep -c "^${name}_[0-9]*\.pov$")
	digits=$(ls "$dir" | grep "^${name}_[0-9]*\.pov$" | head -n 1 | sed "s/^${name}_\([0-9]*\)\.pov$/\1/" | tr -d '\n' | wc -c)
	printf '#include concat("%s_", str(frame_number, -%d, 0), ".pov")\n' "$name" "$digits" >"$dir/all_frames.pov"
	if (cd "$dir" && povray +Iall_frames.pov +W32 +H24 -D -F +KFI0 +KFF$((frames - 1)) +KI0 +KF$((frames - 1)) >povray.log 2>&1); then
		passed=$((passed + 1))
	else
		fail "POV-Ray could not parse every frame of $1:"; tail -n 15 "$dir/povray.log"
	fi
}
for c in choreos/*.yaml; do parse_all "$c"; done

# A frame written to standard output renders with +L to the include folders.
if "$choreo" --stdout -f 40 choreos/walk.yaml >"$tmp/piped.pov" &&
	povray +I"$tmp/piped.pov" +L"$PWD/shapes" +L"$PWD/choreos" +W32 +H24 -D -F >"$tmp/piped.log" 2>&1; then
	passed=$((passed + 1))
else
	fail "a --stdout frame did not render with +L:"; tail -n 15 "$tmp/piped.log"
fi

# The figure is in the picture: the frame differs from the same scene with
# every bone object removed in a good share of its pixels.
dir="$tmp/walk"
grep -v '^object {' "$dir/walk_0040.pov" >"$dir/empty_0040.pov"
(cd "$dir" && povray +Iwalk_0040.pov +W160 +H120 -D +O"$tmp/full.png" >/dev/null 2>&1 &&
	povray +Iempty_0040.pov +W160 +H120 -D +O"$tmp/empty.png" >/dev/null 2>&1)
changed=$(compare -metric AE -fuzz 3% "$tmp/full.png" "$tmp/empty.png" null: 2>&1 | cut -d' ' -f1)
case "$changed" in
''|*[!0-9]*) fail "could not compare the rendered frames ($changed)" ;;
*) if [ "$changed" -gt 400 ]; then passed=$((passed + 1)); else
	fail "walk frame 40 shows the figures in only $changed of 19200 pixels"; fi ;;
esac
echo "povray: $passed passed, $failed failed"
[ $failed = 0 ]
