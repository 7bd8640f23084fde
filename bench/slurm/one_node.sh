# A one-node Slurm of its own, in a folder: munge key, slurm.conf, state,
# spool, sockets and logs all under it, ports of its own, loopback only. It
# never reads or touches /etc/munge, /etc/slurm or a munged/slurmctld/slurmd
# already running: every daemon it starts is stopped by its PID.
# Sourced by tests/slurm/cluster_test.sh and bench/slurm/overhead.sh:
#   . bench/slurm/one_node.sh
#   one_node_start DIR      # writes DIR/slurm.conf, starts the daemons, waits until the node is idle;
#                           # exports SLURM_CONF; returns non-zero with the reason on stderr
#   one_node_stop           # stops what one_node_start started (safe to call twice; use it in a trap)
# Needs root (slurmd starts jobs as their user) and the slurm-wlm and munge
# packages (./setup.sh test installs them).

ONE_NODE_PIDS=()

one_node_fail() {
  echo "one_node: $*" >&2
  return 1
}

# A TCP port on 127.0.0.1 nobody listens on, from $1 upwards.
one_node_free_port() {
  local p=$1
  while [ -n "$(ss -Hltn "sport = :$p" 2>/dev/null)" ] || [ -n "$(ss -Hltn "sport = :$((p + 1))" 2>/dev/null)" ]; do
    p=$((p + 2))
  done
  echo "$p"
}

# Waits up to $2 seconds for the command $1 to succeed.
one_node_wait() {
  local what=$1 secs=$2 i
  for ((i = 0; i < secs * 10; i++)); do
    if eval "$what" >/dev/null 2>&1; then return 0; fi
    sleep 0.1
  done
  return 1
}

# The configuration: one node (this host, at 127.0.0.1) with every core, one partition.
one_node_conf() {
  local dir=$1 host=$2 port=$3 cpus
  cpus=$(nproc)
  cat >"$dir/slurm.conf" <<EOF
# Written by bench/slurm/one_node.sh: a one-node test cluster, nothing shared with the system's Slurm.
ClusterName=forager-one-node
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmdParameters=config_overrides
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
# sbatch --wait sleeps 2 s, then 4 times longer (up to 32 s) while under MinJobAge/2: 4 keeps it at 2 s
MinJobAge=4
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=one Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
}

# munged with a key of its own, on a socket in the folder.
one_node_munged() {
  local dir=$1
  mkdir -p "$dir/munge"
  chmod 700 "$dir/munge"
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
  munged --foreground --force --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" \
    >"$dir/munge/munged.out" 2>&1 &
  ONE_NODE_PIDS+=($!)
  one_node_wait "[ -S '$dir/munge/munge.socket' ]" 10 ||
    one_node_fail "munged did not start: $(tail -3 "$dir/munge/munged.log" "$dir/munge/munged.out" 2>/dev/null)"
}

# Daemons an earlier run in this folder left behind (killed before its trap
# ran): their pid files are here and their command lines name this folder.
# Stops the processes of this folder's jobs (slurmstepd and the job's own keep
# SLURM_CONF of this folder in their environment; sbatch passes it on) and
# waits for them. WHOSE names them in the message.
one_node_stop_jobs() {
  local dir=$1 whose=$2 f pid pids=()
  for f in /proc/[0-9]*/environ; do
    pid=${f#/proc/}
    pid=${pid%/environ}
    [ "$pid" != $$ ] && [ "$pid" != "$PPID" ] || continue
    tr '\0' '\n' 2>/dev/null <"$f" | grep -qxF "SLURM_CONF=$dir/slurm.conf" || continue
    if grep -q '^slurmstepd' "/proc/$pid/cmdline" 2>/dev/null || tr '\0' '\n' 2>/dev/null <"$f" | grep -q '^SLURM_JOB_ID='; then
      echo "one_node: stopping PID $pid, a job of $whose in $dir" >&2
      kill "$pid" 2>/dev/null && pids+=("$pid")
    fi
  done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
}

one_node_stop_stale() {
  local dir=$1 f pid
  # Its jobs still running first.
  one_node_stop_jobs "$dir" "an earlier run"
  for f in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [ -f "$f" ] || continue
    pid=$(cat "$f")
    if [ -n "$pid" ] && tr '\0' ' ' 2>/dev/null <"/proc/$pid/cmdline" | grep -qF "$dir/"; then
      echo "one_node: stopping PID $pid left by an earlier run in $dir" >&2
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    fi
  done
}

one_node_start() {
  local dir host port b
  dir=$(mkdir -p "$1" && cd "$1" && pwd)
  [ "$(id -u)" = 0 ] || { one_node_fail "needs root (slurmd runs jobs as their user), running as $(id -un)"; return 1; }
  for b in munged slurmctld slurmd sbatch sinfo scontrol ss; do
    command -v "$b" >/dev/null || { one_node_fail "no '$b' on PATH: run ./setup.sh test (slurm-wlm, munge)"; return 1; }
  done
  one_node_stop_stale "$dir"
  # A clean folder each time: no state of an earlier run (its jobs, its node) comes back.
  rm -rf "$dir/state" "$dir/spool" "$dir/munge" "$dir"/*.log "$dir"/*.pid
  mkdir -p "$dir/state" "$dir/spool"
  host=$(hostname -s)
  # Ports from the folder's name, so two build folders (release, asan) never share them.
  port=$(one_node_free_port $((20000 + $(printf '%s' "$dir" | cksum | cut -d' ' -f1) % 20000 / 2 * 2)))
  one_node_conf "$dir" "$host" "$port"
  export SLURM_CONF=$dir/slurm.conf
  one_node_munged "$dir" || return 1
  slurmctld -D -f "$SLURM_CONF" >"$dir/slurmctld.out" 2>&1 &
  ONE_NODE_PIDS+=($!)
  one_node_wait "scontrol ping | grep -q UP" 20 ||
    { one_node_fail "slurmctld did not answer on port $port: $(tail -5 "$dir/slurmctld.log" "$dir/slurmctld.out" 2>/dev/null)"; return 1; }
  slurmd -D -f "$SLURM_CONF" -N "$host" >"$dir/slurmd.out" 2>&1 &
  ONE_NODE_PIDS+=($!)
  one_node_wait "sinfo -h -N -o %t | grep -qx idle" 30 ||
    { one_node_fail "node $host not idle: $(sinfo -h -N -o '%t %E' 2>&1) $(tail -5 "$dir/slurmd.log" "$dir/slurmd.out" 2>/dev/null)"; return 1; }
  ONE_NODE_DIR=$dir
}

# Cancels the cluster's jobs (a test that failed or was stopped mid-array
# leaves them running), stops what is left of them, then the daemons in the
# reverse order, each by its PID, and waits for it.
one_node_stop() {
  local i pid
  if [ -n "${ONE_NODE_DIR:-}" ]; then
    squeue -h -o %A 2>/dev/null | xargs -r scancel --quiet --full 2>/dev/null || true
    for _ in $(seq 50); do [ -z "$(squeue -h -o %A 2>/dev/null)" ] && break; sleep 0.1; done
    one_node_stop_jobs "$ONE_NODE_DIR" "this run"
  fi
  for ((i = ${#ONE_NODE_PIDS[@]} - 1; i >= 0; i--)); do
    pid=${ONE_NODE_PIDS[i]}
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  ONE_NODE_PIDS=()
  ONE_NODE_DIR=""
}
