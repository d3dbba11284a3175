#!/bin/sh
# Every frame of every example parsed (and traced, tiny) by the real POV-Ray,
# and one frame checked to show the figure, not only the stage.
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: povray.sh CHOREO}
make_tmp povray

# POV-Ray's animation loop parses frame after frame in one process, through
# the master scene choreo writes beside the frames (NAME.pov: frame_number
# picks the frame file).
parse_all() { # CHOREOGRAPHY
	name=$(basename "$1" .yaml)
	dir="$tmp/$name"
	"$choreo" -q -o "$dir" "$1" || { fail "choreo could not write $1"; return; }
	frames=$(ls "$dir" | grep -c "^${name}_[0-9]*\.pov$")
	if (cd "$dir" && povray +I"$name.pov" +W32 +H24 -D -F +KFI0 +KFF$((frames - 1)) +KI0 +KF$((frames - 1)) >povray.log 2>&1); then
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
# Check renderings: each --view (and --stick) renders with every figure inside
# the picture: the one-pixel border is background only, and the inside is not.
border_is_background() { # PNG
	bg=$(convert "$1" -format '%[pixel:p{0,0}]' info:)
	# white where the picture shows the background, black where a figure is
	convert "$1" -fuzz 3% -fill white -opaque "$bg" -fill black +opaque white "$tmp/mask.png"
	border=$(convert "$tmp/mask.png" \( +clone -shave 1x1 -fill white -colorize 100 \
		-bordercolor black -border 1 \) -compose lighten -composite -format '%[fx:minima]' info:)
	inside=$(convert "$tmp/mask.png" -shave 1x1 -format '%[fx:minima]' info:)
	[ "$border" = 1 ] && [ "$inside" = 0 ]
}
for view in front back left right top bottom; do
	for stick in "" --stick; do
		d="$tmp/view-$view$stick"
		if ! "$choreo" -q $stick --view "$view" -f 0,40,95 -o "$d" choreos/walk.yaml; then
			fail "choreo --view $view $stick failed"; continue
		fi
		ok=1
		for f in 0000 0040 0095; do
			(cd "$d" && povray +Iwalk_$f.pov +W96 +H72 -D +O"$d/$f.png" >"$d/log" 2>&1) || { ok=0; tail -n 5 "$d/log"; }
			[ $ok = 1 ] && ! border_is_background "$d/$f.png" && { ok=0; echo "povray: $view$stick frame $f touches the border or is empty"; }
		done
		if [ $ok = 1 ]; then passed=$((passed + 1)); else fail "--view $view $stick"; fi
	done
done
summary
