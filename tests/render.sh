#!/bin/bash
# End-to-end tests of tools/choreo-render on the tiny choreography of
# tests/render/ (8 frames at 64x48): a local render, a resume after a killed
# render, a failing frame, the demo's video, GIF and contact sheet, and the
# farm for real: an ssh server on loopback (its own config, host key and a key
# made for the test) and two "hosts" (127.0.0.1 and 127.0.0.2) that render the
# frames and send them back, also the samples of blurred frames (motion blur).
#
#   tests/render.sh CHOREO
#
# Installs openssh-server and rsync when missing (as root, or through sudo);
# the farm tests skip, saying why, only where sshd cannot be installed or
# started. Ends with the line `render: N passed, M failed[, K skipped]`.
. "$(dirname "$0")/lib.sh"
set -u
choreo=${1:?usage: render.sh CHOREO}
case $choreo in /*) ;; *) choreo=$PWD/$choreo ;; esac
root=$(cd "$(dirname "$0")/.." && pwd)
render=$root/tools/choreo-render
tiny=$root/tests/render/tiny.yaml
broken=$root/tests/render/broken.yaml
tmp=$(mktemp -d /tmp/choreo-render-test.XXXXXX) || exit 1
sshd_pid=""
cleanup() {
	[ -n "$sshd_pid" ] && kill "$sshd_pid" 2>/dev/null
	rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
export CHOREO=$choreo
passed=0 failed=0 skipped=0
pass() { passed=$((passed + 1)); }
fail() { echo "render: FAIL $*"; failed=$((failed + 1)); }
skip() { echo "render: SKIP $*"; skipped=$((skipped + 1)); }
check() { # NAME COMMAND...: pass when the command succeeds
	local what=$1
	shift
	if "$@"; then pass; else fail "$what"; fi
}

# A whole PNG of W x H, by choreo-render's own check (the signature, the size
# in IHDR, IEND at the end), and ImageMagick reads it so.
. "$root/tools/choreo-render-png.sh"
png_ok() { # FILE W H
	png_whole "$1" "$2" "$3" && [ "$(identify -format '%m %wx%h' "$1" 2>/dev/null)" = "PNG $2x$3" ]
}
all_pngs() { # DIR NAME COUNT W H: frames 0..COUNT-1 all there and complete
	local f
	for f in $(seq 0 $(($3 - 1))); do
		png_ok "$(printf '%s/%s_%04d.png' "$1" "$2" "$f")" "$4" "$5" || return 1
	done
}
# The POV-Ray processes that run in DIR (choreo-render's run in the folder of
# the scenes), whoever else renders on this machine.
povray_in() { # DIR
	local p
	for p in $(pgrep -x povray 2>/dev/null); do
		[ "$(readlink "/proc/$p/cwd" 2>/dev/null)" != "$1" ] || echo "$p"
	done
}
count_pngs() { ls "$1" 2>/dev/null | grep -c '^[a-z]*_[0-9]*\.png$'; }
mtimes() { (cd "$1" && stat -c '%n %Y %s' ./*.png 2>/dev/null); }

# ---- local ------------------------------------------------------------------

out=$tmp/local
if "$render" -o "$out" "$tiny" >"$tmp/local.log" 2>&1; then pass; else
	fail "a local render exited with $?:"; tail -n 5 "$tmp/local.log"; fi
check "a local render makes every frame a complete 64x48 PNG" all_pngs "$out/png" tiny 8 64 48
# What a render may leave beside its PNGs: their stamps and the folder's lock.
leftovers_in() { find "$1" -mindepth 1 -maxdepth 1 -name '.*' ! -name '.*.stamp' ! -name .lock; }
check "a local render leaves no temporary file beside the PNGs" test -z "$(leftovers_in "$out/png")"
check "a local render shows progress (frames done of total)" grep -q '8/8 frames' "$tmp/local.log"

# --joblog here: GNU parallel's format, one line a batch, every status 0, and
# the batches' frames are every frame once.
"$render" -q -j 2 --force --joblog "$tmp/local.joblog" -o "$out" "$tiny" 2>/dev/null
check "a local --joblog has GNU parallel's header" \
	test "$(head -n 1 "$tmp/local.joblog")" = "$(printf 'Seq\tHost\tStarttime\tJobRuntime\tSend\tReceive\tExitval\tSignal\tCommand')"
check "a local --joblog has a line a batch, each on ':' with status 0 (-j 2: two)" \
	test "$(sed 1d "$tmp/local.joblog" | awk -F '\t' '$2 == ":" && $7 == 0 && $8 == 0' | wc -l)" = 2
check "the batches of the job log are every frame once" \
	test "$(sed 1d "$tmp/local.joblog" | cut -f 9 | sed 's/^choreo-render-job //' | tr '/' '\n' | sort | tr '\n' ' ')" = \
	"tiny_0000 tiny_0001 tiny_0002 tiny_0003 tiny_0004 tiny_0005 tiny_0006 tiny_0007 "
check "a forced render makes every frame again, complete" all_pngs "$out/png" tiny 8 64 48
check "no POV-Ray is left once choreo-render is done (the last frame's run is ended early)" \
	test -z "$(povray_in "$out")"

# Here GNU parallel is not used: a parallel that fails, first on the PATH.
mkdir -p "$tmp/noparallel"
printf '#!/bin/sh\ntouch "%s/noparallel/called"\nexit 1\n' "$tmp" >"$tmp/noparallel/parallel"
chmod +x "$tmp/noparallel/parallel"
PATH=$tmp/noparallel:$PATH "$render" -q -f 0-2 -o "$tmp/noparallel/out" "$tiny" 2>/dev/null
check "a local render needs no GNU parallel (status $?)" \
	eval '[ ! -e "$tmp/noparallel/called" ] && [ "$(count_pngs "$tmp/noparallel/out/png")" = 3 ]'

before=$(mtimes "$out/png")
"$render" -o "$out" "$tiny" >"$tmp/again.log" 2>&1
check "a second render exits 0" test $? = 0
check "a second render renders nothing" grep -q 'all 8 frames already rendered' "$tmp/again.log"
check "a second render leaves the PNGs alone" test "$before" = "$(mtimes "$out/png")"

# ---- POV-Ray's own way: NAME.ini and the master scene ----------------------

same_pixels() { # A B
	[ "$(compare -metric AE "$1" "$2" null: 2>&1)" = 0 ]
}
# choreo wrote tiny.ini and tiny.pov beside the frames: POV-Ray's animation
# loop renders a slice of them, frame for frame the pixels of choreo-render.
(cd "$out" && povray tiny.ini +SF2 +EF4 >"$tmp/ini.log" 2>&1)
check "povray tiny.ini +SF2 +EF4 renders frames 2 to 4 as POV-Ray names them" \
	test "$(cd "$out" && ls tiny[0-9].png | tr '\n' ' ')" = "tiny2.png tiny3.png tiny4.png "
check "POV-Ray's animation has choreo-render's pixels, frame for frame" eval \
	'for f in 2 3 4; do same_pixels "$out/tiny$f.png" "$out/png/tiny_000$f.png" || exit 1; done'
"$CHOREO" -q -f 1-7/3 -o "$tmp/stepped" "$tiny" && (cd "$tmp/stepped" && povray tiny.ini >/dev/null 2>&1)
check "frames written by -f 1-7/3: the ini renders exactly those, by their numbers" eval \
	'[ "$(cd "$tmp/stepped" && ls tiny[0-9].png | tr "\n" " ")" = "tiny1.png tiny4.png tiny7.png " ] &&
	 same_pixels "$tmp/stepped/tiny7.png" "$out/png/tiny_0007.png"'
"$CHOREO" -q -f 6,0,1 -o "$tmp/uneven" "$tiny" && (cd "$tmp/uneven" && povray tiny.ini >/dev/null 2>&1)
check "frames not evenly spaced (-f 6,0,1): POV-Ray's frames 1 to 3 are frames 0, 1 and 6" eval \
	'same_pixels "$tmp/uneven/tiny1.png" "$out/png/tiny_0000.png" && same_pixels "$tmp/uneven/tiny3.png" "$out/png/tiny_0006.png"'
# --inline: a frame that needs no other file, as the farm sends it.
mkdir -p "$tmp/inline/alone"
"$CHOREO" -q --inline -f 5 -o "$tmp/inline" "$tiny" && cp "$tmp/inline/tiny_0005.pov" "$tmp/inline/alone/"
(cd "$tmp/inline/alone" && povray +Itiny_0005.pov +W64 +H48 +A0.3 +AM2 -D >/dev/null 2>&1)
check "a frame written with --inline renders alone, with the pixels of the frame and its includes" \
	same_pixels "$tmp/inline/alone/tiny_0005.png" "$out/png/tiny_0005.png"

"$render" -q -o "$tmp/slice" -f 1-7/3,0 -s 32x24 -Q draft "$tiny" 2>"$tmp/slice.log"
check "--frames 1-7/3,0 --size 32x24 exits 0" test $? = 0
check "--frames renders exactly the frames of the slice" \
	test "$(ls "$tmp/slice/png" | grep '\.png$' | tr '\n' ' ')" = "tiny_0000.png tiny_0001.png tiny_0004.png tiny_0007.png "
check "--size renders at that size" png_ok "$tmp/slice/png/tiny_0004.png" 32 24

"$render" -q -o "$tmp/slice" -f 4 -s 48x36 "$tiny" 2>/dev/null
check "a frame rendered at another size is rendered again" png_ok "$tmp/slice/png/tiny_0004.png" 48 36
# A whole PNG of another size under the frame's name, its stamp left as it
# was: its header says it is not this render's, and the frame renders again.
cp "$tmp/slice/png/tiny_0001.png" "$tmp/slice/png/tiny_0004.png"
"$render" -q -o "$tmp/slice" -f 4 -s 48x36 "$tiny" 2>/dev/null
check "a PNG of another size beside a matching stamp is rendered again" png_ok "$tmp/slice/png/tiny_0004.png" 48 36
check "a resume leaves no file of its own beside the PNGs" test -z "$(leftovers_in "$tmp/slice/png")"

"$render" -q -o "$tmp/with space/out" -f 2 -s 016x012 "$tiny" 2>"$tmp/space.log"
check "an output folder with a space, a size with leading zeros (status $?)" \
	png_ok "$tmp/with space/out/png/tiny_0002.png" 16 12
"$render" -f '' "$tiny" 2>/dev/null
check "an empty frame list is status 2, not every frame" test $? = 2
"$render" --povray-opts '+W99' "$tiny" 2>/dev/null
check "a size in --povray-opts is status 2 (-s gives the size)" test $? = 2

"$render" --frames 9 -o "$tmp/slice" "$tiny" 2>"$tmp/past.log"
status=$?
check "a frame past the last is refused (choreo's status 2, its message)" \
	eval 'test $status = 2 && grep -q "past the last frame" "$tmp/past.log"'
"$render" --no-such-option "$tiny" 2>/dev/null
check "an unknown option is status 2" test $? = 2
"$render" -j 0 "$tiny" 2>/dev/null
check "-j 0 is status 2" test $? = 2
"$render" "$tmp/nothing.yaml" 2>/dev/null
check "a choreography that does not exist is status 1 (choreo's)" test $? = 1

# ---- resume -----------------------------------------------------------------

# A render killed (SIGKILL, the whole process group) after its first frame:
# what is there is complete, and the rerun renders only the rest. With one
# job slot the 8 frames are one batch, one POV-Ray run: its job, in a process
# group of its own, sees the process that started it gone and stops POV-Ray.
out=$tmp/killed
set -m
"$render" -q -j 1 -s 480x360 -o "$out" "$tiny" 2>/dev/null &
pid=$!
set +m
for _ in $(seq 1 300); do
	[ "$(count_pngs "$out/png")" -ge 1 ] && break
	sleep 0.1
done
# (bash reports the killed job on its standard error: not a failure here)
{ kill -KILL -- -"$pid"; wait "$pid"; } 2>/dev/null
# The job's POV-Ray, in a process group of its own, is stopped by the
# job; it holds the folder's lock until then.
flock -w 60 "$out/png/.lock" true
done_before=$(count_pngs "$out/png")
check "the killed render had rendered some frames but not all ($done_before)" \
	test "$done_before" -ge 1 -a "$done_before" -lt 8
complete=yes
for png in "$out"/png/tiny_*.png; do png_ok "$png" 480 360 || complete=no; done
check "every PNG left by a killed render is complete" test $complete = yes
# A half-written PNG under a frame's name, as another program could leave it.
victim=$(for f in 7 6 5 4; do [ -e "$out/png/tiny_000$f.png" ] || { echo $f; break; }; done)
head -c 200 "$out/png/tiny_0000.png" >"$out/png/tiny_000$victim.png"
left=$((8 - done_before))
before=$(mtimes "$out/png" | grep -v "tiny_000$victim")
"$render" -j 1 -s 480x360 -o "$out" "$tiny" >"$tmp/resume.log" 2>&1
check "the resumed render exits 0" test $? = 0
check "the resumed render renders only the $left missing frames" \
	grep -q "rendering $left frames of tiny.*$done_before already rendered" "$tmp/resume.log"
after=$(mtimes "$out/png")
kept=yes
while read -r line; do
	printf '%s\n' "$after" | grep -qxF "$line" || kept=no
done <<<"$before"
check "the resumed render leaves the finished frames alone" test $kept = yes
check "after the resume every frame is complete" all_pngs "$out/png" tiny 8 480 360
check "the half-written PNG was rendered again" png_ok "$out/png/tiny_000$victim.png" 480 360

# SIGTERM: choreo-render stops its jobs, says so, and exits 143.
out=$tmp/stopped
"$render" -j 1 -s 320x240 -o "$out" "$tiny" >"$tmp/term.log" 2>&1 &
pid=$!
for _ in $(seq 1 300); do
	[ "$(count_pngs "$out/png")" -ge 2 ] && break
	sleep 0.1
done
kill -TERM "$pid"
wait "$pid"
status=$?
check "SIGTERM stops the render with status 143 (got $status)" test $status = 143
check "SIGTERM says how to go on" grep -q 'run again' "$tmp/term.log"
sleep 0.5
check "SIGTERM leaves no POV-Ray running in the folder" \
	test -z "$(povray_in "$out")"
check "SIGTERM leaves no job's file beside the PNGs ($(leftovers_in "$out/png" | tr '\n' ' '))" \
	test -z "$(leftovers_in "$out/png")"
"$render" -q -j 1 -s 320x240 -o "$out" "$tiny" 2>/dev/null
check "the render stopped by SIGTERM resumes to every frame" all_pngs "$out/png" tiny 8 320 240

# ---- a flaky POV-Ray --------------------------------------------------------

# POV-Ray 3.7 waits 2 to 3 s of wall time for its worker thread to start, then
# gives up with "Timed out waiting for worker thread startup" and status 1,
# before it reads the scene: on a loaded machine that fails a frame now and
# then. tests/render/flaky-povray fails the way a loaded machine makes it fail,
# on the calls for the frames chosen, and then runs the real POV-Ray.
mkdir -p "$tmp/flaky/bin" "$tmp/flaky/calls"
ln -s "$root/tests/render/flaky-povray" "$tmp/flaky/bin/povray"
FLAKY_POVRAY=$(command -v povray)
export FLAKY_POVRAY FLAKY_DIR=$tmp/flaky/calls FLAKY_FAILS=""
flaky() { PATH=$tmp/flaky/bin:$PATH "$@"; }
calls() { cat "$FLAKY_DIR/$1.calls" 2>/dev/null || echo 0; }

# ---- a failing frame --------------------------------------------------------

out=$tmp/broken
flaky "$render" -o "$out" "$broken" >"$tmp/broken.log" 2>&1
status=$?
check "a frame POV-Ray cannot render makes the status 1 (got $status)" test $status = 1
check "the failure names the frame and gives POV-Ray's message" \
	grep -q '^choreo-render: frame 3 (broken_0003.pov) failed.*frame 3 is broken on purpose' "$tmp/broken.log"
check "the last line lists the frames not rendered" \
	eval 'tail -n 1 "$tmp/broken.log" | grep -q "1 of 8 frames not rendered: 3$"'
check "the other frames rendered" eval '[ "$(count_pngs "$out/png")" = 7 ] && [ ! -e "$out/png/broken_0003.png" ]'
# (Once, or twice when POV-Ray on a loaded machine ended its first run before
# it printed the parse error: a run is tried again only without one.)
check "a frame that fails with a message about the scene is not tried again ($(calls broken_0003.pov) runs)" \
	test "$(calls broken_0003.pov)" -lt 3

# One job slot: the frames go in batches of 4, each one POV-Ray run over a
# master scene; frame 3 fails inside the first, and the frames after it
# still render.
"$render" -j 1 -o "$tmp/batched" "$broken" >"$tmp/batched.log" 2>&1
status=$?
check "in batches, the failing frame is named with POV-Ray's message (status $status)" eval \
	'[ $status = 1 ] && grep -q "^choreo-render: frame 3 (broken_0003.pov) failed on .*frame 3 is broken on purpose" "$tmp/batched.log"'
check "in batches, every other frame rendered, with the pixels of a frame rendered alone" eval \
	'[ "$(count_pngs "$tmp/batched/png")" = 7 ] && same_pixels "$tmp/batched/png/broken_0002.png" "$out/png/broken_0002.png" &&
	 same_pixels "$tmp/batched/png/broken_0007.png" "$out/png/broken_0007.png"'
check "a batch leaves no file of its own beside the frames or the PNGs" eval \
	'[ -z "$(ls -A "$tmp/batched" | grep "^\.")" ] && [ -z "$(leftovers_in "$tmp/batched/png")" ]'

# A frame whose POV-Ray fails three times without a word about the scene.
FLAKY_FAILS="tiny_0001.pov=3,timeout" flaky "$render" -f 1 -o "$tmp/flaky/out" "$tiny" >"$tmp/flaky3.log" 2>&1
status=$?
check "a frame that fails three times without a scene message fails (status $status)" test $status = 1
check "it was run three times, tried again twice ($(calls tiny_0001.pov) runs)" test "$(calls tiny_0001.pov)" = 3
check "each retry is said on standard error" \
	eval '[ "$(grep -c "^choreo-render: frame 1 (tiny_0001.pov) on .*: POV-Ray exited with status 1: Timed out waiting for worker thread startup; trying again ([12] of 2)$" "$tmp/flaky3.log")" = 2 ]'
check "the failure gives POV-Ray's last words" \
	grep -q '^choreo-render: frame 1 (tiny_0001.pov) failed on .*: POV-Ray exited with status 1: Timed out waiting for worker thread startup$' "$tmp/flaky3.log"

# A batch whose POV-Ray crashes after two frames, its log empty: the first
# frame is kept (POV-Ray began the next one), the second, not known to be
# done, is tried again with the rest, and the batch's first frame is not
# rendered again.
rm -f "$FLAKY_DIR"/*
FLAKY_FAILS="tiny_0000.pov=1,crash" flaky "$render" -j 1 -f 0-3 -o "$tmp/crash" "$tiny" >"$tmp/crash.log" 2>&1
status=$?
check "a batch whose POV-Ray crashed ends with every frame (status $status)" \
	eval 'test $status = 0 && all_pngs "$tmp/crash/png" tiny 4 64 48'
check "the retry starts at the frame after the one POV-Ray went past" \
	grep -q "^choreo-render: frame 1 (tiny_0001.pov) on .*: POV-Ray was killed by signal 11; trying again (1 of 2)$" "$tmp/crash.log"
check "the crashed batch's first frame was rendered once ($(calls tiny_0000.pov) runs began with it)" \
	test "$(calls tiny_0000.pov) $(calls tiny_0001.pov)" = "1 1"

# ---- what choreo-render refuses, deletes and takes --------------------------

# A copy of the tiny choreography under another name, its library found.
tiny_as() { # FOLDER NAME.yaml
	mkdir -p "$1" && cp "$root/tests/render/tiny_floor.inc" "$1/" &&
		sed "s|^library: .*|library: [$root/choreos/library]|" "$tiny" >"$1/$2"
}

# Only what the run made is deleted: a user's hidden files beside the PNGs
# and the scenes stay, and a choreography whose PNGs are hidden resumes.
tiny_as "$tmp/hidden" .take.yaml
mkdir -p "$tmp/hidden/out/png"
echo mine >"$tmp/hidden/out/png/.notes" && : >"$tmp/hidden/out/png/.gitkeep" && echo mine >"$tmp/hidden/out/.backup.part1"
"$render" -q -o "$tmp/hidden/out" "$tmp/hidden/.take.yaml" 2>"$tmp/hidden.log"
check "a user's .notes, .gitkeep and .backup.part1 survive a render (status $?)" eval \
	'[ -s "$tmp/hidden/out/png/.notes" ] && [ -e "$tmp/hidden/out/png/.gitkeep" ] && [ -s "$tmp/hidden/out/.backup.part1" ]'
"$render" -o "$tmp/hidden/out" "$tmp/hidden/.take.yaml" >"$tmp/hidden2.log" 2>&1
check "a choreography named .take.yaml is not rendered again" grep -q 'all 8 frames already rendered' "$tmp/hidden2.log"

# A newline in a name is refused before anything is written.
mkdir -p "$tmp/nl/film" && echo mine >"$tmp/nl/film/tiny_0000.pov"
(cd "$tmp/nl" && "$render" -q -o $'film\nnew' "$tiny" 2>"$tmp/nl.log")
status=$?
check "-o with a newline is status 2 and writes nothing (status $status)" eval \
	'[ $status = 2 ] && [ "$(cat "$tmp/nl/film/tiny_0000.pov")" = mine ] && [ "$(ls "$tmp/nl")" = film ]'

# Names that begin with '-': the choreography, its frames and the folder.
tiny_as "$tmp/dash" -tiny.yaml
(cd "$tmp/dash" && "$render" -q -j 2 -o -out -- -tiny.yaml 2>"$tmp/dash.log")
status=$?
check "a choreography -tiny.yaml into -o -out renders every frame (status $status)" \
	all_pngs "$tmp/dash/-out/png" -tiny 8 64 48

# Every spelling of a size in --povray-opts is refused (POV-Ray's options are
# not case-sensitive).
for o in 'WIDTH=16 HEIGHT=12' 'width=16' '+w16' '-H12' 'Height=12' '+W'; do
	"$render" -q --povray-opts "$o" -o "$tmp/size-opts" "$tiny" 2>/dev/null
	status=$?
	check "--povray-opts '$o' is status 2 (got $status)" eval '[ $status = 2 ] && [ ! -e "$tmp/size-opts" ]'
done

# A POV-Ray that exits 0 with junk ending in IEND: not taken, tried again,
# then named.
rm -f "$FLAKY_DIR"/*
FLAKY_FAILS="tiny_0002.pov=3,junk" flaky "$render" -q -f 2 -o "$tmp/junk" "$tiny" >"$tmp/junk.log" 2>&1
status=$?
check "junk ending in IEND is not taken as frame 2 (status $status)" eval \
	'[ $status = 1 ] && [ ! -e "$tmp/junk/png/tiny_0002.png" ] &&
	 grep -q "^choreo-render: frame 2 (tiny_0002.pov) failed on .*: POV-Ray wrote no whole PNG$" "$tmp/junk.log"'

# POV-Ray's state files go with the crashed batch's other files.
check "a crashed batch leaves no POV-Ray state file ($(ls -a "$tmp/crash" | grep -c 'pov-state'))" \
	test -z "$(ls -a "$tmp/crash" "$tmp/crash/png" | grep 'pov-state')"

# A disk that fills during the run: a 1 MiB tmpfs (as root; skipped
# otherwise) filled but for K pages, from choreo's scenes not fitting, through
# POV-Ray's state files and PNGs not fitting (-j 1: one batch of eight frames,
# one POV-Ray run over its master scene), to every frame fitting. Each
# run ends with status 3 saying that the disk of DIR is full (or 0 when all
# fit), and leaves only whole PNGs: no POV-Ray state file, no master scene, no
# file of its own. Once there is room again, the run resumes to every frame.
full=$tmp/full
mkdir -p "$full"
if mount -t tmpfs -o size=1m,mode=755 tmpfs "$full" 2>"$tmp/full.err"; then
	full_said="choreo-render: error: the disk of '$full/out' is full: make room there and run again to render the frames left"
	fill_but() { # PAGES: the disk filled but for PAGES pages of 4 KiB
		rm -rf "$full/out" "$full/fill"
		dd if=/dev/zero of="$full/fill" bs=4096 2>/dev/null
		truncate -s "-$(($1 * 4096))" "$full/fill"
	}
	problems="" fits="" rendering="" partial=""
	for k in $(seq 0 2 160); do
		fill_but "$k"
		"$render" -q -j 1 -o "$full/out" "$tiny" >/dev/null 2>"$tmp/full.log"
		status=$?
		pngs=$(count_pngs "$full/out/png")
		for png in "$full"/out/png/*.png; do
			[ ! -e "$png" ] || png_ok "$png" 64 48 || problems+=" K=$k: ${png##*/} is not whole;"
		done
		left=$( { leftovers_in "$full/out/png"; find "$full/out" -mindepth 1 -maxdepth 1 -name '.*'
			find "$full/out" -name '*.pov-state' -o -name '*_batch.pov'; } 2>/dev/null | sort -u | tr '\n' ' ')
		[ -z "$left" ] || problems+=" K=$k: left $left;"
		if [ $status = 0 ]; then
			[ "$pngs" = 8 ] || problems+=" K=$k: status 0 with $pngs PNGs;"
			fits=$k
			break
		fi
		[ $status = 3 ] && [ "$(tail -n 1 "$tmp/full.log")" = "$full_said" ] ||
			problems+=" K=$k: status $status, last words '$(tail -n 1 "$tmp/full.log")';"
		grep -q "^choreo-render: frame .* failed on .*: the disk of '$full/out' is full\$" "$tmp/full.log" && rendering+=" $k"
		[ "$pngs" = 0 ] || [ -n "$partial" ] || {
			partial=$k
			rm -f "$full/fill"
			"$render" -j 1 -o "$full/out" "$tiny" >"$tmp/full-resume.log" 2>&1
			status=$?
			check "with room again, the run resumes to every frame (status $status, $pngs kept)" eval \
				'[ $status = 0 ] && grep -q "rendering $((8 - pngs)) frames of tiny.*$pngs already rendered" "$tmp/full-resume.log" &&
				 all_pngs "$full/out/png" tiny 8 64 48'
		}
	done
	check "a disk that fills is status 3, says the disk of DIR is full, leaves only whole PNGs and no state file or file of the run (${problems:-every K})" \
		test -z "$problems"
	check "the sweep fills the disk while POV-Ray renders (K:${rendering:- none}), part of the frames rendered (K ${partial:-none}), until all fit (K ${fits:-never})" \
		eval '[ -n "$rendering" ] && [ -n "$partial" ] && [ -n "$fits" ]'
	# 50 frames at -j 1 are three batches (24, 24, 2), one job at a time;
	# at 320x240 the scenes fit, but no POV-Ray state file (1.5 MB): the
	# first batch fails at its first frame, once, and no other starts.
	rm -rf "$full/out" "$full/fill"
	tiny_as "$tmp/many" many.yaml
	sed -i 's/^frames: 8$/frames: 50/; s/{frame: 7, at/{frame: 49, at/; s/\[\[walkstart, 8\]\]/[[walkstart, 50]]/' "$tmp/many/many.yaml"
	rm -f "$FLAKY_DIR"/*
	FLAKY_FAILS="" flaky "$render" -q -j 1 -s 320x240 -o "$full/out" "$tmp/many/many.yaml" >/dev/null 2>"$tmp/many.log"
	status=$?
	check "a full disk stops the run at its first failed frame: no retry, no other batch (status $status, POV-Ray run for $(cd "$FLAKY_DIR" && ls | tr '\n' ' '))" eval \
		'[ $status = 3 ] && [ "$(cd "$FLAKY_DIR" && ls)" = many_0000.pov.calls ] && [ "$(calls many_0000.pov)" = 1 ] &&
		 [ "$(tail -n 1 "$tmp/many.log")" = "$full_said" ]'
	umount "$full"
else
	skip "a disk that fills: cannot mount a tmpfs ($(head -n 1 "$tmp/full.err")); run as root"
fi

# The job runner reaps by pid, with a bound, jobs that bash has already
# reported and forgotten (a `wait` took them): each is logged once, with its
# status when bash remembers it, else 127, and the runner goes on.
reaped=$(timeout 20 bash -c '. "$1"
	declare -A jobs=()
	true & jobs[$!]="1 ${EPOCHREALTIME/./} a"
	(exit 3) & jobs[$!]="2 ${EPOCHREALTIME/./} b"
	wait
	reap jobs "$2" && reap jobs "$2"; echo "${#jobs[@]}"' reap "$render" "$tmp/reap.joblog" 2>&1)
check "reap takes two jobs bash had already reported (left: '$reaped'; log: $(cut -f 7,9 "$tmp/reap.joblog" 2>/dev/null | tr '\t\n' ' '))" eval \
	'[ "$reaped" = 0 ] && [ "$(cut -f 9 "$tmp/reap.joblog" | sort | tr "\n" " ")" = "choreo-render-job a choreo-render-job b " ] &&
	 [ -z "$(cut -f 7,9 "$tmp/reap.joblog" | grep -v -x -e "0	choreo-render-job a" -e "3	choreo-render-job b" -e "127	.*")" ]'

# The hosts file is checked, line by line, before anything starts.
printf '2/farm-a\n   deadhost.invalid\n' >"$tmp/hosts-blank"
"$render" -q --hosts "$tmp/hosts-blank" -o "$tmp/hosts-bad" "$tiny" 2>"$tmp/hosts-blank.log"
status=$?
check "a hosts line that begins with blanks is status 2, named by its number (status $status)" eval \
	'[ $status = 2 ] && grep -q "line 2: it begins with a blank" "$tmp/hosts-blank.log" && [ ! -e "$tmp/hosts-bad" ]'
printf '2/farm-a\n1/farm-b\tfarm-c\n' >"$tmp/hosts-tab"
"$render" -q --hosts "$tmp/hosts-tab" -o "$tmp/hosts-bad" "$tiny" 2>"$tmp/hosts-tab.log"
status=$?
check "a hosts line with a tab is status 2, named by its number (status $status)" eval \
	'[ $status = 2 ] && grep -q "line 2: it holds a tab" "$tmp/hosts-tab.log" && [ ! -e "$tmp/hosts-bad" ]'

# Start-up is linear in the frames: 50,000 frames made into batches (and
# their master scenes written by choreo) within 20 s on a loaded machine
# (walking the list from its start for each batch took 44 s before).
tiny_as "$tmp/long" long.yaml
sed -i 's/^frames: 8$/frames: 50000/; s/{frame: 7, at/{frame: 49999, at/; s/\[\[walkstart, 8\]\]/[[walkstart, 50000]]/' "$tmp/long/long.yaml"
batched=$(timeout 300 bash -c '. "$1"
	opt[yaml]=$2 run[outdir]=$3
	for ((f = 0; f < 50000; f++)); do printf -v s "long_%05d" $f; stems+=("$s"); frame_of[$s]=$f; done
	mkdir -p "$3/png" && cd "$3/png" || exit 1
	start=${EPOCHREALTIME/./}
	make_batches batches stems 8 24
	echo "$(( (${EPOCHREALTIME/./} - start) / 1000 )) ${#batches[@]} ${batches[2083]}"' \
	long "$render" "$tmp/long/long.yaml" "$tmp/long/out" 2>&1)
check "50,000 frames in 2084 batches within 20 s (${batched%% *} ms)" eval \
	'set -- $batched; [ "$2" = 2084 ] && [ "$1" -le 20000 ] &&
	 [ "$3" = "long_49992_batch.pov/long_49992/long_49993/long_49994/long_49995/long_49996/long_49997/long_49998/long_49999" ] &&
	 [ -s "$tmp/long/out/long_49992_batch.pov" ]'
rm -rf "$tmp/long"

# ---- the demo's video, GIF and contact sheet --------------------------------

out=$tmp/demo
# A PNG that is not a frame of the choreography must not get into the video.
mkdir -p "$out/png" && cp "$tmp/local/png/tiny_0000.png" "$out/png/tiny_0008.png"
# make demo's path with a flaky POV-Ray: frames whose first runs fail as on a
# loaded machine are tried again, and the demo ends with every frame.
rm -f "$FLAKY_DIR"/*
FLAKY_FAILS="tiny_0000.pov=1,timeout tiny_0002.pov=1,segv tiny_0005.pov=2,silent"
if FLAKY_FAILS=$FLAKY_FAILS flaky sh "$root/tests/demo.sh" "$choreo" "$tiny" "$out" >"$tmp/demo.log" 2>&1; then pass; else
	fail "tests/demo.sh on the tiny choreography, POV-Ray flaky:"; tail -n 5 "$tmp/demo.log"; fi
check "the demo's flaky frames were tried again ($(calls tiny_0000.pov), $(calls tiny_0002.pov), $(calls tiny_0005.pov) runs)" \
	test "$(calls tiny_0000.pov) $(calls tiny_0002.pov) $(calls tiny_0005.pov) $(calls tiny_0001.pov)" = "2 2 3 1"
check "the demo says each retry, with what POV-Ray did" eval \
	'grep -q "^choreo-render: frame 2 (tiny_0002.pov) on .*: POV-Ray was killed by signal 11; trying again (1 of 2)$" "$tmp/demo.log" &&
	 grep -q "^choreo-render: frame 5 (tiny_0005.pov) on .*: POV-Ray exited with status 1 and said nothing; trying again (2 of 2)$" "$tmp/demo.log"'
check "the demo's flaky render ends with every frame" all_pngs "$out/png" tiny 8 64 48
frames_of() { # FILE: the frame count ffprobe reads
	ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
		-of csv=p=0 "$1" 2>/dev/null | tr -d ' \n'
}
check "the MP4 is H.264 with every frame ($(frames_of "$out/tiny.mp4") of 8)" eval \
	'[ "$(frames_of "$out/tiny.mp4")" = 8 ] && [ "$(ffprobe -v error -select_streams v:0 -show_entries stream=codec_name -of csv=p=0 "$out/tiny.mp4")" = h264 ]'
check "the MP4 plays at the choreography's 8 fps" \
	test "$(ffprobe -v error -select_streams v:0 -show_entries stream=r_frame_rate -of csv=p=0 "$out/tiny.mp4")" = 8/1
check "the GIF has every frame ($(identify "$out/tiny.gif" 2>/dev/null | wc -l))" test "$(identify "$out/tiny.gif" 2>/dev/null | wc -l)" = 8
check "the contact sheet is a PNG bigger than two tiles" \
	eval '[ "$(identify -format %m "$out/tiny_contact.png" 2>/dev/null)" = PNG ] && [ "$(identify -format %w "$out/tiny_contact.png")" -gt 128 ]'
check "the demo ends by saying where the files are" grep -q "contact sheet  $out/tiny_contact.png" "$tmp/demo.log"

# ---- make check-render: the ordinal views' contact sheet -------------------

sh "$root/tests/check_render.sh" "$choreo" "$tiny" "$tmp/views.png" >"$tmp/views.log" 2>&1
check "the check rendering's sheet is made (status $?)" test -s "$tmp/views.png"
check "the sheet has 4 moments of 6 views (656 wide, 160x120 tiles) under a legend and a note" eval \
	'[ "$(identify -format "%m %w" "$tmp/views.png" 2>/dev/null)" = "PNG 656" ] &&
	 [ "$(identify -format %h "$tmp/views.png")" -gt 852 ]'
"$CHOREO" --list --stick --view left -f 0 "$tiny" >"$tmp/views.list"
check "--list names the view's direction and each figure's stick colour, for the legend" eval \
	'grep -qx "view left from -x, looking along +x" "$tmp/views.list" &&
	 [ "$(grep "^stick " "$tmp/views.list")" = "stick 0.9 0.2 0.15 short_man" ]'


# ---- the farm, over ssh on loopback -----------------------------------------

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo -n "$@"; fi; }
install_missing() { # PROGRAM PACKAGE
	command -v "$1" >/dev/null 2>&1 && return 0
	echo "render: installing $2 for the farm test" >&2
	as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$2" >/dev/null 2>&1 ||
		{ as_root apt-get update -qq >/dev/null 2>&1 &&
		  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$2" >/dev/null 2>&1; }
	command -v "$1" >/dev/null 2>&1
}
PATH=$PATH:/usr/sbin:/sbin
why=""
install_missing sshd openssh-server || why="openssh-server could not be installed"
[ -z "$why" ] && { install_missing rsync rsync || why="rsync could not be installed"; }
[ -z "$why" ] && { install_missing ssh openssh-client || why="openssh-client could not be installed"; }

# sshd on 127.0.0.1 and 127.0.0.2 on a free high port, with its own config,
# host key and the test's key; nothing of the system's ssh setup is touched.
# Its logins get an empty HOME, so that the user's shell startup files (which
# may take half a second at each of the farm's many logins) are not run; the
# jobs still start in the user's home folder.
ssh_dir=$tmp/ssh
if [ -z "$why" ]; then
	mkdir -p "$ssh_dir/home" && chmod 700 "$ssh_dir"
	ssh-keygen -q -t ed25519 -N '' -f "$ssh_dir/host_key" &&
		ssh-keygen -q -t ed25519 -N '' -f "$ssh_dir/id" &&
		cp "$ssh_dir/id.pub" "$ssh_dir/authorized_keys" || why="ssh-keygen failed"
	[ -d /run/sshd ] || as_root mkdir -p /run/sshd 2>/dev/null
fi
port=""
if [ -z "$why" ]; then
	for p in $(seq 22230 22299); do
		(exec 3<>/dev/tcp/127.0.0.1/$p) 2>/dev/null && continue
		(exec 3<>/dev/tcp/127.0.0.2/$p) 2>/dev/null && continue
		cat >"$ssh_dir/sshd_config" <<EOF
Port $p
ListenAddress 127.0.0.1
ListenAddress 127.0.0.2
HostKey $ssh_dir/host_key
PidFile $ssh_dir/sshd.pid
AuthorizedKeysFile $ssh_dir/authorized_keys
AllowUsers $(id -un)
PubkeyAuthentication yes
PasswordAuthentication no
KbdInteractiveAuthentication no
PermitRootLogin prohibit-password
StrictModes no
UsePAM no
AllowTcpForwarding no
X11Forwarding no
PrintMotd no
LogLevel VERBOSE
SetEnv HOME=$ssh_dir/home
EOF
		rm -f "$ssh_dir/sshd.pid"
		"$(command -v sshd)" -f "$ssh_dir/sshd_config" -E "$ssh_dir/sshd.log" 2>>"$ssh_dir/sshd.err" || continue
		for _ in $(seq 1 50); do [ -s "$ssh_dir/sshd.pid" ] && break; sleep 0.1; done
		[ -s "$ssh_dir/sshd.pid" ] || continue
		sshd_pid=$(cat "$ssh_dir/sshd.pid")
		port=$p
		break
	done
	[ -n "$port" ] || why="sshd could not be started ($(tail -n 1 "$ssh_dir/sshd.err" "$ssh_dir/sshd.log" 2>/dev/null | tr '\n' ' '))"
fi
if [ -z "$why" ]; then
	cat >"$ssh_dir/ssh_config" <<EOF
Host farm-a
  HostName 127.0.0.1
Host farm-b
  HostName 127.0.0.2
Host *
  Port $port
  User $(id -un)
  IdentityFile $ssh_dir/id
  IdentitiesOnly yes
  UserKnownHostsFile $ssh_dir/known_hosts
  StrictHostKeyChecking accept-new
  BatchMode yes
  LogLevel ERROR
EOF
	ok=""
	for _ in $(seq 1 50); do
		ssh -F "$ssh_dir/ssh_config" farm-a true </dev/null 2>/dev/null &&
			ssh -F "$ssh_dir/ssh_config" farm-b true </dev/null 2>/dev/null && { ok=yes; break; }
		sleep 0.2
	done
	[ -n "$ok" ] || why="sshd started but ssh to it failed"
fi

if [ -n "$why" ]; then
	skip "the farm tests: $why"
else
	ssh_cmd="ssh -F $ssh_dir/ssh_config"
	home=$(ssh -F "$ssh_dir/ssh_config" farm-a 'pwd -P' </dev/null 2>/dev/null)
	# The work folders a run (PID) left in the home folder, which other runs
	# of this user may share: .choreo-render-NAME-TIME-PID.
	leftovers() { ls -a "$home" 2>/dev/null | grep "^\.choreo-render-.*-$1\$" ; }
	printf '# two hosts of two cores each\n2/farm-a   # a comment after a host\n\n2/farm-b\n' >"$tmp/hosts"
	out=$tmp/farm
	log_lines=$(wc -l <"$ssh_dir/sshd.log")
	"$render" --hosts "$tmp/hosts" --ssh "$ssh_cmd" --joblog "$tmp/farm.joblog" -o "$out" "$tiny" \
		>"$tmp/farm.log" 2>&1 &
	run_pid=$!
	wait $run_pid
	status=$?
	if [ $status = 0 ]; then pass; else
		fail "the farm render exited with $status:"; tail -n 8 "$tmp/farm.log"; fi
	check "every frame came back from the hosts, complete" all_pngs "$out/png" tiny 8 64 48
	check "both hosts rendered frames ($(cut -f2 "$tmp/farm.joblog" | sed 1d | sort | uniq -c | tr '\n' ' '))" \
		eval '[ "$(cut -f2 "$tmp/farm.joblog" | sed 1d | sort -u | tr "\n" " ")" = "farm-a farm-b " ]'
	# ssh shares one connection a host: at most 3 logins each, whatever the
	# number of frames (sshd logs each connection, and the address it came to).
	logins() { sed -n "$((log_lines + 1)),\$p" "$ssh_dir/sshd.log" | grep -c "^Connection from .* on $1 port $port"; }
	check "the farm logs into each host at most 3 times ($(logins 127.0.0.1) and $(logins 127.0.0.2) for 8 frames)" \
		eval '[ "$(logins 127.0.0.1)" -ge 1 ] && [ "$(logins 127.0.0.1)" -le 3 ] && [ "$(logins 127.0.0.2)" -ge 1 ] && [ "$(logins 127.0.0.2)" -le 3 ]'
	sessions() { for _ in $(seq 1 20); do [ -z "$(pgrep -P "$sshd_pid")" ] && break; sleep 0.1; done; pgrep -P "$sshd_pid" | wc -l; }
	check "the shared ssh connections are closed at the end (sshd serves $(sessions) sessions)" test "$(sessions)" = 0
	check "the frames reached the hosts over ssh (sshd saw both addresses)" \
		eval 'grep -q "on 127.0.0.1 port $port" "$ssh_dir/sshd.log" && grep -q "on 127.0.0.2 port $port" "$ssh_dir/sshd.log"'
	check "the farm leaves no work files on the hosts ($(leftovers $run_pid | tr '\n' ' '))" test -z "$(leftovers $run_pid)"
	check "the farm leaves no packed frames here" test ! -e "$out/png/.farm"
	check "the farm's frames have the local render's pixels" eval \
		'same_pixels "$out/png/tiny_0000.png" "$tmp/local/png/tiny_0000.png" && same_pixels "$out/png/tiny_0007.png" "$tmp/local/png/tiny_0007.png"'

	# Resume over the farm: three frames gone, three rendered.
	rm -f "$out/png/tiny_0001.png" "$out/png/tiny_0004.png" "$out/png/tiny_0006.png"
	"$render" --hosts "$tmp/hosts" --ssh "$ssh_cmd" -o "$out" "$tiny" >"$tmp/farm2.log" 2>&1
	status=$?
	check "the farm resumes: renders only the 3 missing frames" \
		eval '[ $status = 0 ] && grep -q "rendering 3 frames of tiny.*5 already rendered" "$tmp/farm2.log"'
	check "after the farm's resume every frame is there" all_pngs "$out/png" tiny 8 64 48
	# Nothing left to render: the run ends at once, and its ssh folder goes too.
	share_dirs() { find /tmp -maxdepth 1 -name 'choreo-render-ssh.*' 2>/dev/null | sort; }
	before=$(share_dirs)
	"$render" --hosts "$tmp/hosts" --ssh "$ssh_cmd" -o "$out" "$tiny" >"$tmp/farm3.log" 2>&1
	check "a farm run with nothing to render leaves no ssh folder in /tmp" eval \
		'grep -q "all 8 frames already rendered" "$tmp/farm3.log" && [ "$(share_dirs)" = "$before" ]'

	# This machine as a host too (':'), beside one over ssh.
	printf '1/:\n2/farm-b\n' >"$tmp/hosts-mixed"
	"$render" -q --hosts "$tmp/hosts-mixed" --ssh "$ssh_cmd" -o "$tmp/mixed" "$tiny" 2>"$tmp/mixed.log"
	status=$?
	check "a hosts file with ':' (this machine) and a host renders every frame" \
		eval '[ $status = 0 ] && all_pngs "$tmp/mixed/png" tiny 8 64 48'

	# A failing frame on the farm: named with POV-Ray's message; no leftovers.
	"$render" --hosts "$tmp/hosts" --ssh "$ssh_cmd" -o "$tmp/farm-broken" "$broken" >"$tmp/farm-broken.log" 2>&1 &
	run_pid=$!
	wait $run_pid
	status=$?
	check "a failing frame on the farm makes the status 1 (got $status)" test $status = 1
	check "the farm names the failing frame with POV-Ray's message" \
		grep -q '^choreo-render: frame 3 (broken_0003.pov) failed on .*frame 3 is broken on purpose' "$tmp/farm-broken.log"
	check "the farm's other frames came back" test "$(count_pngs "$tmp/farm-broken/png")" = 7
	check "a failed farm run leaves no work files on the hosts" test -z "$(leftovers $run_pid)"

	# A host that does not answer: its frames go to the other one.
	printf '2/farm-a\n1/ssh -F %s -p 1 farm-b\n' "$ssh_dir/ssh_config" >"$tmp/hosts-down"
	"$render" -q --hosts "$tmp/hosts-down" --ssh "$ssh_cmd" -o "$tmp/down" "$tiny" 2>"$tmp/down.log"
	status=$?
	check "with one host down, the other renders every frame (status $status)" \
		eval '[ $status = 0 ] && all_pngs "$tmp/down/png" tiny 8 64 48'

	# Motion blur over the farm: each host renders a frame's samples and
	# sends them back; their mean is taken here, pixel for pixel a local
	# render's, and only the frames stay.
	blurred=$root/tests/render/blur.yaml
	"$render" -q -f 3-5 -o "$tmp/blur-local" "$blurred" 2>"$tmp/blur-local.log"
	"$render" -q -f 3-5 --hosts "$tmp/hosts" --ssh "$ssh_cmd" -o "$tmp/blur-farm" "$blurred" \
		2>"$tmp/blur-farm.log" &
	run_pid=$!
	wait $run_pid
	status=$?
	check "motion blur renders over the farm (status $status)" test $status = 0
	for f in 0003 0004 0005; do
		check "the farm's blurred frame $f has the local render's pixels" eval \
			'[ "$(compare -metric AE "$tmp/blur-farm/png/blur_$f.png" "$tmp/blur-local/png/blur_$f.png" null: 2>&1)" = 0 ]'
	done
	check "the farm's png/ holds the blurred frames only ($(ls -A "$tmp/blur-farm/png" | tr '\n' ' '))" eval \
		'[ "$(ls -A "$tmp/blur-farm/png" | grep -v "^\.lock$\|^\.blur_000[345]\.stamp$" | tr "\n" " ")" = "blur_0003.png blur_0004.png blur_0005.png " ]'
	check "motion blur leaves no work files on the hosts" test -z "$(leftovers $run_pid)"
fi

if [ $skipped -gt 0 ]; then
	echo "render: $passed passed, $failed failed, $skipped skipped"
else
	echo "render: $passed passed, $failed failed"
fi
[ $failed = 0 ]
