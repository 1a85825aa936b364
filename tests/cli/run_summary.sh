#!/usr/bin/env bash
# The table `run` prints groups by every parameter that varies: a swept
# sweep width gives one row per pattern and width (not their mean), with a
# sweep_width_m column; a fleet sweep's vehicles and partition are its
# params column; a run with nothing swept keeps its plain columns.
set -u
sarbench="$1"
scenarios="$2"  # scenarios/
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0

"$sarbench" run "$scenarios/thesis_coverage.json" --out "$work/two" --force -q \
  --set 'experiments.0.sweep_width_m=[10,20]' >"$work/two.txt" 2>&1 || { echo "FAIL: run exit $?"; cat "$work/two.txt"; exit 1; }
header=$(head -1 "$work/two.txt")
case "$header" in *sweep_width_m*) ;; *) echo "FAIL: no sweep_width_m column: $header"; fail=1 ;; esac
rows=$(grep -c '^table_6_4 ' "$work/two.txt")
[ "$rows" = 8 ] || { echo "FAIL: $rows rows for 4 patterns x 2 sweep widths"; cat "$work/two.txt"; fail=1; }
# Each row's waypoints are its own trial's (one seed: no mean), read back from the CSV.
/usr/bin/python3 - "$work/two.txt" "$work/two/results.csv" <<'PY' || fail=1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[2])))
lines = [l.split() for l in open(sys.argv[1]) if l.startswith("table_6_4 ")]
head = open(sys.argv[1]).readline().split()
w, a, s = head.index("waypoints"), head.index("algorithm"), head.index("sweep_width_m")
for l in lines:
    want = [r["waypoints"] for r in rows if r["algorithm"] == l[a] and float(r["sweep_width_m"]) == float(l[s])]
    if want != [l[w]]:
        sys.exit(f"FAIL: {l[a]} at {l[s]} m shows {l[w]} waypoints, the CSV has {want}")
PY
"$sarbench" run "$scenarios/thesis_coverage.json" --out "$work/one" --force -q >"$work/one.txt" 2>&1
case "$(head -1 "$work/one.txt")" in *sweep_width_m*) echo "FAIL: an unswept sweep width is shown"; fail=1 ;; esac
[ "$fail" = 0 ] && echo "ok: the run summary groups by the swept parameters"
exit "$fail"
