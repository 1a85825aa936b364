#!/bin/bash
# Results written by the previous release (CSV schema version 1: no
# coverage_ratio column) still load in report, compare, plot and export.
# tests/data/v1_results/ holds unchanged 0.1.0 output; a version-1 copy of a
# fresh run with saved paths (the column dropped, the manifest set back to
# version 1, exactly what 0.1.0 wrote) covers the trial plots.
# Usage: old_release.sh SARBENCH SOURCE_DIR
set -uo pipefail
sarbench=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() {  # check DESCRIPTION COMMAND...
  local what=$1
  shift
  if "$@" >"$tmp/out" 2>"$tmp/err"; then
    echo "ok: $what"
  else
    echo "FAIL: $what (exit $?):"
    cat "$tmp/err"
    fail=1
  fi
}
v1="$src/tests/data/v1_results"
check "report of v1 coverage results" "$sarbench" report "$v1/thesis_coverage"
grep -q "parallel_line" "$tmp/out" || { echo "FAIL: report lacks the groups"; fail=1; }
grep -q "coverage_ratio" "$tmp/out" && { echo "FAIL: report invents a coverage_ratio column"; fail=1; }
check "report of v1 reach results" "$sarbench" report "$v1/thesis_rrt" --format json
check "export ompl of v1 reach results" "$sarbench" export ompl "$v1/thesis_rrt" --out "$tmp/v1.log"
grep -q "^geometric_rrt$" "$tmp/v1.log" || { echo "FAIL: OMPL log lacks geometric_rrt"; fail=1; }
check "plot box of v1 results" "$sarbench" plot box "$v1/thesis_rrt" --metric path_length_m --out "$tmp/box.svg"
check "plot success of v1 results" "$sarbench" plot success "$v1/thesis_rrt" --out "$tmp/success.svg"

# The same scenarios run now: compare against v1 is clean, coverage_ratio
# is named as not compared.
"$sarbench" run "$src/scenarios/thesis_coverage.json" --out "$tmp/now" --quiet --save-paths >/dev/null 2>&1 || exit 1
check "compare v1 with current results" "$sarbench" compare "$v1/thesis_coverage" "$tmp/now"
grep -q "Not compared.*coverage_ratio" "$tmp/out" || { echo "FAIL: compare does not name coverage_ratio as skipped"; cat "$tmp/out"; fail=1; }

# A version-1 directory with paths: plot coverage.
mkdir -p "$tmp/v1cov"
cp -r "$tmp/now/paths" "$tmp/v1cov/"
/usr/bin/python3 - "$tmp/now" "$tmp/v1cov" <<'PY'
import csv, json, sys
src, dst = sys.argv[1], sys.argv[2]
rows = list(csv.reader(open(src + "/results.csv", newline="")))
drop = rows[0].index("coverage_ratio")
with open(dst + "/results.csv", "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    for r in rows:
        w.writerow(r[:drop] + r[drop + 1:])
m = json.load(open(src + "/manifest.json"))
m["csv_schema_version"] = 1
m["csv_columns"] = [c for c in m["csv_columns"] if c != "coverage_ratio"]
json.dump(m, open(dst + "/manifest.json", "w"), indent=2)
PY
check "plot coverage of a v1 directory" "$sarbench" plot coverage "$tmp/v1cov" --trial 0 --out "$tmp/cov.svg"
grep -q "<svg" "$tmp/cov.svg" || { echo "FAIL: no SVG written"; fail=1; }
exit $fail
