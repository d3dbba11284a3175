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
# (choreo(1) "CHOREO IMPORT"; the big ones are written by tests/bad/generate_bvh.sh). Each
# line of tests/bad/cmdline.list, `NAME STATUS ARGS...`, is run the same way as
# `CHOREO -o OUTDIR ARGS...` and checked against tests/bad/cmdline/NAME.err
# with its own status (TMP in ARGS is this run's temporary folder, and the
# temporary folder in standard error is compared as TMP). A case that takes
# more than BAD_SLOW_MS milliseconds of CPU time (user and system, default
# 1000) fails too: bad input must be refused at once, never after a long
# parse. CPU time, not wall time, so that a loaded machine does not fail it;
# a hang is caught by a wall-clock guard of 10 s.
#
# CHOREO_TEST=PATTERN runs the cases whose NAME matches (`control` is the
# corpus's good choreography).
#
# To make a missing .err: run the case as above, then READ the message and
# check it (the file and the line:column of the mistake, plain words) before
# saving it:  cd tests/bad && CHOREO -o /tmp/x NAME.yaml 2>NAME.err
# The big cases (list_too_long, deep_nesting, name_10000_chars, the figures
# many_bones and deep_chain) are written by tests/bad/generate.sh.
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: tests/bad.sh CHOREO}
use_choreo
here=$(cd "$(dirname "$0")/bad" && pwd) || exit 2
slow_ms=${BAD_SLOW_MS:-1000}
make_tmp

# A guard against a hang, where timeout(1) exists.
if command -v timeout >/dev/null 2>&1; then guard="timeout 10"; else guard=; fi
# children_ms: $cpu_ms, the CPU time (user and system) of this shell's
# finished children in milliseconds: the second line of the shell's `times`
# ("0m1.250000s 0m0.5s"), run in this shell (in a pipe or $(...), `times`
# would count the children of a child).
children_ms() {
	times >"$tmp/times"
	cpu_ms=$(awk 'NR == 2 {
		t = 0
		for (i = 1; i <= 2; i++) { split($i, p, "m"); t += p[1] * 60 + p[2] }
		printf "%d\n", t * 1000 }' "$tmp/times")
}

# What is in tests/bad, to see that a case leaves no file behind.
snapshot() {
	(cd "$here" && find . -print | LC_ALL=C sort) >"$1"
}
snapshot "$tmp/before"

# run NAME EXPECTED_STATUS EXPECTED_ERR ARGS...: one case, from tests/bad.
run() {
	want=$2 err=$3
	selected "$1" || return 0
	begin "$1"
	shift 3
	out=$tmp/out.$case_name
	children_ms
	start=$cpu_ms
	(cd "$here" && exec $guard "$choreo" $subcommand -o "$out" "$@") \
		</dev/null >"$tmp/stdout" 2>"$tmp/stderr.raw"
	status=$?
	children_ms
	cpu=$((cpu_ms - start))
	sed "s#$tmp#TMP#g" "$tmp/stderr.raw" >"$tmp/stderr"
	if [ "$status" = 124 ] && [ -n "$guard" ]; then
		bad "did not finish in 10 s (a hang)"
	elif [ "$status" != "$want" ]; then
		bad "exit status $status, expected $want"
	fi
	if [ "$status" != 124 ] && [ "$cpu" -gt "$slow_ms" ]; then
		bad "took $cpu ms of CPU time, more than $slow_ms"
	fi
	if [ ! -f "$err" ]; then
		bad "${err#"$here"/} is missing: run the case, read its message, and save it:"
		echo "    cd tests/bad && CHOREO -o /tmp/x $* 2>${err#"$here"/}"
		sed 's/^/    | /' "$tmp/stderr"
	elif ! cmp -s "$err" "$tmp/stderr"; then
		bad "standard error differs from ${err#"$here"/}:"
		diff -u "$err" "$tmp/stderr" | sed 's/^/    /'
	fi
	if [ -s "$tmp/stdout" ]; then
		bad "wrote to standard output:"
		head -c 400 "$tmp/stdout" | sed 's/^/    | /'
		echo
	fi
	if [ -e "$out" ] || [ -L "$out" ]; then
		bad "created the output folder; nothing may be written from bad input:"
		(cd "$out" 2>/dev/null && find . -print | head -n 10 | sed 's/^/    /')
		rm -rf "$out"
	fi
	snapshot "$tmp/after"
	if ! cmp -s "$tmp/before" "$tmp/after"; then
		bad "left files behind in tests/bad:"
		diff "$tmp/before" "$tmp/after" | sed -n 's/^> /    /p'
		snapshot "$tmp/before"
	fi
	end
}

# The control: the corpus's library is good, so that each case fails for its
# own mistake only.
begin control
if (cd "$here/library" && $guard "$choreo" --check control.yaml) >"$tmp/stdout" 2>"$tmp/stderr"; then
	[ -s "$tmp/stderr" ] && bad "library/control.yaml printed on standard error:" && cat "$tmp/stderr"
else
	bad "library/control.yaml, a good choreography, does not load:"
	cat "$tmp/stderr"
fi
end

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
	selected "$name" || continue
	if [ ! -f "$here/$name.yaml" ] && [ ! -f "$here/$name.bvh" ]; then
		fail "$name: $name.err has no $name.yaml or $name.bvh"
	fi
done

for err in "$here"/cmdline/*.err; do
	name=$(basename "$err" .err)
	selected "$name" || continue
	if [ "$name" != file_name_not_a_name ] &&
		! grep -q "^$name " "$here/cmdline.list"; then
		fail "$name: cmdline/$name.err has no line in cmdline.list"
	fi
done

summary
