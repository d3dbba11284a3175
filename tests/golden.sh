#!/bin/sh
# Golden tests, the git t4013 way: each case of tests/golden.list is a command
# line and an expected file in golden/, compared with `diff -u`.
#   tests/golden.sh CHOREO            compare
#   tests/golden.sh --update CHOREO   rewrite golden/ (read the diff afterwards)
# CHOREO_TEST=PATTERN runs the cases whose expected file's name matches (and
# `twice:EXAMPLE` for the examples written twice: `twice:walk`).
update=0
if [ "$1" = "--update" ]; then update=1; shift; fi
. "$(dirname "$0")/lib.sh" # CHOREO_SHAPES: this tree's, wherever choreo was built
choreo=${1:?usage: golden.sh [--update] CHOREO}
make_tmp
while read -r name args; do
	case "$name" in ''|'#'*) continue ;; esac
	selected "$name" || continue
	# shellcheck disable=SC2086 # the arguments are words on purpose
	if ! "$choreo" $args >"$tmp/out" 2>"$tmp/err"; then
		fail "$name: choreo $args failed:" "$tmp/err"
		continue
	fi
	if [ $update = 1 ]; then
		cp "$tmp/out" "golden/$name"; continue
	fi
	if [ ! -f "golden/$name" ]; then
		fail "$name: golden/$name is missing; run 'make golden' and read it"
	elif diff -u "golden/$name" "$tmp/out" >"$tmp/diff"; then
		pass
	else
		fail "$name: output differs from golden/$name:" "$tmp/diff" 40
	fi
done < tests/golden.list
[ $update = 1 ] && { echo "golden: rewrote golden/; read 'git diff golden' before committing"; exit $failed; }
# The same input gives the same bytes: every frame of every example, twice.
for c in choreos/*.yaml; do
	selected "twice:$(basename "$c" .yaml)" || continue
	if ! "$choreo" -q -o "$tmp/a" "$c" 2>"$tmp/err" || ! "$choreo" -q -o "$tmp/b" "$c" 2>"$tmp/err"; then
		fail "twice:$c: choreo -o DIR $c failed:" "$tmp/err"
	elif diff -r "$tmp/a" "$tmp/b" >/dev/null; then
		pass
	else
		fail "twice:$c: two runs differ"
	fi
	rm -rf "$tmp/a" "$tmp/b"
done
summary
