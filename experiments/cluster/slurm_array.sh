#!/usr/bin/env bash
# Run one sarbench scenario as a Slurm job array: task K of N runs shard
# K/N into OUT/shard-K; a dependent job merges the shards.
#
#   slurm_array.sh SCENARIO OUT [N] [RUN OPTIONS...]
#
#   jid=$(sbatch --parsable --array=1-16 experiments/cluster/slurm_array.sh scenarios/my_sweep.json results/my_sweep)
#   sbatch --dependency=afterok:$jid --wrap "build/sarbench merge results/my_sweep/shard-* --out results/my_sweep/merged --force"
#
# N (the number of shards) defaults to the array's task count; give it
# when resubmitting only some indices (sbatch --array=3 ... OUT 16).
# RUN OPTIONS (--set PATH=VALUE, --seeds N, --save-paths) are passed to
# `sarbench run` and must be the same for every task. $SARBENCH is the
# binary (default build/sarbench, relative to the submission directory).
#
# CPUs: each task asks for --cpus-per-task=2 below and runs that many
# threads (--jobs follows the allocation: SLURM_CPUS_PER_TASK, else the
# CPUs Slurm gave the job on the node, else 1). Override it on the command
# line, which beats the #SBATCH line: `sbatch -c 1 --array=1-64 ...`. A
# request larger than a node's CPUs leaves the array pending forever
# (squeue reason PartitionConfig).
#
# Preemption, timeouts, requeues: rerun the same index and the task resumes
# its shard from its partial results (`sarbench run --resume`); a rerun of a
# finished shard does nothing and exits 0.
#SBATCH --job-name=sarbench
#SBATCH --cpus-per-task=2
#SBATCH --time=04:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
if [ "$#" -lt 2 ]; then
  echo "usage: sbatch --array=1-N $0 SCENARIO OUT [N] [RUN OPTIONS...]" >&2
  exit 2
fi
scenario="$1"
out="$2"
shift 2
n="${SLURM_ARRAY_TASK_COUNT:-}"
if [ "$#" -gt 0 ] && [[ "$1" =~ ^[0-9]+$ ]]; then
  n="$1"
  shift
fi
[ "${1:-}" = "--" ] && shift
sarbench="${SARBENCH:-build/sarbench}"
k="${SLURM_ARRAY_TASK_ID:?run me with sbatch --array=1-N}"
[ -n "$n" ] || { echo "slurm_array.sh: no shard count: run me with sbatch --array=1-N or give N" >&2; exit 2; }
# SLURM_JOB_CPUS_PER_NODE looks like "4" or "4(x2)".
jobs="${SLURM_CPUS_PER_TASK:-${SLURM_CPUS_ON_NODE:-${SLURM_JOB_CPUS_PER_NODE:-1}}}"
jobs="${jobs%%[!0-9]*}"
[ -n "$jobs" ] && [ "$jobs" -ge 1 ] || jobs=1
dir="$out/shard-$k"
# Continue an earlier attempt; one killed before it wrote a row starts afresh.
resume=()
if [ -f "$dir/results.csv" ] || [ -f "$dir/results.csv.partial" ]; then
  resume=(--resume)
elif [ -f "$dir/manifest.json" ]; then
  resume=(--force)
fi
exec "$sarbench" run "$scenario" --shard "$k/$n" --jobs "$jobs" --quiet --out "$dir" "${resume[@]}" "$@"
