#!/bin/sh
# A quick check rendering: the six ordinal views of a choreography as stick
# figures, at four moments, in one low-resolution contact sheet.
#   tests/check_render.sh CHOREO CHOREOGRAPHY.yaml [OUT.png]
set -e
choreo=${1:?usage: check_render.sh CHOREO CHOREOGRAPHY.yaml [OUT.png]}
choreography=${2:?usage: check_render.sh CHOREO CHOREOGRAPHY.yaml [OUT.png]}
name=$(basename "$choreography" .yaml)
sheet=${3:-out/$name-views.png}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
frames=$("$choreo" --info --no-substitute "$choreography" | sed -n 's/^  "frames": \([0-9]*\),$/\1/p')
moments="0,$((frames / 3)),$((2 * frames / 3)),$((frames - 1))"
for view in front back left right top bottom; do
	"$choreo" -q --no-substitute --stick --view "$view" -f "$moments" -o "$work/$view" "$choreography"
done
ls "$work"/*/*.pov | parallel --will-cite -j "$(nproc)" \
	'cd {//} && povray +I{/} +W160 +H120 -D -V -GA +O{/.}.png >/dev/null 2>&1'
tiles=""
for view in front back left right top bottom; do
	for png in "$work/$view"/*.png; do
		convert "$png" -set label "$view $(basename "$png" .png | sed 's/.*_0*\([0-9]\)/\1/')" "$png"
		tiles="$tiles $png"
	done
done
mkdir -p "$(dirname "$sheet")"
# shellcheck disable=SC2086 # one word per tile
montage -depth 8 -font DejaVu-Sans -label '%l' -pointsize 11 -geometry +2+2 -tile 4x $tiles "$sheet"
echo "check-render: $sheet"
