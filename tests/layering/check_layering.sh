#!/usr/bin/env bash
# Layering is enforced by the build: each probe target links one library
# and includes a header of a library it must not reach. The allowed probe
# must compile; every forbidden one must fail, and fail because the header
# is not found (not for some other reason).
# Usage: check_layering.sh CMAKE BUILD_DIR
set -u
cmake="$1"
build="$2"
fail=0
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
if "$cmake" --build "$build" --target layering_probe_allowed >"$log" 2>&1; then
  echo "ok: allowed includes compile"
else
  echo "FAIL: the allowed probe does not compile:"; tail -20 "$log"; fail=1
fi
for probe in analysis_includes_experiments:experiments/scenario/scenario.hpp \
             experiments_includes_analysis:analysis/results_set.hpp \
             result_format_includes_experiments:experiments/runner/runner.hpp \
             core_includes_result_format:result_format/columns.hpp; do
  name="${probe%%:*}"
  header="${probe#*:}"
  if "$cmake" --build "$build" --target "layering_probe_$name" >"$log" 2>&1; then
    echo "FAIL: $name compiled: the layer can reach $header"; fail=1
  elif grep -q "$header: No such file or directory" "$log"; then
    echo "ok: $name refused ($header not visible)"
  else
    echo "FAIL: $name failed for another reason:"; tail -20 "$log"; fail=1
  fi
done
exit $fail
