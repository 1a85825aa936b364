#!/usr/bin/env bash
# Golden results: run the thesis scenarios (fixed seeds) and compare every
# deterministic metric with the committed results in tests/golden/ using
# `sarbench compare`. Any change fails unless the golden files are updated
# in the same commit:   tests/golden/check_golden.sh --update
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
sarbench="${SARBENCH:-$root/build/sarbench}"
update=0
[ "${1:-}" = "--update" ] && update=1
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# Every metric but the timing column: these depend only on scenario and seed.
metrics=iterations,waypoints,path_length_m,turns,mission_time_s,rtl_time_s,flight_time_s,tree_nodes,collision_checks,walk_length_m,min_clearance_m,coverage_ratio
# The energy and sortie columns (CSV schema 4), where the golden file has them.
energy=energy_wh,mean_power_w,sorties,total_time_s,transit_m
pass=0
fail=0
for scenario in "$root"/scenarios/thesis_*.json; do
  name="$(basename "$scenario" .json)"
  "$sarbench" run "$scenario" --out "$work/$name" --quiet >/dev/null
  golden="$root/tests/golden/$name"
  if [ "$update" = 1 ]; then
    mkdir -p "$golden"
    cp "$work/$name/results.csv" "$golden/results.csv"
    # The manifest carries the scenario (for reports); strip host and times.
    python3 - "$work/$name/manifest.json" "$golden/manifest.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
for key in ("host", "start_time", "end_time", "command_line", "compiler", "git_commit"):
    m[key] = ""
json.dump(m, open(sys.argv[2], "w"), indent=2)
open(sys.argv[2], "a").write("\n")
PY
    echo "updated $golden"
    continue
  fi
  m="$metrics"
  head -1 "$golden/results.csv" | grep -q energy_wh && m="$metrics,$energy"
  if "$sarbench" compare "$golden" "$work/$name" --metrics "$m" >"$work/$name.md" 2>&1; then
    echo "golden $name: unchanged"
    pass=$((pass + 1))
  else
    echo "golden $name: CHANGED (refresh with tests/golden/check_golden.sh --update if intended)"
    cat "$work/$name.md"
    fail=$((fail + 1))
  fi
done
[ "$update" = 1 ] && exit 0
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
