# tests/lib.sh: the preamble every shell suite sources first (as git's
# t/test-lib.sh), so that each suite starts the same way:
#
#   . "$(dirname "$0")/lib.sh"
#   choreo=${1:?usage: tests/NAME.sh CHOREO}
#   use_choreo NAME          # $choreo made absolute; exit 2 unless executable
#   make_tmp NAME            # $tmp: a fresh folder, removed on exit
#   ...  fail "what went wrong"  /  passed=$((passed + 1))  ...
#   summary NAME             # "NAME: P passed, F failed", status 1 on a failure
#
# It also sets $root (the source tree) and exports CHOREO_SHAPES (this tree's
# shapes, unless the caller chose others), so a suite passes with the build
# folder anywhere (make BUILD=/tmp/b check). A suite that needs its own EXIT
# trap sets it after make_tmp and removes $tmp there itself.

root=$(cd "$(dirname "$0")/.." && pwd) || exit 2
CHOREO_SHAPES=${CHOREO_SHAPES:-$root/shapes}
export CHOREO_SHAPES
passed=0 failed=0

# use_choreo NAME: $choreo as an absolute path (a bare name through PATH).
use_choreo() {
	case $choreo in
	/*) ;;
	*/*) choreo=$(pwd)/$choreo ;;
	*) choreo=$(command -v "$choreo") ;;
	esac
	if [ ! -x "$choreo" ]; then
		echo "$1: $choreo is not an executable" >&2
		exit 2
	fi
}

# make_tmp NAME: $tmp, removed when the suite exits; INT and TERM exit 130.
make_tmp() {
	tmp=$(mktemp -d "${TMPDIR:-/tmp}/choreo-$1.XXXXXX") || exit 2
	trap 'rm -rf "$tmp"' EXIT
	trap 'exit 130' INT TERM
}

# summary NAME: the last line of a suite, and its status.
summary() {
	echo "$1: $passed passed, $failed failed"
	[ "$failed" = 0 ]
}
