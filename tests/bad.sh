#!/bin/sh
# The bad-input corpus: every mistake a user makes gets exit status 1, one
# exact message (`FILE:LINE:COLUMN: error: ...`), and nothing written.
#
#   tests/bad.sh CHOREO
#
# Each tests/bad/NAME.yaml is run from inside tests/bad as
# `CHOREO -o OUTDIR NAME.yaml` (OUTDIR a path that does not exist yet) and must
# exit 1, print exactly tests/bad/NAME.err on standard error and nothing on
# standard output, create no OUTDIR, and leave tests/bad as it was. Each
# tests/bad/NAME.bvh is run the same way as `CHOREO import -o OUTDIR NAME.bvh`
# (SPEC 10; the big ones are written by tests/bad/generate_bvh.sh). Each line of
# tests/bad/cmdline.list, `NAME STATUS ARGS...`, is run the same way as
# `CHOREO -o OUTDIR ARGS...` and checked against tests/bad/cmdline/NAME.err
# with its own status (TMP in ARGS is this run's temporary folder, and the
# temporary folder in standard error is compared as TMP). A case that takes
# longer than BAD_SLOW_MS milliseconds (default 1000) fails too: bad input
# must be refused at once, never after a long parse.
#
# To make a missing .err: run the case as above, then READ the message and
# check it (the file and the line:column of the mistake, plain words) before
# saving it:  cd tests/bad && CHOREO -o /tmp/x NAME.yaml 2>NAME.err
# The big cases (list_too_long, deep_nesting, name_10000_chars, the figures
# many_bones and deep_chain) are written by tests/bad/generate.sh.
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: tests/bad.sh CHOREO}
use_choreo bad
here=$(cd "$(dirname "$0")/bad" && pwd) || exit 2
slow_ms=${BAD_SLOW_MS:-1000}
make_tmp bad
passed=0 failed=0

# A guard against a hang, where timeout(1) exists.
if command -v timeout >/dev/null 2>&1; then guard="timeout 10"; else guard=; fi
# Milliseconds since the epoch, where date(1) has %N; else no timing.
now_ms() {
	t=$(date +%s%N 2>/dev/null)
	case $t in *N | '') echo 0 ;; *) echo $((t / 1000000)) ;; esac
}

fail() {
	echo "bad: FAIL $case_name: $1"
	case_ok=0
}

# What is in tests/bad, to see that a case leaves no file behind.
snapshot() {
	(cd "$here" && find . -print | LC_ALL=C sort) >"$1"
}
snapshot "$tmp/before"

# run NAME EXPECTED_STATUS EXPECTED_ERR ARGS...: one case, from tests/bad.
run() {
	case_name=$1 want=$2 err=$3
	shift 3
	case_ok=1
	out=$tmp/out.$case_name
	start=$(now_ms)
	(cd "$here" && exec $guard "$choreo" $subcommand -o "$out" "$@") \
		</dev/null >"$tmp/stdout" 2>"$tmp/stderr.raw"
	status=$?
	end=$(now_ms)
	sed "s#$tmp#TMP#g" "$tmp/stderr.raw" >"$tmp/stderr"
	if [ "$status" = 124 ] && [ -n "$guard" ]; then
		fail "did not finish in 10 s (a hang)"
	elif [ "$status" != "$want" ]; then
		fail "exit status $status, expected $want"
	fi
	if [ "$status" != 124 ] && [ $((end - start)) -gt "$slow_ms" ]; then
		fail "took $((end - start)) ms, more than $slow_ms"
	fi
	if [ ! -f "$err" ]; then
		fail "${err#"$here"/} is missing: run the case, read its message, and save it:"
		echo "    cd tests/bad && CHOREO -o /tmp/x $* 2>${err#"$here"/}"
		sed 's/^/    | /' "$tmp/stderr"
	elif ! cmp -s "$err" "$tmp/stderr"; then
		fail "standard error differs from ${err#"$here"/}:"
		diff -u "$err" "$tmp/stderr" | sed 's/^/    /'
	fi
	if [ -s "$tmp/stdout" ]; then
		fail "wrote to standard output:"
		head -c 400 "$tmp/stdout" | sed 's/^/    | /'
		echo
	fi
	if [ -e "$out" ] || [ -L "$out" ]; then
		fail "created the output folder; nothing may be written from bad input:"
		(cd "$out" 2>/dev/null && find . -print | head -n 10 | sed 's/^/    /')
		rm -rf "$out"
	fi
	snapshot "$tmp/after"
	if ! cmp -s "$tmp/before" "$tmp/after"; then
		fail "left files behind in tests/bad:"
		diff "$tmp/before" "$tmp/after" | sed -n 's/^> /    /p'
		snapshot "$tmp/before"
	fi
	if [ $case_ok = 1 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
}

# The control: the corpus's library is good, so that each case fails for its
# own mistake only.
case_name=control case_ok=1
if (cd "$here/library" && $guard "$choreo" --check control.yaml) >"$tmp/stdout" 2>"$tmp/stderr"; then
	[ -s "$tmp/stderr" ] && fail "library/control.yaml printed on standard error:" && cat "$tmp/stderr"
else
	fail "library/control.yaml, a good choreography, does not load:"
	cat "$tmp/stderr"
fi
if [ $case_ok = 1 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi

subcommand=
for yaml in "$here"/*.yaml; do
	name=$(basename "$yaml" .yaml)
	run "$name" 1 "$here/$name.err" "$name.yaml"
done

subcommand=import
for bvh in "$here"/*.bvh; do
	name=$(basename "$bvh" .bvh)
	run "$name" 1 "$here/$name.err" "$name.bvh"
done
subcommand=

# A choreography file past 64 MiB, made here (sparse) rather than committed.
dd if=/dev/null of="$tmp/too_large.yaml" bs=1 count=0 seek=67108865 2>/dev/null

while read -r name want args; do
	case $name in '' | '#'*) continue ;; esac
	set -f # the arguments are words on purpose, never patterns
	# shellcheck disable=SC2046
	set -- $(echo "$args" | sed "s#TMP#$tmp#g")
	set +f
	run "$name" "$want" "$here/cmdline/$name.err" "$@"
done <"$here/cmdline.list"

# A choreography without `choreography:` is named after its file, and that name
# goes into the scene's comment lines: a file name with a newline must not
# smuggle a POV-Ray directive into the scene.
mkdir "$tmp/named"
nl='
'
evil="$tmp/named/evil${nl}#declare Evil = 1;.yaml"
printf 'library: [%s/library]\ncamera: {location: [0, 1, -4], look_at: [0, 1, 0]}\n' \
	"$here" >"$evil"
run file_name_not_a_name 1 "$here/cmdline/file_name_not_a_name.err" "$evil"

# Every expected message has its case.
for err in "$here"/*.err; do
	name=$(basename "$err" .err)
	if [ ! -f "$here/$name.yaml" ] && [ ! -f "$here/$name.bvh" ]; then
		echo "bad: FAIL $name: $name.err has no $name.yaml or $name.bvh"
		failed=$((failed + 1))
	fi
done

for err in "$here"/cmdline/*.err; do
	name=$(basename "$err" .err)
	if [ "$name" != file_name_not_a_name ] &&
		! grep -q "^$name " "$here/cmdline.list"; then
		echo "bad: FAIL $name: cmdline/$name.err has no line in cmdline.list"
		failed=$((failed + 1))
	fi
done

echo "bad: $passed passed, $failed failed"
[ "$failed" = 0 ]
