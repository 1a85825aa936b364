#!/usr/bin/env bash
# Runner rows/s end to end (process start and CSV included) on the sweeps in
# bench/sweeps/, best of N runs, --jobs 1 and 2, for one or more sarbench
# binaries (e.g. this build and an older release's), runs alternated so that
# a busy machine slows every binary alike.
#   bench/runner_throughput.sh [-n RUNS] BINARY [BINARY...]
set -euo pipefail
runs=3
if [ "${1:-}" = "-n" ]; then runs="$2"; shift 2; fi
[ "$#" -ge 1 ] || { echo "usage: $0 [-n RUNS] BINARY [BINARY...]" >&2; exit 2; }
here="$(cd "$(dirname "$0")" && pwd)"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for sweep in "$here"/sweeps/*.json; do
  rows="$("$1" plan "$sweep" | awk '/^trials:/ {print $2; exit}')"
  declare -A best=()
  for ((i = 0; i < runs; i++)); do
    for jobs in 1 2; do
      for bin in "$@"; do
        rm -rf "$out/r"
        start=$(date +%s.%N)
        "$bin" run "$sweep" --jobs "$jobs" --out "$out/r" >/dev/null 2>&1
        t=$(echo "$(date +%s.%N) - $start" | bc)
        key="$bin --jobs $jobs"
        if [ -z "${best[$key]:-}" ] || (( $(echo "$t < ${best[$key]}" | bc) )); then best[$key]=$t; fi
      done
    done
  done
  for bin in "$@"; do
    for jobs in 1 2; do
      t=${best["$bin --jobs $jobs"]}
      printf '%s  %-40s --jobs %s  %6.2f s  %8.0f rows/s\n' "$(basename "$sweep" .json)" "$bin" "$jobs" "$t" "$(echo "$rows / $t" | bc -l)"
    done
  done
  unset best
done
