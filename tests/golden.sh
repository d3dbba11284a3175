#!/bin/sh
# Golden tests, the git t4013 way: each case of tests/golden.list is a command
# line and an expected file in golden/, compared with `diff -u`.
#   tests/golden.sh CHOREO            compare
#   tests/golden.sh --update CHOREO   rewrite golden/ (read the diff afterwards)
update=0
if [ "$1" = "--update" ]; then update=1; shift; fi
. "$(dirname "$0")/lib.sh" # CHOREO_SHAPES: this tree's, wherever choreo was built
choreo=${1:?usage: golden.sh [--update] CHOREO}
make_tmp golden
while read -r name args; do
	case "$name" in ''|'#'*) continue ;; esac
	# @FILE first: choreo writes into a folder of its own, and FILE of it is
	# the output (a sample of a frame under motion blur, which no option
	# prints).
	file=""
	case $args in @*) file=${args%% *} file=${file#@} args=${args#* } ;; esac
	rm -rf "$tmp/folder"
	# shellcheck disable=SC2086 # the arguments are words on purpose
	if [ -n "$file" ]; then
		"$choreo" -q -o "$tmp/folder" $args >"$tmp/out" 2>"$tmp/err" &&
			cp "$tmp/folder/$file" "$tmp/out" 2>>"$tmp/err"
	else
		"$choreo" $args >"$tmp/out" 2>"$tmp/err"
	fi || {
		echo "golden: FAIL $name: choreo $args failed:"; cat "$tmp/err"
		failed=$((failed + 1)); continue
	}
	if [ $update = 1 ]; then
		cp "$tmp/out" "golden/$name"; continue
	fi
	if [ ! -f "golden/$name" ]; then
		echo "golden: FAIL $name: golden/$name is missing; run 'make golden' and read it"
		failed=$((failed + 1))
	elif diff -u "golden/$name" "$tmp/out" >"$tmp/diff"; then
		passed=$((passed + 1))
	else
		echo "golden: FAIL $name: output differs from golden/$name:"
		head -n 40 "$tmp/diff"
		failed=$((failed + 1))
	fi
done < tests/golden.list
[ $update = 1 ] && { echo "golden: rewrote golden/; read 'git diff golden' before committing"; exit $failed; }
# The same input gives the same bytes: every frame of every example, twice.
for c in choreos/*.yaml; do
	"$choreo" -q -o "$tmp/a" "$c" && "$choreo" -q -o "$tmp/b" "$c" || { failed=$((failed + 1)); continue; }
	if diff -r "$tmp/a" "$tmp/b" >/dev/null; then passed=$((passed + 1)); else
		echo "golden: FAIL two runs of $c differ"; failed=$((failed + 1)); fi
	rm -rf "$tmp/a" "$tmp/b"
done
echo "golden: $passed passed, $failed failed"
[ $failed = 0 ]
