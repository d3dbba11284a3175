#!/bin/sh
# choreo import's command line (choreo(1) "CHOREO IMPORT"), end to end:
#
#   tests/import.sh CHOREO [all]
#
# CRLF, lone CR and mixed line ends import to the very same four files as LF;
# nothing is written over an existing file without --force; --name, --class
# and the default name made from the file's; command-line mistakes are status 2
# and write nothing; CMU's 131_01 as published (mixed line ends, .0083333)
# imports and loads. Then POV-Ray parses frames of the scaled take imported at
# 120 fps: every 25th (40 of its 995) by default, every one with `all`
# (make mocap). What import writes, choreo loads, or import refuses it and
# writes nothing: bones named like the take or like a figure of the library,
# a take of one point, one whose action would pass 64 MiB, and every BVH of
# tests/bad and tests/unit/fixtures/bvh that import takes.
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: tests/import.sh CHOREO [all]}
use_choreo import
make_tmp import
every=${2:+1}
every=${every:-25}
here=$root
fixture=$here/tests/unit/fixtures/bvh/three_children.bvh
check() { # WHAT COMMAND...: passes when the command succeeds
	what=$1
	shift
	if "$@"; then pass; else fail "$what"; fi
}
files() { # LIBDIR NAME [CLASS]: the four files an import writes
	echo "$1/classes/${3:-$2}.yaml $1/figures/$2.yaml $1/actions/$2.yaml $1/$2.yaml"
}
same_files() { # A B NAME
	for f in $(files "$1" "$3"); do cmp -s "$f" "$2${f#"$1"}" || return 1; done
}

# Line ends: LF, CRLF, a lone CR, mixed.
"$choreo" import -o "$tmp/lf" --name t "$fixture" || exit 1
sed 's/$/\r/' "$fixture" >"$tmp/crlf.bvh"
tr '\n' '\r' <"$fixture" >"$tmp/cr.bvh"
awk 'NR % 2 { printf "%s\r\n", $0; next } { print }' "$fixture" >"$tmp/mixed.bvh"
for ends in crlf cr mixed; do
	check "$ends line ends import" "$choreo" import -o "$tmp/$ends" --name t "$tmp/$ends.bvh"
	check "$ends line ends give the files of LF ones" same_files "$tmp/lf" "$tmp/$ends" t
done

# A UTF-8 byte order mark before HIERARCHY is passed over.
{ printf '\357\273\277'; cat "$fixture"; } >"$tmp/bom.bvh"
check "a byte order mark imports" "$choreo" import -o "$tmp/bom" --name t "$tmp/bom.bvh"
check "a byte order mark gives the files of a file without" same_files "$tmp/lf" "$tmp/bom" t

# Nothing over an existing file without --force; with it, the files again.
cp "$tmp/lf/t.yaml" "$tmp/kept.yaml"
echo '# mine' >>"$tmp/lf/t.yaml"
"$choreo" import -o "$tmp/lf" --name t "$fixture" 2>"$tmp/err"
check "an existing file is status 3" [ $? = 3 ]
check "an existing file is named" grep -q "^choreo: error: '$tmp/lf/classes/t.yaml' is there already; --force writes over it$" "$tmp/err"
check "an existing file stays as it was" grep -q '^# mine$' "$tmp/lf/t.yaml"
check "--force writes over" "$choreo" import -o "$tmp/lf" --name t --force "$fixture"
check "--force writes the same files" cmp -s "$tmp/kept.yaml" "$tmp/lf/t.yaml"

# Names: --name and --class, and the default made from the file's name.
check "--name and --class" "$choreo" import -o "$tmp/named" --name walker --class human "$fixture"
for f in $(files "$tmp/named" walker human); do check "writes ${f#"$tmp"/}" [ -f "$f" ]; done
check "the figure is of class human" grep -q '^class: human$' "$tmp/named/figures/walker.yaml"
cp "$fixture" "$tmp/3 children.bvh"
check "a default name" "$choreo" import -o "$tmp/default" "$tmp/3 children.bvh"
check "the default name is made" [ -f "$tmp/default/_3_children.yaml" ]
check "the choreography loads" "$choreo" --check "$tmp/default/_3_children.yaml"

# Command-line mistakes: status 2, nothing written.
mistake() { # WHAT ARGS...
	what=$1
	shift
	"$choreo" import -o "$tmp/never" "$@" "$fixture" 2>"$tmp/err"
	status=$?
	check "$what: status 2" [ $status = 2 ]
	check "$what: one message" grep -q '^choreo: error: ' "$tmp/err"
	check "$what: nothing written" [ ! -e "$tmp/never" ]
}
mistake "--scale 0" --scale 0
mistake "--scale x" --scale x
mistake "--fps 0" --fps 0
mistake "--name not a name" --name 'a b'
mistake "--class not a name" --class 9
mistake "--contacts without --in-place" --contacts l_arm,r_arm
mistake "--contacts of an unknown bone" --in-place --contacts l_arm,l_leg
mistake "--contacts of one bone" --in-place --contacts l_arm
mistake "an unknown option" --frobnicate
mkdir "$tmp/empty_o"
(cd "$tmp/empty_o" && "$choreo" import -o '' "$fixture") 2>"$tmp/err"
check "-o '': status 2" [ $? = 2 ]
check "-o '': the empty name refused" grep -qx "choreo: error: empty library folder name for -o" "$tmp/err"
check "-o '': nothing written" [ -z "$(ls -A "$tmp/empty_o")" ]

# loads WHAT LIBDIR NAME: the import's choreography loads (--check).
loads() {
	"$choreo" --check "$1/$2.yaml" 2>"$tmp/err" && return 0
	sed 's/^/    /' "$tmp/err"
	return 1
}
# A joint named like the take: --name chest, and a file named after its ROOT.
check "a joint named like the take imports" "$choreo" import -o "$tmp/own" --name chest "$fixture"
check "a joint named like the take loads" loads "$tmp/own" chest
sed 's/^ROOT pelvis$/ROOT Hips/' "$fixture" >"$tmp/Hips.bvh"
check "Hips.bvh with ROOT Hips imports" "$choreo" import -o "$tmp/hips" "$tmp/Hips.bvh"
check "Hips.bvh with ROOT Hips loads" loads "$tmp/hips" Hips
check "the bone is renamed Hips_2" grep -q '^  name: Hips_2$' "$tmp/hips/figures/Hips.yaml"
# A second take whose joint is named like the first take's figure.
check "a first take named l_arm" "$choreo" import -o "$tmp/two" --name l_arm "$fixture"
check "a second take beside it" "$choreo" import -o "$tmp/two" --name second "$fixture"
check "the second take loads" loads "$tmp/two" second
check "the second take's l_arm is its own bone, l_arm_2" grep -q 'name: l_arm_2$' "$tmp/two/figures/second.yaml"
# (a bone substituted by a figure would be CHARACTER/FIGURE/BONE/ITS_BONE)
check "no bone of the second take is a figure of the library" \
	[ "$("$choreo" --poses -f 0 "$tmp/two/second.yaml" | awk '$2 ~ /\/.*\/.*\//' | wc -l)" = 0 ]
# A take named like a bone of a figure already in the library: refused (the
# new figure would replace that bone wherever the old figure plays).
cp -r "$tmp/two" "$tmp/two.before"
"$choreo" import -o "$tmp/two" --name chest "$fixture" 2>"$tmp/err"
check "a take named like a bone of the library: status 2" [ $? = 2 ]
check "a take named like a bone of the library: named" grep -q \
	"^choreo: error: the name 'chest' is a bone of the library's figure '\(l_arm\|second\)', where choreo would put the new figure in its place: choose another with --name$" "$tmp/err"
check "a take named like a bone of the library: nothing written" diff -r "$tmp/two.before" "$tmp/two"
# A take of one point: the camera is not at its look_at.
printf 'HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 0 0\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.04\n0 0 0\n' >"$tmp/point.bvh"
check "a take of one point imports" "$choreo" import -o "$tmp/point" "$tmp/point.bvh"
check "a take of one point loads" loads "$tmp/point" point
check "its camera is a unit away" grep -q 'camera: {location: \[-0.4, 0.222, -0.889\], look_at: \[0, 0, 0\]' "$tmp/point/point.yaml"
# A take whose action would pass 64 MiB: 11 joints, 100,000 frames (32 MB of
# BVH, 69 MB of action), refused at its Frame Time.
{
	echo HIERARCHY
	echo 'ROOT j0'
	echo '{ OFFSET 0 0 0 CHANNELS 3 Zrotation Xrotation Yrotation'
	for i in 1 2 3 4 5 6 7 8 9 10; do echo "JOINT j$i { OFFSET 0 0.1 0 CHANNELS 3 Zrotation Xrotation Yrotation"; done
	echo 'End Site { OFFSET 0 0.1 0 }'
	echo '} } } } } } } } } } }'
	echo MOTION
	echo 'Frames: 100000'
	echo 'Frame Time: 0.008333'
	row=$(awk 'BEGIN { for (c = 0; c < 33; c++) printf " %.4f", (c * 37 % 3600) / 10 - 180.123 }')
	yes "$row" | head -n 100000
} >"$tmp/long_action.bvh"
"$choreo" import -o "$tmp/never" "$tmp/long_action.bvh" 2>"$tmp/err"
check "an action past 64 MiB: status 1" [ $? = 1 ]
check "an action past 64 MiB: named at the Frame Time" grep -qx \
	"$tmp/long_action.bvh:18:13: error: the take is too long to import: its action would be [0-9]* bytes, larger than the 64 MiB choreo reads" "$tmp/err"
check "an action past 64 MiB: nothing written" [ ! -e "$tmp/never" ]
rm -f "$tmp/long_action.bvh"
# Every BVH of the corpora that import takes, choreo loads.
for bvh in "$root"/tests/bad/*.bvh "$root"/tests/unit/fixtures/bvh/*.bvh; do
	name=$(basename "$bvh" .bvh)
	rm -rf "$tmp/corpus"
	"$choreo" import -o "$tmp/corpus" --name c "$bvh" 2>/dev/null || continue
	check "$name imports and loads" loads "$tmp/corpus" c
done

# A take too long for a choreography at its frame rate: the Frame Time's
# position, status 1, nothing written.
sed 's/^Frame Time: 0.04$/Frame Time: 1000000/' "$fixture" >"$tmp/long.bvh"
"$choreo" import -o "$tmp/never" --fps 24 "$tmp/long.bvh" 2>"$tmp/err"
check "a take too long: status 1" [ $? = 1 ]
check "a take too long: the Frame Time named" grep -qx \
	"$tmp/long.bvh:36:13: error: the take is more than 10000000 frames long at 24 fps" "$tmp/err"
check "a take too long: nothing written" [ ! -e "$tmp/never" ]
check "--in-place with --contacts" "$choreo" import -o "$tmp/inplace" --in-place --contacts l_arm,r_arm "$fixture"
check "--in-place follows them" grep -q 'follow: \[l_arm, r_arm\]' "$tmp/inplace/three_children.yaml"

# CMU 131_01 as published.
take=$here/choreos/mocap
check "131_01.bvh imports" "$choreo" import -o "$tmp/cmu" --scale 0.0564444 "$take/131_01.bvh"
check "131_01.bvh loads" "$choreo" --check "$tmp/cmu/_131_01.yaml"
check "131_01 plays at 120 fps in 994 frames" grep -q '_131_01: \[\[_131_01, 993\]\]' "$tmp/cmu/_131_01.yaml"

# POV-Ray parses the frames (its animation loop, one process).
"$choreo" import -o "$tmp/scaled" --fps 120 "$take/scaled_131_01.bvh" &&
	"$choreo" -q -o "$tmp/scaled/out" -f "0-994/$every" "$tmp/scaled/scaled_131_01.yaml" || exit 1
frames=$(ls "$tmp/scaled/out" | grep -c '^scaled_131_01_[0-9]*\.pov$')
printf '#include concat("scaled_131_01_", str(frame_number * %d, -4, 0), ".pov")\n' "$every" \
	>"$tmp/scaled/out/all.pov"
if (cd "$tmp/scaled/out" && povray +Iall.pov +W32 +H24 -D -F +KFI0 +KFF$((frames - 1)) \
	+KI0 +KF$((frames - 1)) >povray.log 2>&1); then
	pass
else
	fail "POV-Ray could not parse the frames of 131_01:"
	tail -n 15 "$tmp/scaled/out/povray.log"
fi

echo "import: $frames frames of 131_01 parsed by POV-Ray"
summary import
