# shellcheck shell=bash
# choreo-render-backend-slurm.sh: choreo-render's Slurm backend (--slurm),
# sourced by choreo-render (bash). See docs/farm.md, "On a Slurm cluster".
#
# One array job (`sbatch --array`) renders the batches: each array task a few
# consecutive batches, as many as -j gives the CPUs a task asks for (one, or
# -c N in --slurm-opts), each batch one POV-Ray run of the job
# (choreo-render-job, the same text the hosts run, written into the batch
# script), all of a task's batches at once. An array longer than the
# cluster's MaxArraySize (`scontrol show config`) is submitted as several,
# each task finding its batch by the first index of its array (the script's
# argument) plus SLURM_ARRAY_TASK_ID. The output folder is on a file system
# the nodes share: the job writes the PNGs there and the tasks' output goes
# there (DIR/png/.slurm-RUN-*), which the runner reads as it grows into
# MESSAGES and JOBLOG. A task that left frames unrendered, other than those
# that failed on an error in their scene, is submitted again (its frames not
# yet whole), at most twice. On SIGTERM the runner cancels its jobs
# (`scancel`) and waits until they are gone from the queue: the job keeps the
# frames it finished and removes its own files.
#
# Uses from choreo-render: opt, run, frame_of, prog, die, job_command (text),
# job_args, make_batches. Defines backend_slurm_* and slurm_*.

option_table+=(
	"slurm|||slurm|render on a Slurm cluster: one array job, each task a few"
	"||||batches (DIR on a file system the nodes share)"
	"slurm-opts||OPTIONS|slurm_opts|options for sbatch, e.g. '-p render --time=1:00:00'"
	"slurm-frames||N|slurm_frames|at most N frames an array task (default: the frames"
	"||||spread over the cluster's CPUs)"
	"slurm-script|||slurm_script|print the batch script instead of submitting it"
)
backend_picks+=("slurm slurm" "slurm_script slurm")

# The options for sbatch, as words (no quoting: partitions, times and
# accounts hold no blanks).
slurm_args=()
# The CPUs an array task asks for (-c N in --slurm-opts, else 1).
slurm_task_cpus=1

backend_slurm_prepare() {
	local word next=""
	[ -z "${opt[hosts]:-}" ] || usage_error "--slurm and --hosts: one or the other"
	case ${opt[slurm_opts]:-} in
	*"'"* | *'"'* | *'\'* | *'$'* | *'`'* | *';'* | *'&'* | *'|'* | *'<'* | *'>'* | *$'\n'*)
		usage_error "--slurm-opts takes plain sbatch options (no quotes or shell characters)" ;;
	esac
	# shellcheck disable=SC2206 # plain options, checked: split on blanks
	slurm_args=(${opt[slurm_opts]:-})
	for word in "${slurm_args[@]}"; do
		case $next$word in
		-c | --cpus-per-task) next=$word ;;
		-c?* | --cpus-per-task=?*) slurm_task_cpus=${word#-c} slurm_task_cpus=${slurm_task_cpus#--cpus-per-task=} next="" ;;
		-a* | --array*) usage_error "--slurm-opts: choreo-render makes the array itself ('$word')" ;;
		-o | -o?* | --output* | -e | -e?* | --error* | -D | -D?* | --chdir*)
			usage_error "--slurm-opts: choreo-render sets the output and the folder of the tasks ('$word')" ;;
		*) [ -z "$next" ] || { slurm_task_cpus=$word next=""; } ;;
		esac
	done
	[[ $slurm_task_cpus == +([0-9]) ]] && [ "$slurm_task_cpus" -gt 0 ] ||
		usage_error "--slurm-opts: bad CPU count '$slurm_task_cpus'"
	if [ -n "${opt[slurm_frames]:-}" ]; then
		[[ ${opt[slurm_frames]} == +([0-9]) ]] && [ "${opt[slurm_frames]}" -gt 0 ] ||
			usage_error "bad --slurm-frames '${opt[slurm_frames]}': a number of frames, at least 1"
	fi
	[ "${opt[slurm_script]:-}" = 1 ] && return 0
	for word in sbatch squeue scancel scontrol sinfo; do
		command -v "$word" >/dev/null 2>&1 ||
			die 3 "$word is missing: --slurm submits through Slurm's commands (Debian: apt-get install slurm-client)"
	done
}
backend_slurm_batch_limit() { echo 24; }
backend_slurm_where() {
	local how=${opt[slurm_opts]:-the default partition}
	echo "Slurm ($how, $slurm_task_cpus CPU a task)"
}

# POV-Ray runs at once in an array task: -j of the CPUs it asks for.
slurm_runs_per_task() {
	local runs=${opt[jobs]%\%}
	case ${opt[jobs]} in *%) runs=$(( (slurm_task_cpus * runs + 99) / 100 )) ;; esac
	[ "$runs" -ge 1 ] || runs=1
	echo "$runs"
}

# The CPUs of the cluster's nodes, as sinfo counts them (1 when it says
# nothing).
slurm_cluster_cpus() {
	local cpus
	cpus=$(sinfo -h -N -o '%N %c' 2>/dev/null | sort -u | awk '{ n += $2 } END { print n + 0 }')
	[ "${cpus:-0}" -gt 0 ] 2>/dev/null || cpus=1
	echo "$cpus"
}

# Job slots for make_batches, for TODO frames: a task's runs for every task
# the cluster's CPUs hold at once; with --slurm-frames, batches of a task's
# frames over its runs.
backend_slurm_slots() { # TODO
	local runs per tasks
	runs=$(slurm_runs_per_task)
	if [ -n "${opt[slurm_frames]:-}" ]; then
		per=$(( (opt[slurm_frames] + runs - 1) / runs ))
		echo $(( ($1 + per - 1) / per ))
		return
	fi
	tasks=1 # --slurm-script where no cluster answers: one task
	! command -v sinfo >/dev/null 2>&1 || tasks=$(( $(slurm_cluster_cpus) / slurm_task_cpus ))
	[ "$tasks" -ge 1 ] || tasks=1
	echo $((runs * tasks))
}

# The batches a task holds: its runs, and with --slurm-frames no more frames
# than that (batches of SIZE frames).
slurm_batches_per_task() { # SIZE
	local per
	per=$(slurm_runs_per_task)
	if [ -n "${opt[slurm_frames]:-}" ]; then
		local fit=$((opt[slurm_frames] / $1))
		[ "$fit" -ge 1 ] || fit=1
		[ "$fit" -ge "$per" ] || per=$fit
	fi
	echo "$per"
}

# The batch script for BATCH..., BATCHES_A_TASK of them an array task, on
# standard output: the job's text, each batch's frames and job arguments,
# each task's first batch, and for a hand submission #SBATCH lines (its
# name, folder, output, the --slurm-opts and, when one array holds it, the
# array).
slurm_script() { # BATCHES_A_TASK BATCH...
	local per=$1 b here=$PWD tasks i max_array=""
	local -a command args firsts=()
	shift
	job_command command text
	tasks=$(( ($# + per - 1) / per ))
	for ((i = 0; i < tasks; i++)); do firsts+=($((i * per))); done
	[ "${opt[slurm_script]:-}" != 1 ] || ! command -v scontrol >/dev/null 2>&1 || max_array=$(slurm_max_array)
	cat <<EOF
#!/bin/bash
# choreo-render's batch script: $# batches of ${run[name]} at ${run[width]}x${run[height]} in an array of $tasks tasks
# (each task a few batches of consecutive frames, rendered at once; each
# batch one POV-Ray run of choreo-render-job, whose text is below), in
# $here, which every node must see.
# choreo-render --slurm submits it; by hand: \`sbatch THIS_FILE\` when one
# array holds every task, else an array at a time, each given the index of
# its first task: \`sbatch --array=0-K THIS_FILE FIRST\` (K < MaxArraySize).
# A requeued task renders only the batches whose frames are not all in place.
#SBATCH --job-name=choreo-${run[name]}
#SBATCH --chdir=$here
#SBATCH --output=$here/.slurm-%A_%a.out
EOF
	[ ${#slurm_args[@]} = 0 ] || echo "#SBATCH ${slurm_args[*]}"
	if [ -n "$max_array" ] && [ "$tasks" -le "$max_array" ]; then echo "#SBATCH --array=0-$((tasks - 1))"; fi
	printf 'cd %q || exit 1\n' "$here"
	echo "batch_frames=("
	for b; do printf '%q\n' "${b#*/}"; done
	echo ")"
	echo "batch_args=("
	for b; do
		job_args args "$b"
		printf '%q\n' "$(printf '%q ' "${args[@]}")"
	done
	echo ")"
	echo "task_first=(${firsts[*]})"
	printf 'IFS= read -r -d "" job <<'\''CHOREO_RENDER_JOB'\'' || :\n%s\nCHOREO_RENDER_JOB\n' "${command[2]}"
	cat <<'EOF'
task=$(( ${1:-0} + ${SLURM_ARRAY_TASK_ID:-0} ))
[ "$task" -lt ${#task_first[@]} ] || { echo "choreo-render: no task $task in this script"; exit 1; }
last=${task_first[task + 1]:-${#batch_frames[@]}}
pids=() seqs=() starts=()
trap 'kill -TERM "${pids[@]}" 2>/dev/null; wait; exit 143' TERM INT
for ((b = task_first[task]; b < last; b++)); do
	IFS=/ read -r -a frames <<<"${batch_frames[b]}"
	done_n=0
	for f in "${frames[@]}"; do [ ! -s "$f.png" ] || done_n=$((done_n + 1)); done
	[ "$done_n" -lt ${#frames[@]} ] || continue # rendered before a requeue
	eval "args=(${batch_args[b]})"
	bash -c "$job" choreo-render-job "${args[@]}" &
	pids+=($!) seqs+=($((b + 1))) starts+=(${EPOCHREALTIME/./})
done
status=0
for ((i = 0; i < ${#pids[@]}; i++)); do
	wait "${pids[i]}"
	s=$?
	[ $s = 0 ] || status=1
	took=$((${EPOCHREALTIME/./} - starts[i]))
	printf 'choreo-render-joblog %d\t%s\t%d.%03d\t%d.%03d\t0\t0\t%d\t%d\tchoreo-render-job %s\n' \
		"${seqs[i]}" "$HOSTNAME" $((starts[i] / 1000000)) $((starts[i] % 1000000 / 1000)) \
		$((took / 1000000)) $((took % 1000000 / 1000)) $((s > 128 ? 0 : s)) \
		$((s > 128 ? s - 128 : 0)) "${batch_frames[seqs[i] - 1]}"
done
echo "choreo-render-task-done $task $status"
exit $status
EOF
}

slurm_max_array() {
	local max
	max=$(scontrol show config 2>/dev/null | sed -n 's/^MaxArraySize *= *\([0-9]*\).*/\1/p')
	[ "${max:-0}" -gt 0 ] 2>/dev/null || max=1001 # Slurm's default
	echo "$max"
}

# The runner's state: the array jobs of this try, and what their output
# files have said so far.
slurm_jobs=() slurm_done=0
declare -A slurm_fd=() slurm_partial=()

# Submits SCRIPT's TASKS tasks, MaxArraySize at a time; their job ids into
# slurm_jobs. When sbatch refuses one, its own message, on one line, and
# status 1.
slurm_submit() { # SCRIPT TASKS ID TRY
	local max first out
	max=$(slurm_max_array)
	for ((first = 0; first < $2; first += max)); do
		local last=$(($2 - 1 < first + max - 1 ? $2 - 1 : first + max - 1))
		out=$(sbatch --parsable --job-name="choreo-${run[name]}" --chdir="$PWD" --open-mode=append \
			--output="$PWD/.slurm-$3-$4-$first-%a.out" --array=0-$((last - first)) \
			"${slurm_args[@]}" "$1" "$first" 2>&1) || {
			echo "$prog: error: Slurm refused the job: ${out//$'\n'/; }" >&2
			return 1
		}
		slurm_jobs+=("${out%%;*}")
	done
}

# The new whole lines of the tasks' output files (ID, TRY): job-log lines
# into JOBLOG, a task's last line counted in slurm_done, the rest into
# MESSAGES.
slurm_forward() { # MESSAGES JOBLOG ID TRY
	local f line
	for f in .slurm-"$3-$4"-*.out; do
		[ -e "$f" ] || continue
		[ -n "${slurm_fd[$f]:-}" ] || { exec {slurm_fd[$f]}<"$f" || continue; slurm_partial[$f]=""; }
		while IFS= read -r line <&"${slurm_fd[$f]}"; do
			line=${slurm_partial[$f]}$line slurm_partial[$f]=""
			case $line in
			'choreo-render-joblog '*) printf '%s\n' "${line#choreo-render-joblog }" >>"$2" ;;
			'choreo-render-task-done '*) slurm_done=$((slurm_done + 1)) ;;
			*) printf '%s\n' "$line" >>"$1" ;;
			esac
		done
		slurm_partial[$f]+=$line
	done
}

# Status 0 while a job of slurm_jobs is in the queue (or the queue cannot be
# read: the controller busy).
slurm_queued() {
	local out
	[ ${#slurm_jobs[@]} -gt 0 ] || return 1
	local IFS=,
	out=$(squeue -h -o %i -j "${slurm_jobs[*]}" 2>&1) && [ -z "$out" ] && return 1
	case $out in *'Invalid job id'*) return 1 ;; esac
	return 0
}

# On SIGTERM: the jobs cancelled, and waited for until they have left the
# queue (the job keeps its finished frames and removes its files), at most a
# minute. Also a job that sbatch had submitted when the signal came, before
# its id was known: by its script's name.
slurm_cancel() {
	local i id command
	while read -r id command; do
		[[ $command != *.slurm-"${run[id]}"-* ]] || slurm_jobs+=("$id")
	done < <(squeue -h -u "$(id -un)" -n "choreo-${run[name]}" -o '%A %o' 2>/dev/null)
	[ ${#slurm_jobs[@]} = 0 ] || scancel "${slurm_jobs[@]}" 2>/dev/null
	for ((i = 0; i < 600; i++)); do
		slurm_queued || break
		read -r -t 0.1 -u "$slurm_tick"
	done
	slurm_close
	rm -f .slurm-"${run[id]}"-*
	exit 143
}
slurm_close() {
	local f
	for f in "${!slurm_fd[@]}"; do exec {slurm_fd[$f]}<&-; done
	slurm_fd=() slurm_partial=()
}

# The frames of BATCH... that are not whole yet and did not fail on their
# scene (a "failed on" line not after a "trying again" of the same frame, in
# the try's output), into VAR.
slurm_left() { # VAR MESSAGES BATCH...
	local -n left_out=$1
	local messages=$2 b s line
	local -a frames
	local -A scene_failed=() retried=()
	shift 2
	while IFS= read -r line; do
		s=${line#*(} s=${s%%.pov)*}
		case $line in
		*'; trying again ('*) retried[$s]=1 ;;
		*' failed on '*) [ -n "${retried[$s]:-}" ] || scene_failed[$s]=1 ;;
		esac
	done < <(grep '^choreo-render: frame ' -- "$messages" 2>/dev/null)
	left_out=()
	for b; do
		IFS=/ read -r -a frames <<<"${b#*/}"
		for s in "${frames[@]}"; do
			[ -s "$s.png" ] || [ -n "${scene_failed[$s]:-}" ] || left_out+=("$s")
		done
	done
}

# With --slurm-script, instead of a run: the batch script of BATCH... on
# standard output, status 0; else status 1.
backend_slurm_instead() { # BATCH...
	local -a first_frames
	[ "${opt[slurm_script]:-}" = 1 ] || return 1
	IFS=/ read -r -a first_frames <<<"${1#*/}"
	slurm_script "$(slurm_batches_per_task ${#first_frames[@]})" "$@"
}

# Submits the batches, waits, forwards the tasks' output; the frames a task
# left are submitted again, at most twice (their master scenes, which
# make_batches writes, removed at the end). Status 4 when a batch script
# cannot be written or sbatch refuses it (said on standard error).
backend_slurm_run() { # MESSAGES JOBLOG BATCH...
	local messages=$1 joblog=$2 try script per tasks s b slurm_tick handed=0
	local -a batches left first_frames
	local -A first_masters=()
	local -a retry_masters=()
	shift 2
	batches=("$@")
	for b; do [ -z "${b%%/*}" ] || first_masters[${b%%/*}]=1; done
	IFS=/ read -r -a first_frames <<<"${batches[0]#*/}"
	per=$(slurm_batches_per_task ${#first_frames[@]})
	exec {slurm_tick}<> <(:) # read -t on it waits (and a signal ends the wait)
	trap slurm_cancel TERM
	for ((try = 0; try <= 2; try++)); do
		script=.slurm-${run[id]}-$try.sh
		slurm_script "$per" "${batches[@]}" >"$script" ||
			{ echo "$prog: error: cannot write '$script' in ${run[outdir]}/png" >&2; rm -f -- "$script"; handed=4; break; }
		tasks=$(( (${#batches[@]} + per - 1) / per ))
		slurm_jobs=() slurm_done=0
		slurm_submit "$script" "$tasks" "${run[id]}" "$try" || { slurm_cancel_quietly; rm -f -- "$script"; handed=4; break; }
		local try_messages=.slurm-${run[id]}-$try.messages looks=0
		: >"$try_messages"
		# Done when every task has said its last line, or (a task killed,
		# its node gone) when the queue holds none of the jobs: squeue a
		# look in four.
		while :; do
			slurm_forward "$try_messages" "$joblog" "${run[id]}" "$try"
			[ "$slurm_done" -lt "$tasks" ] || break
			if [ $((looks++ % 4)) = 0 ]; then slurm_queued || break; fi
			read -r -t 0.25 -u "$slurm_tick"
		done
		slurm_forward "$try_messages" "$joblog" "${run[id]}" "$try"
		slurm_close
		cat -- "$try_messages" >>"$messages"
		slurm_left left "$try_messages" "${batches[@]}"
		rm -f -- "$script" "$try_messages" .slurm-"${run[id]}-$try"-*.out
		[ ${#left[@]} -gt 0 ] && [ $try -lt 2 ] || break
		for s in "${left[@]}"; do
			echo "$prog: frame ${frame_of[$s]} ($s.pov) left by its Slurm task; trying again ($((try + 1)) of 2)"
		done >>"$messages"
		make_batches batches left "$(backend_slurm_slots ${#left[@]})" "$(backend_slurm_batch_limit)"
		IFS=/ read -r -a first_frames <<<"${batches[0]#*/}"
		per=$(slurm_batches_per_task ${#first_frames[@]})
		for b in "${batches[@]}"; do
			[ -z "${b%%/*}" ] || [ -n "${first_masters[${b%%/*}]:-}" ] || retry_masters+=("../${b%%/*}")
		done
	done
	trap - TERM
	[ ${#retry_masters[@]} = 0 ] || rm -f -- "${retry_masters[@]}"
	return $handed
}
slurm_cancel_quietly() {
	[ ${#slurm_jobs[@]} = 0 ] || scancel "${slurm_jobs[@]}" 2>/dev/null
}

# After SIGINT/SIGTERM/SIGHUP: the runner cancelled the jobs; nothing is
# left elsewhere.
backend_slurm_stop() { :; }
