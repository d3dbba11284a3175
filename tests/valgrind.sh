#!/bin/bash
# Memory: valgrind's memcheck over choreo on every example
# (--check, --info, --poses -f 0-10, --stdout, a full write) and on inputs
# that fail (bad files from tests/bad, run from inside tests/bad, a bad
# command line, output that cannot be written): no error, no leak, no file
# descriptor left open, and the usual exit status.
#
#   tests/valgrind.sh CHOREO      (a plain build: not the ASan one)
#
# Needs valgrind (tests/deps.sh installs it).
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: tests/valgrind.sh CHOREO}
use_choreo valgrind
cd "$root" || exit 2
export CHOREO_SHAPES=${CHOREO_SHAPES:-$root/shapes}
export LC_ALL=C
if ! command -v valgrind >/dev/null 2>&1; then
	echo "valgrind: FAIL valgrind is not installed (tests/deps.sh installs it)"
	echo "valgrind: 0 passed, 1 failed"
	exit 1
fi
make_tmp valgrind
if command -v timeout >/dev/null 2>&1; then guard="timeout 120"; else guard=; fi

# vg NAME STATUS DIR STDOUT ARGS...: choreo ARGS under memcheck, from DIR,
# standard output to STDOUT; must exit STATUS with a clean report.
vg() {
	local name=$1 want=$2 dir=$3 stdout=$4 log=$tmp/$n.log st why=
	shift 4
	n=$((n + 1))
	(cd "$dir" && exec $guard valgrind --leak-check=full --errors-for-leak-kinds=all \
		--error-exitcode=99 --track-fds=yes --log-file="$log" "$choreo" "$@") \
		</dev/null >"$stdout" 2>"$tmp/stderr"
	st=$?
	if [ $st = 99 ]; then
		why="valgrind found errors (status 99)"
	elif [ $st != "$want" ]; then
		why="exit status $st, expected $want"
	fi
	grep -q "ERROR SUMMARY: 0 errors" "$log" || why="${why:+$why; }not 'ERROR SUMMARY: 0 errors'"
	if ! grep -q "All heap blocks were freed -- no leaks are possible" "$log"; then
		grep -q "definitely lost: 0 bytes in 0 blocks" "$log" || why="${why:+$why; }memory definitely lost"
		grep -q "indirectly lost: 0 bytes in 0 blocks" "$log" || why="${why:+$why; }memory indirectly lost"
		grep -q "possibly lost: 0 bytes in 0 blocks" "$log" || why="${why:+$why; }memory possibly lost"
	fi
	# Descriptors open at exit that choreo opened itself (not inherited).
	local fds
	fds=$(awk '/Open (file )?descriptor [0-9]+:/ { d = $0; sub(/^==[0-9]+== +/, "", d); getline nx;
		if (nx !~ /inherited from parent/) print d }' "$log")
	[ -z "$fds" ] || why="${why:+$why; }$(echo "$fds" | wc -l) descriptors left open at exit: $(echo "$fds" | head -n 3 | sed 's/^Open \(file \)\?descriptor //' | tr '\n' ' ')..."
	if [ -n "$why" ]; then
		echo "valgrind: FAIL $name: $why"
		echo "    choreo $*  (from ${dir#"$root"/})"
		grep -E '^==[0-9]+== ' "$log" | sed -n '/Command:/,$p' | head -n 40 | sed 's/^/    /'
		sed 's/^/    stderr| /' "$tmp/stderr" | head -n 5
		failed=$((failed + 1))
	else
		passed=$((passed + 1))
	fi
}
n=0

for c in choreos/*.yaml; do
	name=$(basename "$c" .yaml)
	vg "$name --check" 0 "$root" /dev/null --check "$c"
	vg "$name --info" 0 "$root" /dev/null --info "$c"
	vg "$name --poses -f 0-10" 0 "$root" /dev/null --poses -f 0-10 "$c"
	vg "$name --no-substitute --poses -f 0-10" 0 "$root" /dev/null --no-substitute --poses -f 0-10 "$c"
	vg "$name --stdout -f 0" 0 "$root" "$tmp/stdout.pov" --stdout -f 0 "$c"
	vg "$name full write" 0 "$root" /dev/null -q -o "$tmp/out/$name" "$c"
	frames=$(ls "$tmp/out/$name" 2>/dev/null | grep -c "^${name}_[0-9]*\.pov$")
	last=$("$choreo" --info "$c" | sed -n 's/^ *"frames": *\([0-9]*\).*/\1/p' | head -n 1)
	if [ -n "$last" ] && [ "$frames" != "$last" ]; then
		echo "valgrind: FAIL $name full write: $frames frames written, --info says $last"
		failed=$((failed + 1))
	fi
done

# Bad input, from inside tests/bad as tests/bad.sh runs it: status 1.
for b in library_syntax_error unknown_key_colour unknown_figure_junk class_mismatch \
	substitution_cycle billion_laughs recursive_alias deep_nesting too_many_bones \
	chain_too_deep nan huge_1e999 name_with_nul invalid_utf8 merge_key include_missing \
	duplicate_key role_not_covered two_documents; do
	if [ -f "tests/bad/$b.yaml" ]; then
		vg "bad/$b" 1 "$root/tests/bad" /dev/null -o "$tmp/never" "$b.yaml"
	else
		echo "valgrind: FAIL bad/$b: tests/bad/$b.yaml is missing"
		failed=$((failed + 1))
	fi
done
# choreo import: CMU 131_01 as published and in place, and bad BVH files.
vg "import 131_01" 0 "$root" /dev/null import -o "$tmp/mocap" --scale 0.0564444 choreos/mocap/131_01.bvh
vg "import 131_01 --in-place" 0 "$root" /dev/null import -o "$tmp/mocap" --force --in-place choreos/mocap/131_01.bvh
for b in bvh_truncated_row bvh_unknown_word bvh_too_many_bones bvh_binary bvh_empty bvh_nan; do
	vg "bad/$b" 1 "$root/tests/bad" /dev/null import -o "$tmp/never" "$b.bvh"
done
# A bad command line, after loading and before it: status 2.
vg "frame past the end" 2 "$root" /dev/null -f 999 --poses choreos/arm.yaml
vg "bad frame list" 2 "$root" /dev/null -f 5-1 --poses choreos/arm.yaml
vg "--stdout with two frames" 2 "$root" /dev/null --stdout -f 1,2 choreos/arm.yaml
# Output that cannot be written: status 3.
echo "a file" >"$tmp/plain"
vg "-o a regular file" 3 "$root" /dev/null -q -o "$tmp/plain" choreos/arm.yaml
if [ -c /dev/full ]; then
	vg "--poses into /dev/full" 3 "$root" /dev/full --poses choreos/walk.yaml
fi

summary
