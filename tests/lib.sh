# tests/lib.sh: the preamble every shell suite sources first (as git's
# t/test-lib.sh), so that each suite starts, counts and ends the same way:
#
#   . "$(dirname "$0")/lib.sh"
#   choreo=${1:?usage: tests/NAME.sh CHOREO}
#   use_choreo               # $choreo made absolute; exit 2 unless executable
#   make_tmp                 # $tmp: a fresh folder, removed on exit
#   ...  pass  /  fail "what went wrong"  /  skip "what, and why"  ...
#   begin CASE ... bad "why" ... end    # a case of several checks
#   walking_bobby LIBRARY FRAMES REPEAT >FILE   # a choreography of one walk
#   summary                  # "NAME: P passed, F failed", status 1 on a failure
#
# NAME, the suite's name in its messages, is $suite: the script's name unless
# the suite sets it after sourcing this file.
#
# One case at a time: CHOREO_TEST=PATTERN (`make check T=PATTERN`) is a shell
# pattern of case names; `selected CASE` is true when CASE matches it (or no
# pattern is given). A suite whose cases are a loop skips the others without
# running them (bad.sh, golden.sh, the unit tests' cmocka filter); in a suite
# of begin/end cases the others still run, uncounted and silent.
#
# It also sets $root (the source tree) and exports CHOREO_SHAPES (this tree's
# shapes, unless the caller chose others), so a suite passes with the build
# folder anywhere (make BUILD=/tmp/b check). A suite that needs its own EXIT
# trap sets it after make_tmp and removes $tmp there itself.

root=$(cd "$(dirname "$0")/.." && pwd) || exit 2
CHOREO_SHAPES=${CHOREO_SHAPES:-$root/shapes}
export CHOREO_SHAPES
suite=$(basename "$0" .sh)
passed=0 failed=0 skipped=0

# use_choreo: $choreo as an absolute path (a bare name through PATH).
use_choreo() {
	case $choreo in
	/*) ;;
	*/*) choreo=$(pwd)/$choreo ;;
	*) choreo=$(command -v "$choreo") ;;
	esac
	if [ ! -x "$choreo" ]; then
		echo "$suite: $choreo is not an executable" >&2
		exit 2
	fi
}

# make_tmp: $tmp, removed when the suite exits; INT and TERM exit 130.
make_tmp() {
	tmp=$(mktemp -d "${TMPDIR:-/tmp}/choreo-$suite.XXXXXX") || exit 2
	trap 'rm -rf "$tmp"' EXIT
	trap 'exit 130' INT TERM
}

# selected CASE: CASE is one of the cases asked for by CHOREO_TEST.
selected() {
	[ -z "${CHOREO_TEST:-}" ] && return 0
	# shellcheck disable=SC2254 # the pattern is a pattern on purpose
	case $1 in $CHOREO_TEST) return 0 ;; esac
	return 1
}

# pass / fail WHAT [FILE [LINES]] / skip WHAT [WHY]: one check of a suite,
# counted; a failure shows the first LINES (20) lines of FILE under it.
pass() { passed=$((passed + 1)); }
fail() {
	echo "$suite: FAIL $1"
	[ -n "${2:-}" ] && sed 's/^/    /' "$2" | head -n "${3:-20}"
	failed=$((failed + 1))
}
skip() {
	echo "$suite: SKIP $1${2:+: $2}"
	skipped=$((skipped + 1))
}

# begin CASE / bad WHY / end: a case of several checks, which fails on its
# first bad (named once, each reason under it) and counts once at its end.
# A case that CHOREO_TEST leaves out is neither printed nor counted.
begin() {
	case_name=$1 case_ok=1
	selected "$1" || case_ok=-
}
bad() {
	[ "$case_ok" = - ] && return 0
	[ "$case_ok" = 1 ] && echo "$suite: FAIL $case_name"
	echo "    $1"
	case_ok=0
}
end() {
	case $case_ok in
	1) pass ;;
	0) failed=$((failed + 1)) ;;
	esac
}

# walking_bobby LIBRARY FRAMES REPEAT: on stdout, a choreography named run of
# one biped, bobby from the example library LIBRARY, walking REPEAT times over
# FRAMES frames, with one camera and one light.
walking_bobby() {
	cat <<EOF
choreography: run
library: [$1]
frames: $2
camera: {location: [0, 1.4, -6], look_at: [0, 1, 0]}
lights: [{location: [-6, 10, -8]}]
characters:
  - name: bobby
    figure: bobby
    path: {at: [0, 0, 0], heading: 90}
    scripts:
      bobby: [{action: walk, repeat: $3}]
EOF
}

# summary: the last line of a suite, and its status.
summary() {
	if [ "$skipped" = 0 ]; then
		echo "$suite: $passed passed, $failed failed"
	else
		echo "$suite: $passed passed, $failed failed, $skipped skipped"
	fi
	[ "$failed" = 0 ]
}
