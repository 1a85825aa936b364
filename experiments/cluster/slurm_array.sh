#!/usr/bin/env bash
# Run one sarbench scenario as a Slurm job array: task K of N runs shard
# K/N into results/<name>/shard-K; a dependent job merges the shards.
#
#   sbatch --array=1-16 experiments/cluster/slurm_array.sh scenarios/my_sweep.json results/my_sweep
#   # then, once the array is done (or with --dependency=afterok:<array job id>):
#   sbatch --dependency=afterok:<jobid> --wrap "build/sarbench merge results/my_sweep/shard-* --out results/my_sweep/merged"
#
# A task that was preempted or timed out is continued, not restarted: rerun
# the same array index and it resumes from its partial results.
#SBATCH --job-name=sarbench
#SBATCH --cpus-per-task=4
#SBATCH --time=04:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
scenario="$1"
out="$2"
sarbench="${SARBENCH:-build/sarbench}"
k="${SLURM_ARRAY_TASK_ID:?run me with sbatch --array=1-N}"
n="${SLURM_ARRAY_TASK_COUNT:?run me with sbatch --array=1-N}"
dir="$out/shard-$k"
resume=()
[ -f "$dir/manifest.json" ] && resume=(--resume)
exec "$sarbench" run "$scenario" --shard "$k/$n" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$dir" "${resume[@]}"
