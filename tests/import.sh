#!/bin/sh
# choreo import's command line (SPEC 10), end to end:
#
#   tests/import.sh CHOREO [all]
#
# CRLF, lone CR and mixed line ends import to the very same four files as LF;
# nothing is written over an existing file without --force; --name, --class
# and the default name made from the file's; command-line mistakes are status 2
# and write nothing; CMU's 131_01 as published (mixed line ends, .0083333)
# imports and loads. Then POV-Ray parses frames of the scaled take imported at
# 120 fps: every 25th (40 of its 995) by default, every one with `all`
# (make mocap).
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
