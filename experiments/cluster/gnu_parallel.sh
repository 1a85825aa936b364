#!/usr/bin/env bash
# Run a scenario as N shards with GNU parallel (locally or over ssh hosts
# with --sshlogin), then merge them.
#   experiments/cluster/gnu_parallel.sh scenarios/my_sweep.json results/my_sweep 8
set -euo pipefail
scenario="$1"
out="$2"
n="${3:-$(nproc)}"
sarbench="${SARBENCH:-build/sarbench}"
seq 1 "$n" | parallel --halt now,fail=1 "$sarbench" run "$scenario" --shard {}/"$n" --jobs 1 --quiet --out "$out"/shard-{}
"$sarbench" merge "$out"/shard-* --out "$out"/merged
