#!/usr/bin/env bash
# Builds the scenario-parser fuzzer with clang (libFuzzer, ASan, UBSan) and
# runs it for SECONDS (default 300), seeded with the shipped scenarios and
# the bad-input corpus.
set -euo pipefail
seconds="${1:-300}"
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="$root/build-fuzz"
command -v clang++ >/dev/null || { echo "clang++ not found: the fuzzer needs clang" >&2; exit 2; }
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSARBENCH_FUZZ=ON \
  -DSARBENCH_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target fuzz_scenario
corpus="$build/fuzz_corpus"
mkdir -p "$corpus"
cp "$root"/scenarios/*.json "$root"/tests/bad_scenarios/*.json "$root"/tests/data/*.json "$corpus"/
"$build/fuzz_scenario" -max_total_time="$seconds" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 "$corpus"
