#!/usr/bin/env bash
# Run a scenario as N shards with GNU parallel (locally, or over ssh hosts
# with PARALLEL="--sshlogin host1,host2" and a shared OUT), then merge them.
#   experiments/cluster/gnu_parallel.sh SCENARIO OUT [N] [RUN OPTIONS...]
#   experiments/cluster/gnu_parallel.sh scenarios/my_sweep.json results/my_sweep 8
# RUN OPTIONS (--set PATH=VALUE, --seeds N) go to every `sarbench run`.
# Rerunning the same command resumes unfinished shards, skips finished ones
# and merges again (OUT/merged is replaced).
set -euo pipefail
if [ "$#" -lt 2 ]; then
  echo "usage: $0 SCENARIO OUT [N] [RUN OPTIONS...]" >&2
  exit 2
fi
scenario="$1"
out="$2"
shift 2
n="$(nproc)"
if [ "$#" -gt 0 ] && [[ "$1" =~ ^[0-9]+$ ]]; then
  n="$1"
  shift
fi
sarbench="${SARBENCH:-build/sarbench}"
mkdir -p "$out"
# One command line per shard (--resume when an earlier attempt left
# results); parallel runs them, as many at a time as there are cores.
for k in $(seq 1 "$n"); do
  resume=()
  if [ -f "$out/shard-$k/results.csv" ] || [ -f "$out/shard-$k/results.csv.partial" ]; then
    resume=(--resume)
  elif [ -f "$out/shard-$k/manifest.json" ]; then
    resume=(--force)  # an attempt killed before its first row
  fi
  printf '%q ' "$sarbench" run "$scenario" --shard "$k/$n" --jobs 1 --quiet --out "$out/shard-$k" "${resume[@]}" "$@"
  echo
done | parallel --halt now,fail=1
"$sarbench" merge $(seq -f "$out/shard-%g" 1 "$n") --out "$out/merged" --force
