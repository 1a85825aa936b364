#!/usr/bin/env bash
# OMPL baselines in worker processes, measured side by side (medians of
# REPS interleaved runs, wall time of the whole command):
#  1. the same 400 runs (4 OMPL planners x 100 seeds, thesis world):
#     sarbench --jobs 1, --jobs 2, and OMPL's own tools::Benchmark
#     (build/ompl_tools_benchmark);
#  2. scaling: bench/thesis_ompl.json, 300 seeds (1200 trials), --jobs 1 / 2,
#     and as the machine's ceiling two --jobs 1 shards of it at once;
#  3. worker start-up: the whole scenarios/thesis_rrt.json at --jobs 1 with
#     worker processes against SARBENCH_WORKERS=0 (OMPL in threads).
# Usage: bench/ompl_scaling.sh [BUILD_DIR] [REPS]
set -euo pipefail
build="${1:-build}"
reps="${2:-5}"
root="$(cd "$(dirname "$0")/.." && pwd)"
sarbench="$build/sarbench"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

secs() {  # "wall cpu" seconds of "$@" (cpu: user + sys of it and its children)
  /usr/bin/time -o "$work/time" -f "%e %U %S" "$@" >/dev/null 2>&1
  awk '{printf "%s %.2f", $1, $2 + $3}' "$work/time"
}
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {m=(NR%2)?a[(NR+1)/2]:(a[NR/2]+a[NR/2+1])/2; printf "%.3f", m}'; }

# The machine's ceiling for --jobs 2: two independent --jobs 1 processes,
# shards 1/2 and 2/2 of the 1200 trials, at once.
two_shards() {
  "$sarbench" run -q --force --out "$work/sh1" "$root/bench/thesis_ompl.json" --jobs 1 --shard 1/2 &
  "$sarbench" run -q --force --out "$work/sh2" "$root/bench/thesis_ompl.json" --jobs 1 --shard 2/2
  wait
}
export -f two_shards
export sarbench root work

declare -a b1 b2 om s1 s2 sh w0 w1
for _ in $(seq "$reps"); do
  b1+=("$(secs "$sarbench" run -q --force --out "$work/out" "$root/bench/thesis_ompl.json" --seeds 100 --jobs 1)")
  b2+=("$(secs "$sarbench" run -q --force --out "$work/out" "$root/bench/thesis_ompl.json" --seeds 100 --jobs 2)")
  om+=("$(secs "$build/ompl_tools_benchmark" 100)")
  s1+=("$(secs "$sarbench" run -q --force --out "$work/out" "$root/bench/thesis_ompl.json" --jobs 1)")
  s2+=("$(secs "$sarbench" run -q --force --out "$work/out" "$root/bench/thesis_ompl.json" --jobs 2)")
  sh+=("$(secs bash -c two_shards)")
  w1+=("$(secs "$sarbench" run -q --force --out "$work/out" "$root/scenarios/thesis_rrt.json" --jobs 1)")
  w0+=("$(secs env SARBENCH_WORKERS=0 "$sarbench" run "$root/scenarios/thesis_rrt.json" -q --force --out "$work/out" --jobs 1)")
done
wall() { local v=(); for x in "$@"; do v+=("${x% *}"); done; median "${v[@]}"; }
cpu() { local v=(); for x in "$@"; do v+=("${x#* }"); done; median "${v[@]}"; }
row() { local name="$1"; shift; echo "| $name | $(wall "$@") | $(cpu "$@") |"; }
echo "$(date -u +%F) $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg) at the end, medians of $reps"
echo "| what | wall s | CPU s (user + sys) |"
echo "|---|---|---|"
row "OMPL tools::Benchmark, 400 runs" "${om[@]}"
row "sarbench --jobs 1, the same 400 runs" "${b1[@]}"
row "sarbench --jobs 2, the same 400 runs" "${b2[@]}"
row "bench/thesis_ompl.json, 1200 trials, --jobs 1" "${s1[@]}"
row "bench/thesis_ompl.json, 1200 trials, --jobs 2" "${s2[@]}"
row "the same 1200 trials as two --jobs 1 shards at once (the ceiling)" "${sh[@]}"
row "scenarios/thesis_rrt.json --jobs 1, OMPL in threads (SARBENCH_WORKERS=0)" "${w0[@]}"
row "scenarios/thesis_rrt.json --jobs 1, OMPL in a worker process" "${w1[@]}"
ratio() { echo "$1 / $2" | bc -l | xargs printf '%.2f'; }
echo
echo "--jobs 2 speed-up (wall): 1200 trials $(ratio "$(wall "${s1[@]}")" "$(wall "${s2[@]}")")x, 400 runs $(ratio "$(wall "${b1[@]}")" "$(wall "${b2[@]}")")x;" \
  "two shards at once: $(ratio "$(wall "${s1[@]}")" "$(wall "${sh[@]}")")x;" \
  "OMPL Benchmark / sarbench --jobs 1: $(ratio "$(wall "${om[@]}")" "$(wall "${b1[@]}")")x;" \
  "worker overhead at --jobs 1 (thesis_rrt): wall $(echo "($(wall "${w1[@]}") / $(wall "${w0[@]}") - 1) * 100" | bc -l | xargs printf '%+.1f') %," \
  "CPU $(echo "($(cpu "${w1[@]}") / $(cpu "${w0[@]}") - 1) * 100" | bc -l | xargs printf '%+.1f') %"
