#!/usr/bin/env bash
# The N × ρ sweep as a Slurm job array: task i of n runs shard i/n of the sweep into its own CSV.
#
#   sbatch examples/slurm/sweep.sbatch                   # submit, from the folder that is to hold shards/
#   squeue --me                                          # watch
#   sheepdog merge shards/*.csv --out runs.csv $SWEEP_ARGS   # merge and check, once every task has finished
#   sheepdog report runs.csv --out report                # heatmaps, Table 2, the paper's claims
#
# Task i runs
#   $SHEEPDOG sweep $SWEEP_ARGS --shard i/n --threads $SLURM_CPUS_PER_TASK --quiet --out $OUT/shard-i-of-n.csv
# with i = $SLURM_ARRAY_TASK_ID and n = $SHARDS (by default the array's size), so
#   * the sweep's settings live in one place, SWEEP_ARGS below;
#   * the shards split the trials by seed (trial seed ≡ i − 1 mod n): together they hold every run once, and each
#     row is bit-identical to the row a single-machine `sheepdog sweep $SWEEP_ARGS` writes;
#   * a task that is requeued (preempted, node failure, `scontrol requeue`) or resubmitted resumes its own CSV:
#     `sheepdog sweep` skips the rows already there and repairs a partial last line, so no run is done twice;
#   * a task uses the CPUs Slurm granted it (--cpus-per-task), not every core of the node.
#
# Change the settings at submission instead of editing this file: sbatch options beat the #SBATCH lines below,
# and the variables below can be set in the environment, which sbatch passes on (--export=ALL, its default):
#   SWEEP_ARGS='--model raw-capped --n 10,30,50 --trials 1000' sbatch --array=1-50 --cpus-per-task=8 sweep.sbatch
# Several dogs are settings like any other (docs/several-dogs.md; every M of a trial lands in the trial's shard):
#   SWEEP_ARGS='--rho 0.001 --methods fat,reverse --dogs 1,2,3,4 --fat-dogs shared,partitioned' sbatch --array=1-20 sweep.sbatch
# Re-running only some tasks, e.g. 3 and 7 of 10, needs the shard count spelled out, because the array is then
# smaller than the sweep:
#   SHARDS=10 sbatch --array=3,7 sweep.sbatch
#
# ---------------------------------------------------------------------------------------------- Slurm settings
#SBATCH --job-name=sheepdog-sweep
#SBATCH --array=1-10
#SBATCH --cpus-per-task=4
#SBATCH --mem-per-cpu=256M
#SBATCH --time=01:00:00
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=sheepdog-sweep-%A_%a.out
# --requeue: a preempted task goes back in the queue and resumes its CSV. --open-mode=append: the log of a
# requeued task keeps its earlier attempts. --mem-per-cpu: a task needs ~5 MB, plus ~0.6 kB per row already in
# its CSV (it reads them to resume): 256M a CPU covers shards of 10⁵ rows and more. --time: a task needs its
# share of the runs divided by (its CPUs × runs per core-second), plus a margin; docs/cluster.md's "Scale on paper"
# gives runs per core-second per model reading, and examples/slurm/throughput.sh measures them on your nodes.

set -euo pipefail

# ---------------------------------------------------------------------------------------------- the sweep
# The sweep's arguments: everything but --shard, --threads, --out and --quiet, which this script sets.
# Every shard of one sweep must use the same SWEEP_ARGS, and `sheepdog merge` gets them too: each row records its
# configuration and producer (sheepdog version, config_hash), and merge refuses shards that mix them, or that miss
# or repeat a run of the sweep SWEEP_ARGS describes. Default: the paper's grid (25 cells × 4 methods × 100
# trials), literal model reading.
SWEEP_ARGS=${SWEEP_ARGS:---model paper --n 10,20,30,40,50 --rho 0.0006,0.0008,0.001,0.0012,0.0014 --methods fat,reverse,exchange,jump --trials 100 --seed 1}

# The binary. Build it once on a login node, on the shared file system:
#   git clone <this repository> sheepdog && cd sheepdog && cargo build --release --bin sheepdog
# then submit with SHEEPDOG=$PWD/target/release/sheepdog, or `cargo install --path . --bin sheepdog`, which puts
# `sheepdog` in ~/.cargo/bin (on your PATH, which sbatch passes on). Build where the compute nodes' system
# libraries match (the same OS image), as a login node usually does.
SHEEPDOG=${SHEEPDOG:-sheepdog}

# Where the shards go (one CSV per task), relative to the job's working folder: the folder you submitted from,
# or sbatch --chdir.
OUT=${OUT:-shards}

# How many shards the sweep has: the array's size unless set (see "Re-running only some tasks" above).
SHARDS=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:-}}

# ---------------------------------------------------------------------------------------------- the task
die() { printf 'sweep.sbatch: ERROR: %s\n' "$*" >&2; exit 2; }

[[ -n ${SLURM_ARRAY_TASK_ID:-} ]] || die "not a job-array task (submit with sbatch --array=1-N, see the top of this file)"
[[ $SHARDS =~ ^[1-9][0-9]*$ ]] || die "SHARDS='$SHARDS' is not a positive whole number"
((SLURM_ARRAY_TASK_ID >= 1 && SLURM_ARRAY_TASK_ID <= SHARDS)) ||
  die "task $SLURM_ARRAY_TASK_ID is not a shard of 1..$SHARDS (number the array from 1: --array=1-$SHARDS)"
command -v "$SHEEPDOG" >/dev/null 2>&1 ||
  die "no sheepdog binary '$SHEEPDOG' on $(hostname): set SHEEPDOG=/path/to/sheepdog (see above)"

# Threads: the CPUs Slurm granted this task, --cpus-per-task; without that option, the CPUs the job holds on
# this node (one core on most clusters, the whole node where nodes are allocated whole). Never the node's core
# count as such: on a shared node that would run 64 threads on 4 granted CPUs.
THREADS=${SLURM_CPUS_PER_TASK:-${SLURM_CPUS_ON_NODE:-1}}

mkdir -p "$OUT"
shard_csv=$OUT/shard-$SLURM_ARRAY_TASK_ID-of-$SHARDS.csv
read -r -a sweep_args <<<"$SWEEP_ARGS"
cmd=("$SHEEPDOG" sweep "${sweep_args[@]}" --shard "$SLURM_ARRAY_TASK_ID/$SHARDS" --threads "$THREADS" --quiet
  --out "$shard_csv")

echo "sweep.sbatch: task ${SLURM_ARRAY_JOB_ID:-?}_$SLURM_ARRAY_TASK_ID (restart ${SLURM_RESTART_COUNT:-0})" \
  "on $(hostname): ${cmd[*]}" >&2
"${cmd[@]}"
