#!/usr/bin/env bash
# OMPL baselines in worker processes, measured side by side (medians of
# REPS interleaved runs, wall time of the whole command):
#  1. the same 400 runs (4 OMPL planners x 100 seeds, thesis world):
#     sarbench --jobs 1, --jobs 2, and OMPL's own tools::Benchmark
#     (build/ompl_tools_benchmark);
#  2. scaling: bench/thesis_ompl.json, 300 seeds (1200 trials), --jobs 1 / 2;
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

secs() {  # wall seconds of "$@"
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null 2>&1
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {m=(NR%2)?a[(NR+1)/2]:(a[NR/2]+a[NR/2+1])/2; printf "%.3f", m}'; }
srun() { "$sarbench" run "$@" -q --force --out "$work/out"; }

declare -a b1 b2 om s1 s2 w0 w1
for _ in $(seq "$reps"); do
  b1+=("$(secs srun "$root/bench/thesis_ompl.json" --seeds 100 --jobs 1)")
  b2+=("$(secs srun "$root/bench/thesis_ompl.json" --seeds 100 --jobs 2)")
  om+=("$(secs "$build/ompl_tools_benchmark" 100)")
  s1+=("$(secs srun "$root/bench/thesis_ompl.json" --jobs 1)")
  s2+=("$(secs srun "$root/bench/thesis_ompl.json" --jobs 2)")
  w1+=("$(secs srun "$root/scenarios/thesis_rrt.json" --jobs 1)")
  w0+=("$(secs env SARBENCH_WORKERS=0 "$sarbench" run "$root/scenarios/thesis_rrt.json" -q --force --out "$work/out" --jobs 1)")
done
mb1=$(median "${b1[@]}"); mb2=$(median "${b2[@]}"); mom=$(median "${om[@]}")
ms1=$(median "${s1[@]}"); ms2=$(median "${s2[@]}"); mw0=$(median "${w0[@]}"); mw1=$(median "${w1[@]}")
echo "$(date -u +%F) $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), medians of $reps"
echo "| what | wall s |"
echo "|---|---|"
echo "| OMPL tools::Benchmark, 400 runs | $mom |"
echo "| sarbench --jobs 1, the same 400 runs | $mb1 |"
echo "| sarbench --jobs 2, the same 400 runs | $mb2 |"
echo "| sarbench thesis_ompl 1200 trials --jobs 1 | $ms1 |"
echo "| sarbench thesis_ompl 1200 trials --jobs 2 | $ms2 (speed-up $(echo "$ms1 / $ms2" | bc -l | xargs printf '%.2f')x) |"
echo "| thesis_rrt.json --jobs 1, OMPL in threads (SARBENCH_WORKERS=0) | $mw0 |"
echo "| thesis_rrt.json --jobs 1, OMPL in a worker process | $mw1 ($(echo "($mw1 / $mw0 - 1) * 100" | bc -l | xargs printf '%+.1f') %) |"
