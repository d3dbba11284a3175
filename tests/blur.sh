#!/bin/bash
# Motion blur end to end (choreo-render(1) "MOTION BLUR"): tools/choreo-render on
# tests/render/blur.yaml (12 frames at 64x48, four samples a frame over a whole frame's
# shutter; the walker stops at frame 8), each frame checked against what POV-Ray alone
# makes of its samples, the mean computed apart by ImageMagick: within one level of
# 255 per channel. Where nothing moves (frame 10) the blurred frame is within
# one level of the frame rendered without blur; where the walker moves (frame
# 4) it is not the unblurred frame. png/ holds the frames only; a resume after
# one PNG is deleted renders that frame's samples only; --motion-blur off
# renders the frames themselves; the farm's way (--hosts, here ':') gives the
# same pixels. choreo-mean's and --motion-blur's refusals.
#
#   tests/blur.sh CHOREO     (choreo-mean beside it, as make builds it)
. "$(dirname "$0")/lib.sh"
set -u
choreo=${1:?usage: tests/blur.sh CHOREO}
use_choreo blur
make_tmp blur
mean=${choreo%/*}/choreo-mean
render=$root/tools/choreo-render
yaml=$root/tests/render/blur.yaml
fail() { echo "blur: FAIL $*"; failed=$((failed + 1)); }
check() { # WHAT COMMAND...: passes when the command succeeds
	local what=$1
	shift
	if "$@"; then passed=$((passed + 1)); else fail "$what"; fi
}
[ -x "$mean" ] || { echo "blur: $mean is not built (make all)" >&2; exit 2; }
out=$tmp/out
quality=(+A0.3 +AM2) # choreo-render's final quality

# The largest difference between two images, per channel, in levels of 255.
levels_apart() { # A B
	compare -metric PAE "$1" "$2" null: 2>&1 | sed -n 's/.*(\([0-9.e+-]*\)).*/\1/p' |
		awk '{ printf "%d\n", $1 * 255 + 0.5 }'
}
within_one_level() { # A B
	local d
	d=$(levels_apart "$1" "$2")
	[ -n "$d" ] && [ "$d" -le 1 ] || { echo "blur: $1 and $2 are ${d:-?} levels apart" >&2; return 1; }
}

# ---- the render --------------------------------------------------------------
check "choreo-render renders the blurred frames" \
	"$render" --choreo "$choreo" -q -o "$out" "$yaml"
shown=$(cd "$out/png" && ls)
want=$(for f in $(seq 0 11); do printf 'blur_%04d.png\n' "$f"; done)
check "png/ holds the frames and nothing else" [ "$shown" = "$want" ]
hidden=$(cd "$out/png" && ls -A | grep '^\.' | grep -v '^\.lock$\|^\.blur_[0-9]*\.stamp$')
check "png/ keeps no temporary file (${hidden:-none})" [ -z "$hidden" ]
check "the frames are 8-bit RGB" sh -c "file '$out/png/blur_0004.png' | grep -q '64 x 48, 8-bit/color RGB'"

# ---- against POV-Ray alone ---------------------------------------------------
# Frame F's samples rendered by POV-Ray alone at 16 bits, averaged by
# ImageMagick into alone_F.png, and the frame alone at 8 bits into frame_F.png.
alone() { # F
	local f j
	printf -v f '%04d' "$1"
	for j in 0 1 2 3; do
		(cd "$out" && povray +Iblur_${f}_s$j.pov +O"$tmp/s$j.png" +W64 +H48 "${quality[@]}" \
			-D -V +FN16 >/dev/null 2>&1) || fail "POV-Ray alone could not render blur_${f}_s$j.pov"
	done
	convert "$tmp"/s[0-3].png -evaluate-sequence mean -depth 8 "$tmp/alone_$f.png"
	(cd "$out" && povray +Iblur_$f.pov +O"$tmp/frame_$f.png" +W64 +H48 "${quality[@]}" \
		-D -V +FN >/dev/null 2>&1) || fail "POV-Ray alone could not render blur_$f.pov"
}
for f in 4 8 10; do
	alone $f
	printf -v n '%04d' $f
	check "frame $f is the mean of its samples within one level" \
		within_one_level "$out/png/blur_$n.png" "$tmp/alone_$n.png"
done
check "frame 10, where nothing moves, is the unblurred frame within one level" \
	within_one_level "$out/png/blur_0010.png" "$tmp/frame_0010.png"
moved=$(compare -metric AE -fuzz 2% "$out/png/blur_0004.png" "$tmp/frame_0004.png" null: 2>&1 | cut -d' ' -f1)
check "frame 4, where he walks, is blurred: $moved pixels differ from the frame" \
	[ "${moved%%.*}" -gt 40 ] 2>/dev/null

# ---- resume --------------------------------------------------------------------
touch -d '2000-01-01' "$out"/png/*.png
rm -f "$out/png/blur_0004.png"
check "the resume renders" \
	"$render" --choreo "$choreo" -q -o "$out" --joblog "$tmp/joblog" "$yaml"
jobs=$(tail -n +2 "$tmp/joblog" | awk -F'\t' '{ print $9 }')
check "the resume renders frame 4's samples only ($jobs)" [ "$jobs" = "choreo-render-job blur_0004" ]
newer=$(cd "$out/png" && find . -name '*.png' -newermt '2001-01-01' | sort)
check "the resume wrote frame 4's PNG only ($newer)" [ "$newer" = "./blur_0004.png" ]
check "the resumed frame 4 is again the mean of its samples" \
	within_one_level "$out/png/blur_0004.png" "$tmp/alone_0004.png"
shown=$(cd "$out/png" && ls)
check "png/ holds the frames only after the resume" [ "$shown" = "$want" ]

# ---- --motion-blur off ------------------------------------------------------------
cp "$out/png/blur_0004.png" "$tmp/alone_local_0004.png"
check "--motion-blur off renders" \
	"$render" --choreo "$choreo" -q -o "$out" -f 4 --motion-blur off "$yaml"
check "--motion-blur off: frame 4 is the frame itself" \
	[ "$(levels_apart "$out/png/blur_0004.png" "$tmp/frame_0004.png")" = 0 ]

# ---- refusals ------------------------------------------------------------------
"$mean" "$tmp/m.png" "$yaml" 2>"$tmp/err"
check "choreo-mean refuses a file that is not a PNG (status 1)" [ $? = 1 ]
check "... and says so" grep -q "^choreo-mean: error: '.*blur.yaml' is not a PNG$" "$tmp/err"
check "... and writes nothing" [ ! -e "$tmp/m.png" ]
convert "$tmp/s0.png" -resize 32x24 "$tmp/small.png"
"$mean" "$tmp/m.png" "$tmp/s0.png" "$tmp/small.png" 2>"$tmp/err"
check "choreo-mean refuses samples of two sizes (status 1)" [ $? = 1 ]
check "... and says which" grep -q "^choreo-mean: error: '.*small.png' is 32x24 (colour type 2), not 64x48 (colour type 2) as the first sample$" "$tmp/err"
"$mean" "$tmp/m.png" 2>/dev/null
check "choreo-mean without a sample is a usage error (status 2)" [ $? = 2 ]
for bad in 1 65 8,0 8,1.5 8, ,0.5 x 8x; do
	"$choreo" -q -o "$tmp/bad" --motion-blur "$bad" "$yaml" 2>"$tmp/err"
	check "choreo --motion-blur '$bad' is a usage error (status 2)" [ $? = 2 ]
	check "... that names it" grep -q "^choreo: error: bad motion blur '$bad'" "$tmp/err"
done
check "... and nothing is written" [ ! -e "$tmp/bad" ]

# ---- the farm's way, on this machine (':'): samples back, averaged here ------
printf ':\n' >"$tmp/hosts"
check "choreo-render --hosts renders a blurred frame" \
	"$render" --choreo "$choreo" -q -o "$tmp/farm" -f 4 --hosts "$tmp/hosts" "$yaml" 2>"$tmp/farm.err"
check "the farm's frame 4 is the local one, pixel for pixel" \
	[ "$(compare -metric AE "$tmp/farm/png/blur_0004.png" "$tmp/alone_local_0004.png" null: 2>&1)" = 0 ]
shown=$(cd "$tmp/farm/png" && ls -A | grep -v '^\.lock$\|^\.blur_0004\.stamp$')
check "the farm's png/ holds the frame only (${shown//$'\n'/ })" [ "$shown" = blur_0004.png ]
summary blur
