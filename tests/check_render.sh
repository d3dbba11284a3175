#!/bin/sh
# A quick check rendering: the six ordinal views of a choreography as stick
# figures, at four moments, in one low-resolution contact sheet, with a
# legend of the figures and their colours and, under each tile, the way its
# view looks (in the world's axes: "front" looks along +z from -z, whichever
# way the figures face). Each view's moments are rendered by one POV-Ray run,
# through the NAME.ini that choreo writes beside them; choreo --list says the
# names, the moments, the directions and the colours.
# Substitution is on, as in the film, so that a substituted head's own
# script shows; CHECK_OPTS adds choreo options to every run (CHECK_OPTS=
# --no-substitute draws the figures without their substitutes), and the
# sheet's note says which. The sheet is the suite's one case: any step that
# fails ends it, failed.
#   [CHECK_OPTS=...] tests/check_render.sh CHOREO CHOREOGRAPHY.yaml [OUT.png]
. "$(dirname "$0")/lib.sh"
suite=check-render
choreo=${1:?usage: check_render.sh CHOREO CHOREOGRAPHY.yaml [OUT.png]}
choreography=${2:?usage: check_render.sh CHOREO CHOREOGRAPHY.yaml [OUT.png]}
sheet_given=${3:-} # before CHECK_OPTS takes the positional parameters
use_choreo
make_tmp
work=$tmp
trap 'st=$?; rm -rf "$work"; [ $st = 0 ] || { fail "a step failed (status $st)"; summary; }' EXIT
set -e
# shellcheck disable=SC2086 # CHECK_OPTS: options, one word each
set -- ${CHECK_OPTS:-}
case " ${CHECK_OPTS:-} " in
*" --no-substitute "*) substitution="substitution off: figures drawn without their substitutes" ;;
*) substitution="substitution on, as in the film" ;;
esac
list=$("$choreo" --list "$@" --stick "$choreography")
value() { printf '%s\n' "$list" | sed -n "s/^$1 //p"; }
name=$(value name) frames=$(value frames)
sheet=${sheet_given:-out/$name-views.png}
moments="0,$((frames / 3)),$((2 * frames / 3)),$((frames - 1))"
views="front back left right top bottom"
for view in $views; do
	"$choreo" -q "$@" --stick --view "$view" -f "$moments" -o "$work/$view" "$choreography"
	"$choreo" --list "$@" --view "$view" -f "$moments" "$choreography" >"$work/$view.list"
done
printf '%s\n' $views | parallel --will-cite -j "$(nproc)" \
	"cd $work/{} && povray $name.ini +W160 +H120 -D -V -GA >povray.log 2>&1"

# The tiles: each view's moments in order (POV-Ray's numbers, as many digits
# each, sort as the frames), labelled with the view, where it looks from and
# the frame.
font="-font DejaVu-Sans"
tiles=""
for view in $views; do
	set -- $(sed -n 's/^frame \([0-9]*\) .*/\1/p' "$work/$view.list")
	from=$(sed -n 's/^view [a-z]* \(from [-+][xyz]\),.*/\1/p' "$work/$view.list")
	for png in "$work/$view"/*.png; do
		convert "$png" -set label "$view ($from), $1" "$png"
		tiles="$tiles $png"
		shift
	done
done
# shellcheck disable=SC2086 # one word per tile
montage -depth 8 $font -label '%l' -pointsize 11 -geometry +2+2 -tile 4x $tiles "$work/tiles.png"

# The legend: a swatch of each figure's colour (choreo gives it in linear rgb;
# the PNG holds it sRGB-encoded, as POV-Ray writes it) and its name.
printf '%s\n' "$list" | sed -n 's/^stick //p' | awk '
	function srgb(c) { return int(255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * c ^ (1 / 2.4) - 0.055) + 0.5) }
	{ name = $0; sub(/^[^ ]* [^ ]* [^ ]* /, "", name)
	  printf "#%02x%02x%02x %s\n", srgb($1), srgb($2), srgb($3), name }' >"$work/legend.txt"
set -- "$work/legend0.png"
convert -background '#f4f4f4' -fill '#222222' $font -pointsize 12 label:'Figures: ' "$work/legend0.png"
while read -r color figure; do
	item=$work/legend$(($# + 1)).png
	convert -background '#f4f4f4' -size 14x14 "xc:$color" +size -fill '#222222' $font -pointsize 12 \
		label:" $figure    " -gravity center +append "$item"
	set -- "$@" "$item"
done <"$work/legend.txt"
convert -background '#f4f4f4' "$@" -gravity center +append "$work/legend.png"
convert -background '#f4f4f4' -fill '#222222' $font -pointsize 11 -size "$(identify -format %w "$work/tiles.png")x" \
	caption:"Stick figures, one colour per figure; $substitution. Each view looks along the world's axes, from the side it names: front from -z along +z, left from -x along +x, top from +y down; not from a figure's own front." \
	"$work/note.png"
mkdir -p "$(dirname "$sheet")"
convert -background '#f4f4f4' "$work/legend.png" "$work/note.png" "$work/tiles.png" -gravity center -append \
	+repage -depth 8 "$sheet"
echo "check-render: $sheet"
pass
summary
