# shellcheck shell=bash
# A one-node Slurm cluster on this machine, every file of it in one folder: source this file, then
#
#   cluster_start DIR     munged, slurmctld and slurmd on localhost (free ports), state, logs and pid files in
#                         DIR; exports SLURM_CONF, so sbatch, squeue, scontrol and sinfo talk to this cluster;
#                         returns once the node is idle
#   cluster_stop          cancels this cluster's jobs, ends every process cluster_start started (by pid, TERM,
#                         then KILL after 10 s) and checks none is left
#   cluster_logs          prints the tail of each daemon's log (for a failure report)
#
# An error in cluster_start ends the calling script (exit 1), whose EXIT trap should call cluster_stop, which
# stops whatever had started by then; cluster_stop itself returns 1 if a process it started is left.
#
# Needs root (slurmd runs the jobs as their submitting user; here SlurmUser=root) and Debian's slurm-wlm and
# munge (`.ci/tools slurm`). Nothing outside DIR is written; Debian's own munge and slurm services and their
# /etc files are neither used nor touched, and the cluster's ports are picked free, so a second cluster (another
# worktree's test) can run at the same time.
#
# The configuration: AuthType=auth/munge with MUNGE's socket in DIR (AuthInfo=socket=…, read by the daemons and
# the client commands alike), ProctrackType=proctrack/linuxproc and TaskPlugin=task/none (no cgroups needed),
# SelectType=select/cons_tres by core, the node's real CPU layout and memory from `slurmd -C`,
# ReturnToService=2, no accounting database (finished jobs stay visible to `scontrol show job` for MinJobAge).

CLUSTER_DIR=
CLUSTER_PIDS=() # "name:pid", in start order

cluster_say() { printf 'cluster: %s\n' "$*" >&2; }
cluster_die() {
  printf 'cluster: ERROR: %s\n' "$*" >&2
  exit 1
}

# A TCP port nothing on this machine uses (from 20000–59999), other than $1.
cluster_free_port() {
  local port tries
  for ((tries = 0; tries < 200; tries++)); do
    port=$((20000 + RANDOM % 40000))
    [[ $port != "${1:-}" ]] || continue
    # `ss` lists the sockets in use; without it, a bash /dev/tcp connect that fails means no listener there.
    if command -v ss >/dev/null 2>&1; then
      [[ -z $(ss -Htan "sport = :$port" 2>/dev/null) ]] || continue
    elif (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      continue
    fi
    printf '%s\n' "$port"
    return 0
  done
  cluster_die "no free TCP port found"
}

# Starts "$@" in the background with its output in $CLUSTER_DIR/log/NAME.out and remembers its pid. In a session
# of its own (setsid execs, so the pid is the daemon's), so a Ctrl-C at the terminal reaches only the caller,
# whose trap then stops the cluster in order: jobs first, then the daemons.
cluster_spawn() {
  local name=$1
  shift
  setsid "$@" </dev/null >"$CLUSTER_DIR/log/$name.out" 2>&1 &
  CLUSTER_PIDS+=("$name:$!")
}

# Polls "$@" (a command) every 0.2 s until it succeeds, for at most $1 seconds.
cluster_wait_for() {
  local timeout=$1 what=$2
  shift 2
  local deadline=$((SECONDS + timeout))
  until "$@" >/dev/null 2>&1; do
    ((SECONDS < deadline)) || cluster_die "$what: not ready after $timeout s"
    cluster_check_alive
    sleep 0.2
  done
}

# Fails if a daemon this cluster started has died.
cluster_check_alive() {
  local entry
  for entry in "${CLUSTER_PIDS[@]}"; do
    kill -0 "${entry#*:}" 2>/dev/null || cluster_die "${entry%%:*} (pid ${entry#*:}) has exited"
  done
}

cluster_node_idle() { [[ $(sinfo -h -N -n localhost -o '%T' 2>/dev/null) == idle ]]; }

cluster_start() {
  CLUSTER_DIR=$1
  [[ $(id -u) -eq 0 ]] || cluster_die "needs root (slurmd starts the jobs; this cluster's SlurmUser is root)"
  export PATH="$PATH:/usr/sbin:/sbin"
  local tool
  for tool in munged mungekey slurmctld slurmd sbatch scontrol sinfo scancel; do
    command -v "$tool" >/dev/null || cluster_die "$tool not found: install slurm-wlm and munge (.ci/tools slurm)"
  done
  # A job started inside another Slurm job would otherwise inherit that job's settings.
  unset "${!SLURM_@}"

  # MUNGE insists on safe permissions: its key readable by its user only, its socket's folder executable by all.
  mkdir -p "$CLUSTER_DIR"/{munge,ctld,slurmd,log}
  chmod 755 "$CLUSTER_DIR" "$CLUSTER_DIR/munge"
  mungekey --create --keyfile="$CLUSTER_DIR/munge/munge.key" 2>"$CLUSTER_DIR/log/mungekey.out" ||
    { cat "$CLUSTER_DIR/log/mungekey.out" >&2; cluster_die "mungekey failed"; }
  local sock=$CLUSTER_DIR/munge/munge.socket
  cluster_spawn munged munged --foreground --socket="$sock" --key-file="$CLUSTER_DIR/munge/munge.key" \
    --pid-file="$CLUSTER_DIR/munge/munged.pid" --log-file="$CLUSTER_DIR/log/munged.log" \
    --seed-file="$CLUSTER_DIR/munge/munged.seed"
  cluster_wait_for 20 "munged" bash -c "munge -S '$sock' -n | unmunge -S '$sock'"

  local ctld_port slurmd_port node
  ctld_port=$(cluster_free_port) || exit 1
  slurmd_port=$(cluster_free_port "$ctld_port") || exit 1
  # "NodeName=vm CPUs=2 Boards=1 SocketsPerBoard=1 CoresPerSocket=2 ThreadsPerCore=1 RealMemory=24105"
  node=$(slurmd -C | head -n 1) || cluster_die "slurmd -C failed"
  [[ $node == NodeName=* ]] || cluster_die "unexpected slurmd -C output: $node"
  node=${node#NodeName=* }

  export SLURM_CONF=$CLUSTER_DIR/slurm.conf
  cat >"$SLURM_CONF" <<EOF
# Written by tests/cluster/slurm-local.sh: a one-node cluster, everything in $CLUSTER_DIR.
ClusterName=sheepdog-test
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
# cred_expire also sets how long a requeued job waits before it may start again (default 120 s).
AuthInfo=socket=$sock,cred_expire=${CLUSTER_CRED_EXPIRE:-10}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# Schedule a batch job as soon as it is submitted or a CPU frees up (default: up to 3 s later).
SchedulerParameters=batch_sched_delay=0
MpiDefault=none
ReturnToService=2
MinJobAge=3600
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
StateSaveLocation=$CLUSTER_DIR/ctld
SlurmdSpoolDir=$CLUSTER_DIR/slurmd
SlurmctldPidFile=$CLUSTER_DIR/slurmctld.pid
SlurmdPidFile=$CLUSTER_DIR/slurmd.pid
SlurmctldLogFile=$CLUSTER_DIR/log/slurmctld.log
SlurmdLogFile=$CLUSTER_DIR/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
NodeName=localhost NodeAddr=127.0.0.1 $node State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF

  cluster_spawn slurmctld slurmctld -D -i
  cluster_wait_for 30 "slurmctld" scontrol ping
  cluster_spawn slurmd slurmd -D -N localhost
  cluster_wait_for 60 "slurmd (node localhost idle)" cluster_node_idle
  cluster_say "up in $CLUSTER_DIR (slurmctld :$ctld_port, slurmd :$slurmd_port; $node)"
}

cluster_stop() {
  [[ -n $CLUSTER_DIR ]] || return 0
  local entry pid name left=() deadline i
  # Jobs first: slurmd leaves running job steps (slurmstepd and the job's processes) alone when it stops.
  if [[ -S $CLUSTER_DIR/munge/munge.socket ]] && scontrol ping >/dev/null 2>&1; then
    scancel --full --quiet --user=root 2>/dev/null || true
    deadline=$((SECONDS + 20))
    while [[ -n $(squeue -h -o %i 2>/dev/null) ]] && ((SECONDS < deadline)); do sleep 0.2; done
  fi
  # Any job step process still there is this cluster's (slurmstepd lists them from its spool folder).
  for pid in $(scontrol listpids 2>/dev/null | awk 'NR > 1 && $1 ~ /^[0-9]+$/ { print $1 }'); do
    kill -KILL "$pid" 2>/dev/null || true
  done
  # Then the daemons, last started first.
  for ((i = ${#CLUSTER_PIDS[@]} - 1; i >= 0; i--)); do
    kill -TERM "${CLUSTER_PIDS[i]#*:}" 2>/dev/null || true
  done
  deadline=$((SECONDS + 10))
  for entry in "${CLUSTER_PIDS[@]}"; do
    name=${entry%%:*} pid=${entry#*:}
    while kill -0 "$pid" 2>/dev/null && ((SECONDS < deadline)); do sleep 0.1; done
    if kill -0 "$pid" 2>/dev/null; then
      cluster_say "$name (pid $pid) ignored TERM for 10 s: KILL"
      kill -KILL "$pid" 2>/dev/null || true
    fi
    wait "$pid" 2>/dev/null || true
    ! kill -0 "$pid" 2>/dev/null || left+=("$name:$pid")
  done
  CLUSTER_PIDS=()
  unset SLURM_CONF
  ((${#left[@]} == 0)) || {
    cluster_say "ERROR: still running: ${left[*]}"
    return 1
  }
}

cluster_logs() {
  [[ -n $CLUSTER_DIR && -d $CLUSTER_DIR/log ]] || return 0
  local f
  for f in "$CLUSTER_DIR"/log/*; do
    [[ -s $f ]] || continue
    printf '\n----- %s (last 40 lines)\n' "${f#"$CLUSTER_DIR"/}" >&2
    tail -n 40 "$f" >&2
  done
}
