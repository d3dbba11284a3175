#!/bin/bash
# SIGINT and SIGTERM at random moments of a 10,000-frame run written by two
# processes (-j 2): after each, no temporary file (.choreo-*.tmp) is left, every frame present is
# whole (the same bytes as a reference run's frame of that name), and the
# process died of the signal (the shell sees 128+signo: 130, 143), so that a
# shell loop over choreo stops.
#
#   tests/signals.sh CHOREO
#
#   SIGNAL_TRIALS  number of trials (default 100), SIGINT and SIGTERM drawn
#                  at random for each
#   SIGNAL_SEED    the random seed (default: from the clock; printed, so that
#                  a failing run can be repeated)
#
# The delay before the signal is drawn in [0, T], T the time a full run takes
# here, measured first. A trial whose run ended before its signal is checked
# the same way and counted as finished. Then: SIGHUP dies the same way, a
# signal the caller ignores (nohup, a background job) stays ignored, and
# SIGKILL, which no program can catch, leaves at most the one temporary file
# it was writing (choreo(1): safe to delete) and no torn file at a frame's
# name.
#
#   SIGNAL_KILLS   number of SIGKILL trials (default 10)
# The frames go to a private tmpfs when it can be mounted (root), else TMPDIR.
. "$(dirname "$0")/lib.sh"
choreo=${1:?usage: tests/signals.sh CHOREO}
use_choreo signals
export LC_ALL=C
export CHOREO_SHAPES=${CHOREO_SHAPES:-$root/shapes}
trials=${SIGNAL_TRIALS:-100}
seed=${SIGNAL_SEED:-$(($(date +%s) % 32768))}
RANDOM=$seed
tmp=$(mktemp -d "${TMPDIR:-/tmp}/choreo-signals.XXXXXX") || exit 2
mounted=
cleanup() {
	[ -n "$mounted" ] && umount "$tmp/fs" 2>/dev/null
	rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
mkdir "$tmp/fs"
if [ "$(id -u)" = 0 ] && mount -t tmpfs -o size=1g tmpfs "$tmp/fs" 2>/dev/null; then
	mounted=1
fi
fs=$tmp/fs

# One biped walking for 10,000 frames, from the example library.
walking_bobby "$root/choreos/library" 10000 500 >"$tmp/run.yaml"

now_ns() { date +%s%N; }
ref=$fs/ref
"$choreo" -q -o "$ref" "$tmp/run.yaml" || {
	echo "signals: FAIL the reference run failed"
	echo "signals: 0 passed, 1 failed"
	exit 1
}
frames=$(ls "$ref" | grep -c '^run_[0-9]*\.pov$')
[ "$frames" = 10000 ] || { echo "signals: FAIL the reference run wrote $frames frames, not 10000"; exit 1; }
# T: the fastest of three full runs into a fresh folder.
dur_ms=
for i in 1 2 3; do
	rm -rf "$fs/t"
	t0=$(now_ns)
	"$choreo" -q -j 2 -o "$fs/t" "$tmp/run.yaml"
	t1=$(now_ns)
	d=$(((t1 - t0) / 1000000))
	{ [ -z "$dur_ms" ] || [ $d -lt $dur_ms ]; } && dur_ms=$d
done
rm -rf "$fs/t"
echo "signals: a full run takes $dur_ms ms; $trials trials, seed $seed${mounted:+, on a tmpfs}"

# launch DELAY_MS SIGNAL OUTDIR [ignore]: runs choreo, sends SIGNAL after
# DELAY_MS, and prints how it ended: `signal N` or `exit N`, and `late` when
# the process had already ended when the signal was due. Perl (in every
# Debian) tells a death by signal from an exit status of 128+N and starts
# choreo with the signal's default disposition (a shell gives a background
# job SIGINT ignored); with `ignore`, with the signal ignored instead.
if command -v perl >/dev/null 2>&1; then
	launch() {
		perl -e '
			use POSIX ":sys_wait_h";
			my ($delay, $sig, $ignore, @cmd) = @ARGV;
			my $pid = fork // die "fork: $!";
			if (!$pid) {
				$SIG{$_} = "DEFAULT" for qw(INT TERM HUP PIPE);
				$SIG{$sig} = "IGNORE" if $ignore;
				exec @cmd or exit 127;
			}
			select(undef, undef, undef, $delay / 1000);
			my $late = waitpid($pid, WNOHANG) == $pid;
			my $st = $?;
			if (!$late) { kill $sig, $pid; waitpid($pid, 0); $st = $?; }
			print $st & 127 ? "signal " . ($st & 127) : "exit " . ($st >> 8),
				$late ? " late" : "", "\n";
		' "$1" "$2" "${4:-}" "$choreo" -q -j 2 -o "$3" "$tmp/run.yaml"
	}
else
	# Without perl: the shell's own status, 128+N (exit 130 and death by
	# SIGINT look the same here).
	launch() {
		if [ -n "${4:-}" ]; then
			(trap '' "$2"; exec "$choreo" -q -j 2 -o "$3" "$tmp/run.yaml") &
		elif [ "$2" = KILL ]; then # no disposition to set
			"$choreo" -q -j 2 -o "$3" "$tmp/run.yaml" &
		else
			env --default-signal="$2" "$choreo" -q -j 2 -o "$3" "$tmp/run.yaml" &
		fi
		local pid=$! st late=
		sleep "$(printf '%d.%03d' $(($1 / 1000)) $(($1 % 1000)))"
		if [ "$(cut -d ' ' -f 3 "/proc/$pid/stat" 2>/dev/null)" = Z ] || ! kill -0 $pid 2>/dev/null; then
			late=" late"
		else
			kill -s "$2" $pid
		fi
		{ wait $pid; } 2>/dev/null
		st=$?
		if [ $st -gt 128 ]; then echo "signal $((st - 128))$late"; else echo "exit $st$late"; fi
	}
fi

fail() {
	[ $trial_ok = 1 ] && echo "signals: FAIL $trial_name"
	echo "    $1"
	trial_ok=0
}

# check OUTDIR: no temporary file, every frame present is the reference's.
check() {
	local left diffs
	[ -e "$1" ] || return 0 # killed before it made the folder
	left=$(find "$1" -name '.choreo-*' 2>/dev/null | head -n 5)
	[ -z "$left" ] || fail "temporary files left: $(echo $left)"
	diffs=$(diff -rq "$ref" "$1" 2>&1 | grep -v "^Only in $ref: " | head -n 5)
	[ -z "$diffs" ] || fail "frames not whole (not the reference's bytes):
$(echo "$diffs" | sed 's/^/      /')"
}

# wait_writers OUTDIR: until no process writes into OUTDIR (at most 5 s).
# Killed outright, choreo cannot stop its other writing process; the kernel
# tells that one (SIGTERM), which removes its temporary file and dies.
wait_writers() {
	local i
	for ((i = 0; i < 500; i++)); do
		pgrep -f -- "-o $1 " >/dev/null || return 0
		sleep 0.01
	done
	fail "a writing process still runs 5 s after choreo was killed"
}

# check_killed OUTDIR: after a SIGKILL, once the other writing process is
# gone, at most one hidden file, choreo's temporary .choreo-PID-N.tmp, and
# every file at a frame's name the reference's.
check_killed() {
	local hidden others diffs
	wait_writers "$1"
	[ -e "$1" ] || return 0
	hidden=$(find "$1" -mindepth 1 -maxdepth 1 -name '.*' -printf '%f\n')
	others=$(grep -v '^\.choreo-[0-9]*-[0-9]*\.tmp$' <<<"$hidden" | head -n 5)
	[ -z "$others" ] || fail "hidden files other than choreo's temporary one: ${others//$'\n'/ }"
	[ "$(grep -c . <<<"$hidden")" -le 1 ] || fail "more than one temporary file left: ${hidden//$'\n'/ }"
	diffs=$(diff -rq "$ref" "$1" 2>&1 | grep -v "^Only in $ref: " |
		grep -v "^Only in $1: \.choreo-[0-9]*-[0-9]*\.tmp\$" | head -n 5)
	[ -z "$diffs" ] || fail "frames not whole (not the reference's bytes):
$(echo "$diffs" | sed 's/^/      /')"
}

signo() { kill -l "$1"; }
finished=0 early=0 early_finished=0
out=
for ((i = 1; i <= trials; i++)); do
	if ((RANDOM % 2)); then sig=INT; else sig=TERM; fi
	delay=$(((RANDOM * 32768 + RANDOM) % (dur_ms + 1)))
	# Half the trials in a fresh folder, half over the last trial's frames.
	if ((i % 2)) || [ -z "$out" ]; then
		[ -n "$out" ] && rm -rf "$out"
		out=$fs/trial$i
	fi
	trial_name="trial $i: SIG$sig after $delay ms (seed $seed)"
	trial_ok=1
	how=$(launch "$delay" "$sig" "$out")
	[ $((delay * 4)) -lt "$dur_ms" ] && early=$((early + 1))
	case $how in
	"signal $(signo $sig)") ;;
	"exit 0 late" | "exit 0")
		# Ended before the signal (or as it was sent, to a zombie).
		finished=$((finished + 1))
		[ $((delay * 4)) -lt "$dur_ms" ] && early_finished=$((early_finished + 1))
		[ "$(ls "$out" | grep -c '^run_[0-9]*\.pov$')" = 10000 ] ||
			fail "ended with status 0 before its signal but did not write every frame"
		;;
	*"late") fail "ended before its signal: $how" ;;
	*) fail "expected death by SIG$sig (shell status $((128 + $(signo $sig)))), got: $how" ;;
	esac
	check "$out"
	if [ $trial_ok = 1 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
done
[ -n "$out" ] && rm -rf "$out"
[ $finished -gt 0 ] && echo "signals: $finished of $trials runs finished before their signal (checked whole)"
# Delays are drawn below the fastest full run, which a machine less loaded
# than when it was measured may beat: the runs whose signal came in the first
# quarter of that time must be cut short (half of them at least), else choreo
# is not dying of the signals at all.
if [ $early -ge 8 ] && [ $((early_finished * 2)) -gt $early ]; then
	echo "signals: FAIL $early_finished of the $early runs signalled in the first quarter of a run ended with status 0 despite their signal"
	failed=$((failed + 1))
fi

# SIGHUP, which choreo catches too, ends it the same way.
for delay in $((dur_ms / 10)) $((dur_ms / 4)); do
	trial_name="SIGHUP after $delay ms"
	trial_ok=1
	out=$fs/hup
	rm -rf "$out"
	how=$(launch "$delay" HUP "$out")
	[ "$how" = "signal $(signo HUP)" ] || fail "expected death by SIGHUP, got: $how"
	check "$out"
	if [ $trial_ok = 1 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
done

# SIGKILL at random moments: the run dies at once, and what it leaves is
# what choreo(1) says it may leave.
kills=${SIGNAL_KILLS:-10}
for ((i = 1; i <= kills; i++)); do
	delay=$(((RANDOM * 32768 + RANDOM) % (dur_ms + 1)))
	trial_name="SIGKILL after $delay ms (seed $seed)"
	trial_ok=1
	out=$fs/kill
	rm -rf "$out"
	how=$(launch "$delay" KILL "$out")
	case $how in
	"signal $(signo KILL)") ;;
	"exit 0 late" | "exit 0") ;; # ended first: checked the same
	*) fail "expected death by SIGKILL, got: $how" ;;
	esac
	check_killed "$out"
	if [ $trial_ok = 1 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
done
rm -rf "$fs/kill"

# A signal ignored by whoever started choreo stays ignored: `nohup choreo`
# must survive a hangup, and a background job of a script (SIGINT ignored)
# must not die of the terminal's ^C. The run then ends normally.
for sig in HUP INT; do
	delay=$((dur_ms / 5))
	trial_name="SIG$sig ignored by the caller, sent after $delay ms"
	trial_ok=1
	out=$fs/ign
	rm -rf "$out"
	how=$(launch "$delay" "$sig" "$out" ignore)
	case $how in
	"exit 0") ;;
	"exit 0 late") echo "signals: note: $trial_name: the run ended before the signal" ;;
	*) fail "expected the run to go on and end with status 0, got: $how (choreo replaced an ignored SIG$sig with its handler)" ;;
	esac
	check "$out"
	[ "$(ls "$out" 2>/dev/null | grep -c '^run_[0-9]*\.pov$')" = 10000 ] || [ $trial_ok = 0 ] ||
		fail "not every frame was written"
	if [ $trial_ok = 1 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
done

summary
