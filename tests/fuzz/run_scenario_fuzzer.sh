#!/usr/bin/env bash
# The scenario fuzzer (tests/fuzz/scenario_fuzzer.py) against a sarbench
# built with AddressSanitizer and UBSan in build-asan/ (configured and
# built here, the sarbench target only): COUNT random scenarios (default
# 16, what CI runs; a longer run: 2000) from SEED (default fixed). Failing
# scenarios are kept in build-asan/fuzz_failures/.
# Usage: run_scenario_fuzzer.sh [COUNT] [SEED]
set -euo pipefail
count="${1:-16}"
seed="${2:-20261218}"
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${SARBENCH_ASAN_BUILD:-$root/build-asan}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSARBENCH_SANITIZE=ON -DSARBENCH_BUILD_TESTS=OFF \
  -DSARBENCH_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target sarbench >/dev/null
# Leaks are not what this looks for (libraries keep their globals); memory
# errors and undefined behaviour abort the process with a report.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
start=$SECONDS
/usr/bin/python3 "$root/tests/fuzz/scenario_fuzzer.py" "$build/sarbench" "$root" --count "$count" --seed "$seed" \
  --faildir "$build/fuzz_failures"
echo "scenario fuzzer: $count scenarios in $((SECONDS - start)) s"
