#!/usr/bin/env bash
# Motion checks a second in the 25-building urban world, side by side:
#  1. sarbench run bench/urban_checks.json --jobs 1 (20 worlds of the urban
#     generator's defaults; rrt, ompl_rrt, ompl_rrt_connect, ompl_rrt_star
#     to the first solution and ompl_rrt_star with optimize to 10000 motion
#     checks): collision_checks over plan_time_ms, summed per planner;
#  2. build/bench_reach BM_UrbanChecks: the same planners on one such world
#     (bench/urban_world.hpp), motion checks over solve time;
#  3. OMPL's own tools::Benchmark on that world (build/ompl_tools_benchmark
#     RUNS urban SECONDS, OMPL's defaults, sarbench's exact checker).
# Single-threaded. Usage: bench/urban_checks.sh [BUILD_DIR] [RUNS] [SECONDS]
set -euo pipefail
build="${1:-build}"
runs="${2:-20}"
seconds="${3:-0.5}"
root="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

echo "$(date -u +%F) $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "## sarbench run bench/urban_checks.json --jobs 1"
"$build/sarbench" run -q --force --out "$work/run" "$root/bench/urban_checks.json" --jobs 1 >/dev/null 2>&1
/usr/bin/python3 - "$work/run/results.csv" <<'PY'
import csv, sys
rates = {}
for r in csv.DictReader(open(sys.argv[1])):
    k = r["algorithm"] + (" optimize" if "optimize=1" in r["params"] else "")
    c, ms = rates.get(k, (0, 0.0))
    rates[k] = (c + int(r["collision_checks"]), ms + float(r["plan_time_ms"]))
for k, (c, ms) in rates.items():
    print(f"{k:26} {c:8d} checks in {ms / 1000:7.3f} s: {c / ms * 1000:9.0f} checks/s")
PY
echo "## build/bench_reach BM_UrbanChecks"
"$build/bench_reach" --benchmark_filter=BM_UrbanChecks --benchmark_min_time=1 2>/dev/null | grep BM_UrbanChecks
echo "## OMPL tools::Benchmark, $runs runs each, RRT* refining for $seconds s"
"$build/ompl_tools_benchmark" "$runs" urban "$seconds"
