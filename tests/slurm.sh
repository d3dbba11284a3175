#!/bin/bash
# End-to-end tests of choreo-render --slurm on a real cluster: a private
# one-node Slurm on this machine (tests/slurm_cluster.sh: munged, slurmctld
# and slurmd under a temporary folder, MaxArraySize 4), rendering the tiny
# choreography of tests/render/ (8 frames at 64x48): pixels as a local
# render's, a resume, SIGINT mid-run, a requeue mid-run (scontrol requeue), a
# POV-Ray that fails on one task, motion blur's frames
# (tests/render/blur.yaml), an array split in two, a job sbatch refuses, the
# batch script submitted by hand.
#
#   tests/slurm.sh CHOREO
#
# Needs slurm-wlm and munge (tests/deps.sh installs them). Ends with the line
# `slurm: N passed, M failed`.
. "$(dirname "$0")/lib.sh"
set -u
choreo=${1:?usage: slurm.sh CHOREO}
use_choreo slurm
render=$root/tools/choreo-render
tiny=$root/tests/render/tiny.yaml
. "$root/tests/slurm_cluster.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/choreo-slurm.XXXXXX") || exit 2
trap 'slurm_cluster_stop; rm -rf "$tmp"' EXIT
trap 'exit 130' INT TERM
export CHOREO=$choreo
fail() { echo "slurm: FAIL $*"; failed=$((failed + 1)); }
check() { # NAME COMMAND...: passes when the command succeeds
	local what=$1
	shift
	if "$@"; then passed=$((passed + 1)); else fail "$what"; fi
}

if ! slurm_cluster_start "$tmp/cluster" 4; then
	echo "slurm: the cluster did not start: $slurm_cluster_why"
	for f in "$tmp"/cluster/log/* "$tmp"/cluster/munge/*.log; do [ -s "$f" ] && { echo "== $f"; tail -n 5 "$f"; }; done
	failed=1
	summary slurm
	exit
fi
PATH=$PATH:/usr/sbin

# A complete PNG of 64x48 that ImageMagick reads.
png_ok() { # FILE
	[ "$(tail -c 12 "$1" 2>/dev/null | od -An -tx1 | tr -d ' \n')" = 0000000049454e44ae426082 ] &&
		[ "$(identify -format '%m %wx%h' "$1" 2>/dev/null)" = "PNG 64x48" ]
}
same_pixels() { [ "$(compare -metric AE "$1" "$2" null: 2>&1)" = 0 ]; } # A B
# Every frame of DIR/png as the local render's, pixel for pixel.
same_as_local() { # DIR
	local f
	for f in "$tmp"/local/png/tiny_*.png; do same_pixels "$f" "$1/png/${f##*/}" || return 1; done
}
count_pngs() { ls "$1" 2>/dev/null | grep -c '^tiny_[0-9]*\.png$'; }
leftovers_in() { find "$1" -mindepth 1 -maxdepth 1 -name '.*' ! -name '.*.stamp' ! -name .lock; }
# No job in the queue (a task that has said its last line may be leaving it:
# a few seconds).
queue_empty() { slurm_wait_for 5 eval '[ -z "$(squeue -h 2>/dev/null)" ]'; }
submits() { grep -c '_slurm_rpc_submit_batch_job: JobId=' "$tmp/cluster/log/slurmctld.log"; }

"$render" -q -o "$tmp/local" "$tiny" || { echo "slurm: the local render failed"; exit 1; }

# ---- a render ------------------------------------------------------------------

before=$(submits)
"$render" --slurm -o "$tmp/a" "$tiny" >"$tmp/a.log" 2>&1
check "a Slurm render exits 0 (status $?; $(tail -n 1 "$tmp/a.log"))" test $? = 0
check "a Slurm render makes every frame, pixel for pixel the local render's" same_as_local "$tmp/a"
check "a Slurm render submits one array job (8 frames on 2 CPUs: 2 tasks)" test $(($(submits) - before)) = 1
check "a Slurm render shows progress (frames done of total)" grep -q '8/8 frames' "$tmp/a.log"
check "a Slurm render leaves no file beside the PNGs (scripts, tasks' output)" test -z "$(leftovers_in "$tmp/a/png")"
check "a Slurm render leaves no job in the queue" queue_empty

# ---- a resume ----------------------------------------------------------------

mtimes() { (cd "$1" && stat -c '%n %Y.%y' tiny_0000.png tiny_0001.png tiny_0003.png tiny_0004.png tiny_0006.png tiny_0007.png); }
kept=$(mtimes "$tmp/a/png")
rm -f "$tmp/a/png/tiny_0002.png" "$tmp/a/png/tiny_0005.png"
"$render" --slurm -o "$tmp/a" "$tiny" >"$tmp/resume.log" 2>&1
check "a resumed Slurm render exits 0" test $? = 0
check "a resumed Slurm render submits only the 2 frames deleted" grep -q 'rendering 2 frames of tiny.*6 already rendered' "$tmp/resume.log"
check "a resumed Slurm render leaves the other PNGs alone" test "$kept" = "$(mtimes "$tmp/a/png")"
check "a resumed Slurm render makes the deleted frames again, pixel for pixel" same_as_local "$tmp/a"
"$render" --slurm -o "$tmp/a" "$tiny" >"$tmp/again.log" 2>&1
check "a Slurm render with every frame whole submits nothing" grep -q 'all 8 frames already rendered' "$tmp/again.log"

# ---- POV-Ray on the nodes: a wrapper first on their PATH ---------------------

# (sbatch gives the tasks this environment: the wrapper and its settings.)
mkdir -p "$tmp/bin"
cat >"$tmp/bin/povray" <<'EOF'
#!/bin/bash
# POV-Ray, slowed for frames 4 to 7 (POVRAY_SLOW seconds, longer than any wait for the others;
# with POVRAY_SLOW_ONCE, a folder's name, only the first run of each scene), failing without a
# word about the scene for POVRAY_FAIL (a frame's name); each run logged.
input=""
for a; do case $a in +I*) input=${a#+I} ;; esac; done
echo "$input" >>"$POVRAY_CALLS"
if [ -n "${POVRAY_FAIL:-}" ] && { [ "$input" = "$POVRAY_FAIL.pov" ] || grep -qs "\"$POVRAY_FAIL.pov\"" "$input"; }; then
	echo "Timed out waiting for worker thread startup (the test's wrapper)" >&2
	exit 1
fi
if [ -n "${POVRAY_SLOW:-}" ] &&
	{ [ -z "${POVRAY_SLOW_ONCE:-}" ] || mkdir "$POVRAY_SLOW_ONCE/${input##*/}" 2>/dev/null; }; then
	case $input in tiny_000[4-7].pov) sleep "$POVRAY_SLOW" ;; *) ! grep -qs 'tiny_000[4-7]' "$input" || sleep "$POVRAY_SLOW" ;; esac
fi
exec /usr/bin/povray "$@"
EOF
chmod +x "$tmp/bin/povray"
export POVRAY_CALLS=$tmp/calls

# SIGINT mid-run: frames 0-3 render, 4-7 are slowed (a sleep of this run's
# own length, 150 seconds and $$ millionths, so that another suite's sleep
# is not taken for it); once 4 are in place
# choreo-render is interrupted (with SIGINT as a terminal's Ctrl-C sends it:
# not ignored, as bash would have it in a background job).
: >"$POVRAY_CALLS"
slow=150.$(printf %06d $(($$ % 1000000)))
PATH=$tmp/bin:$PATH POVRAY_SLOW=$slow perl -e '$SIG{INT} = "DEFAULT"; exec @ARGV' "$render" --slurm -o "$tmp/b" "$tiny" >"$tmp/int.log" 2>&1 &
pid=$!
for _ in $(seq 1 900); do [ "$(count_pngs "$tmp/b/png")" -ge 4 ] && break; sleep 0.1; done
kill -INT $pid
wait $pid
status=$?
[ $status = 130 ] || cat "$tmp/int.log"
check "SIGINT stops a Slurm render with status 130 (status $status)" test $status = 130
check "SIGINT leaves no job in squeue" queue_empty
check "SIGINT keeps the 4 frames finished, and only those ($(ls "$tmp/b/png" | tr "\n" " "))" test "$(count_pngs "$tmp/b/png")" = 4
check "SIGINT leaves only whole PNGs" eval 'for f in "$tmp"/b/png/tiny_*.png; do png_ok "$f" || exit 1; done'
check "SIGINT leaves no temporary file behind" \
	test -z "$(leftovers_in "$tmp/b/png")$(find "$tmp/b" -maxdepth 1 -name '.*.part*')"
check "SIGINT leaves no POV-Ray running" test -z "$(pgrep -f "povray.*$tmp/b" 2>/dev/null; pgrep -fx "sleep $slow" 2>/dev/null)"
"$render" -q --slurm -o "$tmp/b" "$tiny" 2>"$tmp/int-resume.log"
check "after SIGINT, a second run renders the 4 frames left, as locally" \
	eval '[ $? = 0 ] && same_as_local "$tmp/b"'

# A requeue (choreo-render(1), "Failures and requeued tasks"): frames 4-7 slowed
# on their first run only; once 0-3 are in place, `scontrol requeue` ends the
# running tasks and queues every task again (its start put to now, not
# Slurm's two minutes later). The tasks run again render only what is not
# in place, and the render, which waits through it, ends with every frame.
: >"$POVRAY_CALLS"
mkdir "$tmp/once"
PATH=$tmp/bin:$PATH POVRAY_SLOW=$slow POVRAY_SLOW_ONCE=$tmp/once "$render" --slurm -o "$tmp/rq" "$tiny" >"$tmp/rq.log" 2>&1 &
pid=$!
for _ in $(seq 1 900); do [ "$(count_pngs "$tmp/rq/png")" -ge 4 ] && break; sleep 0.1; done
done_first() { stat -c '%n %y' "$tmp"/rq/png/tiny_000[0-3].png 2>/dev/null; }
first=$(done_first)
job=$(squeue -h -o %F -n choreo-tiny | head -n 1)
scontrol requeue "$job" 2>"$tmp/rq.err"
check "scontrol requeue takes the running job ($(cat "$tmp/rq.err"))" test $? = 0
# (a task still ending when the others wait gets its begin time later: put
# to now until none waits for one, at most 30 s)
for _ in $(seq 1 60); do
	sleep 0.5
	squeue -h -t PENDING -j "$job" -o %r 2>/dev/null | grep -q BeginTime || continue
	scontrol update JobId="$job" StartTime=now 2>>"$tmp/rq.err"
done &
starter=$!
wait $pid
status=$?
kill $starter 2>/dev/null
wait $starter 2>/dev/null
check "a requeued Slurm render exits 0 (status $status; $(tail -n 1 "$tmp/rq.log"))" test $status = 0
check "Slurm did requeue it" grep -q 'DUE TO JOB REQUEUE' "$tmp/rq.log"
check "the requeued tasks leave the frames done before alone" test "$first" = "$(done_first)"
check "after the requeue every frame is in place, pixel for pixel" same_as_local "$tmp/rq"
check "the requeue leaves no job, no POV-Ray and no temporary file" eval \
	'queue_empty && [ -z "$(pgrep -fx "sleep $slow" 2>/dev/null)" ] && [ -z "$(leftovers_in "$tmp/rq/png")" ]'

# A POV-Ray that fails on frame 5 every time: the job tries it three times,
# its task is submitted again twice, then the frame is named with what
# POV-Ray said.
: >"$POVRAY_CALLS"
PATH=$tmp/bin:$PATH POVRAY_FAIL=tiny_0005 "$render" --slurm -o "$tmp/c" "$tiny" >"$tmp/fail.log" 2>&1
check "a frame that fails for good: status 1 (status $?)" test $? = 1
check "its task is submitted again, twice" eval \
	'grep -q "frame 5 (tiny_0005.pov) left by its Slurm task; trying again (1 of 2)" "$tmp/fail.log" &&
	 grep -q "frame 5 (tiny_0005.pov) left by its Slurm task; trying again (2 of 2)" "$tmp/fail.log"'
check "frame 5 ran three times in each of its three tasks" test "$(grep -c 'tiny_0005' "$POVRAY_CALLS")" = 9
check "the frame is named with POV-Ray's message" \
	grep -q 'frame 5 (tiny_0005.pov) failed on .*: POV-Ray exited with status 1: Timed out waiting for worker thread startup (the test.s wrapper)' "$tmp/fail.log"
check "the failure ends with the frames not rendered" grep -q '1 of 8 frames not rendered: 5$' "$tmp/fail.log"
check "the other frames are whole, pixel for pixel" eval \
	'for f in 0 1 2 3 4 6 7; do same_pixels "$tmp/local/png/tiny_000$f.png" "$tmp/c/png/tiny_000$f.png" || exit 1; done'
check "no job left after the retries" queue_empty

# ---- motion blur: a frame and its samples, one unit of a task ---------------
blurred=$root/tests/render/blur.yaml
"$render" -q -f 3-5 -o "$tmp/blur-local" "$blurred" 2>"$tmp/blur-local.log"
"$render" --slurm -f 3-5 -o "$tmp/blur" "$blurred" >"$tmp/blur.log" 2>&1
check "motion blur on Slurm exits 0 (status $?; $(tail -n 1 "$tmp/blur.log"))" test $? = 0
for f in 0003 0004 0005; do
	check "the blurred frame $f from Slurm is the local render's, pixel for pixel" \
		same_pixels "$tmp/blur-local/png/blur_$f.png" "$tmp/blur/png/blur_$f.png"
done
check "motion blur on Slurm leaves the frames only in png/ ($(ls -A "$tmp/blur/png" | tr '\n' ' '))" \
	eval '[ "$(ls "$tmp/blur/png" | tr "\n" " ")" = "blur_0003.png blur_0004.png blur_0005.png " ] &&
	      [ -z "$(leftovers_in "$tmp/blur/png")" ]'
check "motion blur on Slurm leaves no job in the queue" queue_empty

# ---- an array longer than MaxArraySize (4) -----------------------------------

before=$(submits)
"$render" -q --slurm --slurm-frames 1 -o "$tmp/d" "$tiny" 2>"$tmp/split.log"
check "8 tasks of one frame: status 0 ($(tail -n 1 "$tmp/split.log"))" test $? = 0
check "8 tasks with MaxArraySize 4: two array jobs" test $(($(submits) - before)) = 2
check "the split array's frames, pixel for pixel the local render's" same_as_local "$tmp/d"

# ---- --slurm-opts, and the script by hand -----------------------------------

# A job sbatch refuses (choreo-render(1), EXIT STATUS): status 3, sbatch's
# own message said, nothing rendered and nothing of the run's left behind.
nothing_left() { # DIR: its png/ made, but no PNG in it, no file of the run, no master scene
	[ -d "$1/png" ] && [ "$(count_pngs "$1/png")" = 0 ] && [ -z "$(leftovers_in "$1/png")" ] &&
		[ -z "$(find "$1" -maxdepth 1 -name '*_batch.pov')" ]
}
refused() { # NAME OPTS PATTERN: PATTERN the words of sbatch's message
	local status
	"$render" -q --slurm --slurm-opts "$2" -o "$tmp/$1" "$tiny" 2>"$tmp/$1.log"
	status=$?
	[ $status = 3 ] || cat "$tmp/$1.log"
	check "--slurm-opts '$2' reaches sbatch, which refuses it: status 3 (status $status)" test $status = 3
	check "--slurm-opts '$2': the message names sbatch's own error" \
		grep -q "^choreo-render: error: Slurm refused the job: sbatch: .*$3" "$tmp/$1.log"
	check "--slurm-opts '$2': no frame rendered, no file of the run left ($(ls -A "$tmp/$1/png" | tr '\n' ' '))" \
		nothing_left "$tmp/$1"
	check "--slurm-opts '$2': a refused submission leaves no job" queue_empty
}
before=$(submits)
refused e '-p nosuch' '[Ii]nvalid partition'
refused e2 '--frobnicate' "unrecognized option '--frobnicate'"
check "the refused jobs reached no controller's queue" test "$(submits)" = "$before"
echo : >"$tmp/hosts"
"$render" --slurm --hosts "$tmp/hosts" "$tiny" 2>/dev/null
check "--slurm with --hosts is a usage error (status $?)" test $? = 2

"$render" -q --slurm-script -o "$tmp/f" "$tiny" >"$tmp/f.sh" 2>"$tmp/f.log"
check "--slurm-script prints a batch script (status $?)" eval '[ $? = 0 ] && head -n 1 "$tmp/f.sh" | grep -q "^#!/bin/bash"'
check "--slurm-script submits nothing and renders nothing" test "$(count_pngs "$tmp/f/png")" = 0
check "the script names its array when one array holds it" grep -q '^#SBATCH --array=0-' "$tmp/f.sh"
(cd "$tmp" && sbatch --wait -Q "$tmp/f.sh" >/dev/null 2>&1)
check "the script submitted by hand renders every frame, pixel for pixel" same_as_local "$tmp/f"
# The script run again, as a requeued task runs it, with frame 3 gone: one
# POV-Ray run, for the batch of frame 3 (the script's 4 batches hold 2 frames).
: >"$POVRAY_CALLS"
rm -f "$tmp/f/png/tiny_0003.png"
(cd "$tmp" && PATH=$tmp/bin:$PATH sbatch --wait -Q "$tmp/f.sh" >/dev/null 2>&1)
check "the script run again, as a requeued task is, renders only the batch not in place" \
	eval '[ "$(wc -l <"$POVRAY_CALLS")" = 1 ] && same_as_local "$tmp/f"'
check "a run after the hand submission finds every frame rendered" \
	eval '"$render" --slurm -o "$tmp/f" "$tiny" 2>&1 | grep -q "all 8 frames already rendered"'

slurm_cluster_stop
check "the cluster's daemons are gone" test -z "$(pgrep -f "$tmp/cluster" 2>/dev/null)"
summary slurm
