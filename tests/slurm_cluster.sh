# shellcheck shell=bash
# tests/slurm_cluster.sh: a private one-node Slurm cluster on this machine,
# for tests/slurm.sh and the bench's Slurm row (sourced, bash):
#
#   . tests/slurm_cluster.sh
#   slurm_cluster_start DIR [MAX_ARRAY_SIZE]   # status 0 when the node is idle
#   ... sbatch, squeue, scancel, scontrol (SLURM_CONF is exported) ...
#   slurm_cluster_stop                         # by pid: nothing left running
#
# Everything lives under DIR: munged with a key of its own (its socket, pid,
# log and seed files there), slurmctld and slurmd from Debian's slurm-wlm with
# a generated slurm.conf (free ports, proctrack/linuxproc, task/none, no
# accounting, this machine's node as `slurmd -C` describes it, SlurmUser the
# current user), their state, spool, logs and pid files. Nothing of the
# system's munge or Slurm setup is read or touched. Clients find the cluster
# by SLURM_CONF, and munge through slurm.conf's AuthInfo=socket=... When the
# cluster does not come up, slurm_cluster_why says why (the daemons' last
# words).
slurm_cluster_why=""
slurm_munged_pid="" slurm_ctld_pid="" slurm_d_pid=""

# A TCP port nobody listens on, from FIRST on.
slurm_free_port() { # FIRST
	local p
	for ((p = $1; p < $1 + 200; p++)); do
		(exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null || { echo "$p"; return 0; }
	done
	return 1
}

# Waits up to SECONDS for COMMAND to succeed.
slurm_wait_for() { # SECONDS COMMAND...
	local tenths=$(($1 * 10))
	shift
	while ! "$@" >/dev/null 2>&1; do
		tenths=$((tenths - 1))
		[ $tenths -gt 0 ] || return 1
		sleep 0.1
	done
}

slurm_cluster_start() { # DIR [MAX_ARRAY_SIZE]
	local d=$1 max_array=${2:-4} node node_name user ctld_port d_port sbin=/usr/sbin
	slurm_cluster_why=""
	local tool
	for tool in munged slurmctld slurmd; do
		[ -x "$sbin/$tool" ] || command -v "$tool" >/dev/null 2>&1 || {
			slurm_cluster_why="$tool is missing (Debian: apt-get install slurm-wlm munge)"
			return 1; }
	done
	mkdir -p "$d/munge" "$d/state" "$d/spool" "$d/log" || return 1
	chmod 700 "$d/munge"
	# munged: its own key (1024 random bytes, as mungekey makes), socket and
	# files. --force: the temporary folder's parents may be writable by others
	# (/tmp), which munged otherwise refuses.
	head -c 1024 /dev/urandom >"$d/munge/munge.key" && chmod 400 "$d/munge/munge.key" || return 1
	"$sbin/munged" --force --key-file="$d/munge/munge.key" --socket="$d/munge/socket" \
		--pid-file="$d/munge/munged.pid" --log-file="$d/munge/munged.log" \
		--seed-file="$d/munge/munged.seed" 2>"$d/munge/munged.err" || {
		slurm_cluster_why="munged did not start: $(tail -n 1 "$d/munge/munged.err")"
		return 1; }
	slurm_wait_for 5 test -s "$d/munge/munged.pid"
	slurm_munged_pid=$(cat "$d/munge/munged.pid" 2>/dev/null)
	# The node as slurmd sees this machine, less its up time.
	node=$("$sbin/slurmd" -C 2>/dev/null | sed -n 's/^\(NodeName=.*\)/\1/p')
	[ -n "$node" ] || { slurm_cluster_why="slurmd -C described no node"; return 1; }
	node_name=${node%% *} node_name=${node_name#NodeName=}
	user=$(id -un)
	ctld_port=$(slurm_free_port 16817) && d_port=$(slurm_free_port $((ctld_port + 1))) ||
		{ slurm_cluster_why="no free port"; return 1; }
	cat >"$d/slurm.conf" <<EOF
ClusterName=choreotest
SlurmctldHost=$node_name(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$d/munge/socket
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool/%n
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$d/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
MaxArraySize=$max_array
MinJobAge=2
KillWait=2
InactiveLimit=0
SlurmdTimeout=60
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$node_name Default=YES MaxTime=INFINITE State=UP
EOF
	: >"$d/plugstack.conf"
	export SLURM_CONF=$d/slurm.conf
	# -i: no state from an earlier cluster. The daemons fork off and write
	# their pid files.
	"$sbin/slurmctld" -i -f "$SLURM_CONF" 2>"$d/log/slurmctld.err" ||
		{ slurm_cluster_why="slurmctld did not start: $(tail -n 2 "$d/log/slurmctld.err" "$d/log/slurmctld.log" 2>/dev/null | tr '\n' ' ')"; return 1; }
	slurm_wait_for 10 test -s "$d/slurmctld.pid"
	slurm_ctld_pid=$(cat "$d/slurmctld.pid" 2>/dev/null)
	"$sbin/slurmd" -f "$SLURM_CONF" -N "$node_name" 2>"$d/log/slurmd.err" ||
		{ slurm_cluster_why="slurmd did not start: $(tail -n 2 "$d/log/slurmd.err" "$d/log/slurmd.log" 2>/dev/null | tr '\n' ' ')"; return 1; }
	slurm_wait_for 10 test -s "$d/slurmd.pid"
	slurm_d_pid=$(cat "$d/slurmd.pid" 2>/dev/null)
	# Ready when the node is idle.
	slurm_wait_for 30 slurm_node_idle ||
		{ slurm_cluster_why="the node did not become idle: $(sinfo -h -N -o '%T %E' 2>&1 | head -n 1); $(tail -n 2 "$d/log/slurmd.log" "$d/log/slurmctld.log" 2>/dev/null | tr '\n' ' ')"; return 1; }
}
slurm_node_idle() { [ "$(sinfo -h -N -o %T 2>/dev/null)" = idle ]; }

# Stops the daemons by their pids, slurmd first, and waits until they are gone.
slurm_cluster_stop() {
	local p
	for p in "$slurm_d_pid" "$slurm_ctld_pid" "$slurm_munged_pid"; do
		[ -n "$p" ] || continue
		kill -TERM "$p" 2>/dev/null
		slurm_wait_for 10 eval "! kill -0 $p" || kill -KILL "$p" 2>/dev/null
	done
	slurm_d_pid="" slurm_ctld_pid="" slurm_munged_pid=""
}
