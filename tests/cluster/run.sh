#!/usr/bin/env bash
# The sweep on a real Slurm: `make test-cluster` runs this as root, with SHEEPDOG set to the CLI built from the
# current sources.
#
#   SHEEPDOG=target/debug/sheepdog tests/cluster/run.sh
#
# 1. starts a one-node Slurm cluster in a temporary folder (tests/cluster/slurm-local.sh: munged, slurmctld,
#    slurmd on localhost, free ports, nothing outside the folder);
# 2. submits examples/slurm/sweep.sbatch as a job array of SHARDS tasks of 1 CPU each, for a small sweep
#    (SWEEP_ARGS), and waits for every task to complete;
# 3. checks each task's log: it ran its own shard, on 1 thread (the CPUs Slurm granted, not the machine's cores);
# 4. requeues one task after cutting its CSV back to a partial line (what a task killed mid-write leaves) and
#    checks the requeued task repaired the line, ran only the missing runs and wrote the same file again;
#    deletes another shard and re-runs that task alone, as a user would after a failure (with SHARDS set; the
#    script must refuse without it);
# 5. merges the shards with `sheepdog merge … $SWEEP_ARGS` and checks the file is byte for byte the
#    single-machine `sheepdog sweep $SWEEP_ARGS`; and that a merge without one shard is refused (exit 2) and
#    writes nothing;
# 6. shuts the cluster down (also on failure or Ctrl-C) and removes the folder.
#
# Environment: SHEEPDOG (required), SHARDS (4), SWEEP_ARGS (a small sweep), JOB_TIMEOUT (300 s),
# KEEP_CLUSTER_DIR=1 (keep the folder, e.g. to read the logs). On failure it prints the daemons' logs and the
# tasks' output.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
# shellcheck source=tests/cluster/slurm-local.sh
source "$here/slurm-local.sh"

SHARDS=${SHARDS:-4}
SWEEP_ARGS=${SWEEP_ARGS:---model paper --n 10,20 --rho 0.001,0.0012 --methods fat,reverse,jump --dogs 1,2 --fat-dogs shared,partitioned --trials 8 --max-steps 2000 --seed 3}
JOB_TIMEOUT=${JOB_TIMEOUT:-300}
SBATCH_SCRIPT=$root/examples/slurm/sweep.sbatch
REQUEUED_TASK=2

say() { printf 'test-cluster: %s\n' "$*" >&2; }
failure=
fail() {
  failure=$*
  printf 'test-cluster: FAILED: %s\n' "$*" >&2
  exit 1
}

[[ -n ${SHEEPDOG:-} ]] || fail "set SHEEPDOG to the sheepdog binary (make test-cluster does)"
SHEEPDOG=$(realpath "$SHEEPDOG")
[[ -x $SHEEPDOG ]] || fail "SHEEPDOG=$SHEEPDOG is not an executable"
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null 2>&1 || fail "needs root (slurmd runs the jobs) and there is no sudo"
  say "not root: running under sudo"
  exec sudo --preserve-env=SHEEPDOG,SHARDS,SWEEP_ARGS,JOB_TIMEOUT,KEEP_CLUSTER_DIR,TMPDIR "$0" "$@"
fi
read -r -a sweep_args <<<"$SWEEP_ARGS"

dir=$(mktemp -d "${TMPDIR:-/tmp}/sheepdog-cluster.XXXXXX")
job=$dir/job
shards=$job/shards
status=1
cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  ((status == 0)) || cluster_logs
  if ((status != 0)) && [[ -d $job ]]; then
    for f in "$job"/task-*.out; do
      [[ -f $f ]] && { printf '\n----- %s\n' "${f#"$dir"/}" >&2; cat "$f" >&2; }
    done
  fi
  cluster_stop || rc=1
  if [[ ${KEEP_CLUSTER_DIR:-} == 1 ]]; then say "kept $dir"; else rm -rf "$dir"; fi
  # The verdict again, below the logs.
  ((rc == 0)) || printf '\ntest-cluster: FAILED: %s\n' "${failure:-see the first error above}" >&2
  exit "$rc"
}
trap cleanup EXIT
trap 'failure="interrupted (SIGINT)"; exit 130' INT
trap 'failure="terminated (SIGTERM)"; exit 143' TERM

# ------------------------------------------------------------------------- job helpers
# Waits until no task of job $1 is pending or running.
wait_job() {
  local id=$1 deadline=$((SECONDS + JOB_TIMEOUT))
  while [[ -n $(squeue -h -j "$id" -o %i 2>/dev/null) ]]; do
    ((SECONDS < deadline)) || {
      squeue -j "$id" >&2 || true
      fail "job $id not finished after $JOB_TIMEOUT s"
    }
    cluster_check_alive
    sleep 0.2
  done
}

# Returns once the wall-clock second has changed: call it after wait_job, before starting a job id again. When a
# job ends, slurmd revokes its credential, stamped with the second slurmctld asked for the end, and refuses any
# later launch of that job id whose credential is not newer (slurm 22.05 cred_revoked(): ctime <= revoked, both
# whole seconds): "error: Job N already killed, do not launch batch job" in slurmd.log, and the task ends FAILED
# 1:0. Slurm itself delays a requeued job by ~cred_expire seconds (its BeginTime) for this; this test starts it
# at once (StartTime=now), so a task that ended less than a second earlier (it finished last, as happens under
# load) was refused. wait_job has returned, so that second is at most now's: after the next tick, a new
# credential is newer.
next_second() {
  local t
  t=$(date +%s)
  while (($(date +%s) <= t)); do sleep 0.05; done
}

# "task state exit-code" per task of job $1, e.g. "2 COMPLETED 0:0".
task_states() {
  scontrol -o show job "$1" | awk '{
    t = s = e = "?"
    for (i = 1; i <= NF; i++) {
      if ($i ~ /^ArrayTaskId=/) t = substr($i, 13)
      else if ($i ~ /^JobState=/) s = substr($i, 10)
      else if ($i ~ /^ExitCode=/) e = substr($i, 10)
    }
    print t, s, e }' | sort -n
}

# Fails unless the tasks of job $1 ended as $2 ("task state exit-code" lines; default: 1..SHARDS completed).
check_tasks() {
  local states want=${2:-$(for ((i = 1; i <= SHARDS; i++)); do echo "$i COMPLETED 0:0"; done)}
  states=$(task_states "$1")
  [[ $states == "$want" ]] ||
    fail "job $1: tasks (task, state, exit code) ended as"$'\n'"$states"$'\n'"not as"$'\n'"$want"
}

# Submits the job array script with sbatch options "$@" (1 CPU a task) and prints the job id. The sweep's
# settings travel in the environment (sbatch passes it on: --export=ALL is its default); options given here
# override the script's own #SBATCH lines, as a user's would.
submit() {
  local id
  id=$(cd "$job" && SHEEPDOG=$SHEEPDOG OUT=$shards SWEEP_ARGS=$SWEEP_ARGS \
    sbatch --parsable --cpus-per-task=1 --time=00:10:00 --output="$job/task-%a.out" "$@" "$SBATCH_SCRIPT") ||
    fail "sbatch $* failed"
  printf '%s\n' "${id%%;*}"
}

# The last "sweep: model …" line of a task's log. This test reads two lines `sheepdog sweep` prints on stderr:
#   sweep: model M, dog start S[, M 1,2], C cells × M methods × T trials, shard i/n: R runs, D already in FILE, P to run on K threads
#   sweep: removed a partial last line (B bytes) from FILE
sweep_line() { grep '^sweep: model ' "$job/task-$1.out" | tail -n 1; }

# ------------------------------------------------------------------------- the test
start=$SECONDS
cluster_start "$dir"
say "cluster up in $((SECONDS - start)) s"

mkdir -p "$job"
submitted=$SECONDS
jobid=$(submit --array=1-"$SHARDS")
say "submitted job array $jobid: $SHARDS tasks of 1 CPU"
wait_job "$jobid"
check_tasks "$jobid"
say "all $SHARDS tasks completed in $((SECONDS - submitted)) s"

shard_files=()
for ((i = 1; i <= SHARDS; i++)); do
  f=$shards/shard-$i-of-$SHARDS.csv
  [[ -f $f ]] || fail "task $i wrote no $f"
  shard_files+=("$f")
  line=$(sweep_line "$i")
  [[ $line == *"shard $i/$SHARDS:"*" to run on 1 threads" ]] ||
    fail "task $i did not run shard $i/$SHARDS on 1 thread (its --cpus-per-task): '$line'"
done
say "each task ran its own shard on 1 thread"

# Requeue: cut the shard back to a partial line, as a task killed mid-write leaves it, and requeue that task.
victim=${shard_files[REQUEUED_TASK - 1]}
rows=$(($(wc -l <"$victim") - 1))
((rows >= 2)) || fail "shard $REQUEUED_TASK has only $rows rows: pick a bigger sweep"
cp "$victim" "$dir/victim.orig"
keep=$(head -n "$rows" "$victim" | wc -c) # the header and all rows but the last
head -c "$((keep - 10))" "$dir/victim.orig" >"$victim"    # …and the row before loses its last 10 bytes
# A requeued job waits for a begin time ~20 s ahead (a margin for the old credential to expire); our one node
# has nothing else to do, so start it now, once its first run's second has passed (next_second).
next_second
scontrol requeue "${jobid}_$REQUEUED_TASK" || fail "scontrol requeue failed"
scontrol update JobId="${jobid}_$REQUEUED_TASK" StartTime=now || fail "scontrol update StartTime failed"
wait_job "$jobid"
check_tasks "$jobid"
line=$(sweep_line "$REQUEUED_TASK")
grep -q "^sweep: removed a partial last line" "$job/task-$REQUEUED_TASK.out" ||
  fail "the requeued task did not repair the partial line"
[[ $line == *", $((rows - 2)) already in "*", 2 to run on 1 threads" ]] ||
  fail "the requeued task should have found $((rows - 2)) rows and run the 2 missing ones: '$line'"
grep -q '(restart 1)' "$job/task-$REQUEUED_TASK.out" || fail "task $REQUEUED_TASK's log shows no restart"
cmp -s "$victim" "$dir/victim.orig" || fail "the requeued task's CSV differs from the one it first wrote"
say "the requeued task repaired its CSV and ran only the 2 missing runs: the same file again"

# Re-running one lost shard as a job of its own needs SHARDS (the array is smaller than the sweep); without it
# the script refuses to run a shard of the wrong sweep.
lost=$((SHARDS > 2 ? 3 : SHARDS))
lost_csv=${shard_files[lost - 1]}
mv "$lost_csv" "$dir/lost.orig"
id=$(submit --array="$lost")
wait_job "$id"
check_tasks "$id" "$lost FAILED 2:0"
grep -q "sweep.sbatch: ERROR: task $lost is not a shard of 1..1" "$job/task-$lost.out" ||
  fail "task $lost without SHARDS did not fail with the script's own error"
[[ ! -e $lost_csv ]] || fail "task $lost without SHARDS wrote $lost_csv"
id=$(SHARDS=$SHARDS submit --array="$lost")
wait_job "$id"
check_tasks "$id" "$lost COMPLETED 0:0"
cmp -s "$lost_csv" "$dir/lost.orig" || fail "shard $lost, re-run on its own, differs from the first run"
say "shard $lost re-run alone: refused without SHARDS, the same file with SHARDS=$SHARDS"

single=$dir/single.csv
merged=$dir/merged.csv
"$SHEEPDOG" sweep "${sweep_args[@]}" --quiet --out "$single" 2>"$dir/single.err" ||
  { cat "$dir/single.err" >&2; fail "the single-machine sweep failed"; }
total=$(($(wc -l <"$single") - 1))
"$SHEEPDOG" merge "${shard_files[@]}" --out "$merged" "${sweep_args[@]}" 2>"$dir/merge.err" ||
  { cat "$dir/merge.err" >&2; fail "sheepdog merge refused the shards"; }
cmp "$merged" "$single" || fail "the merged shards differ from the single-machine sweep"
say "merged $SHARDS shards: byte for byte the single-machine sweep's $total runs ($(sed -n 's/.* to run on \([0-9]*\) threads$/\1/p' "$dir/single.err") threads)"
rc=0
"$SHEEPDOG" merge "${shard_files[@]:1}" --out "$dir/incomplete.csv" "${sweep_args[@]}" 2>"$dir/incomplete.err" || rc=$?
if ((rc != 2)) || ! grep -q '^sheepdog: error: missing ' "$dir/incomplete.err" || [[ -e $dir/incomplete.csv ]]; then
  cat "$dir/incomplete.err" >&2
  fail "a merge without shard 1 should be refused (exit 2, 'missing …', nothing written), got exit $rc"
fi
say "a merge without shard 1 is refused: $(sed 's/^sheepdog: error: //' "$dir/incomplete.err")"

status=0
say "passed in $((SECONDS - start)) s"
