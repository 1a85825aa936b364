#!/bin/bash
# sarbench report on the thesis coverage run: the Markdown shows every
# reference value of the scenario beside sarbench's value with the deviation;
# --format csv reads back to the CSV's numbers; --format json parses.
# Usage: report_cli.sh SARBENCH SOURCE_DIR
set -euo pipefail
sarbench=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$sarbench" run "$src/scenarios/thesis_coverage.json" --out "$tmp/cov" --force >/dev/null 2>&1
"$sarbench" report "$tmp/cov" >"$tmp/report.md"
"$sarbench" report "$tmp/cov" --format csv --output "$tmp/report.csv"
"$sarbench" report "$tmp/cov" --format json >"$tmp/report.json"
"$sarbench" report "$tmp/cov" --format latex >"$tmp/report.tex"
# Deterministic: the same input gives the same bytes.
"$sarbench" report "$tmp/cov" | cmp - "$tmp/report.md"

/usr/bin/python3 - "$src/scenarios/thesis_coverage.json" "$tmp/cov/results.csv" "$tmp/report.md" "$tmp/report.csv" "$tmp/report.json" <<'PY'
import csv, json, re, sys
scenario, results, md, report_csv, report_json = sys.argv[1:]
rows = {r["algorithm"]: r for r in csv.DictReader(open(results, newline=""))}
text = open(md).read()
ref = json.load(open(scenario))["experiments"][0]["reference"]["groups"]
label = lambda m: {"mission_time_s": "mission time (s)", "rtl_time_s": "rtl time (s)", "turns": "turns"}[m]
checked = 0
for g in ref:
    alg = g["match"]["algorithm"]
    for metric, value in g["values"].items():
        measured = float(rows[alg][metric])
        pattern = r"^\| %s \| %s \| %s \| ([-0-9.]+) \| 1 \| ([-+][0-9.]+) %% \|" % (
            re.escape(alg), re.escape(label(metric)), re.escape(str(value)))
        m = re.search(pattern, text, re.M)
        assert m, "no reference row for %s %s in the report" % (alg, metric)
        shown, dev = float(m.group(1)), float(m.group(2))
        assert abs(shown - measured) <= 0.051 + 1e-9 * abs(measured), (alg, metric, shown, measured)
        assert abs(dev - (measured - value) / value * 100) <= 0.051, (alg, metric, dev)
        checked += 1
assert checked == 12, checked
# CSV report: the medians are the trials' values exactly (one trial per pattern).
for r in csv.DictReader(open(report_csv, newline="")):
    assert r["n_total"] == "1" and r["n_ok"] == "1", r
    assert float(r["median"]) == float(rows[r["algorithm"]][r["metric"]]), r
    if r["reference"]:
        ref_value = float(r["reference"])
        assert abs(float(r["deviation_pct"]) - (float(r["median"]) - ref_value) / ref_value * 100) < 1e-9
j = json.load(open(report_json))
assert len(j["sections"][0]["references"]) == 12
print("ok: 12 reference values with deviations; CSV and JSON read back")
PY
grep -q '\\toprule' "$tmp/report.tex"
grep -q '\\bottomrule' "$tmp/report.tex"

# compare through the CLI: identical sets exit 0; a 10 % longer path exits 1
# and is listed; a missing trial exits 1.
"$sarbench" compare "$tmp/cov" "$tmp/cov" >"$tmp/same.md"
grep -q "no regression" "$tmp/same.md"
mkdir -p "$tmp/longer" "$tmp/fewer"
/usr/bin/python3 - "$tmp/cov/results.csv" "$tmp/longer/results.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
col = rows[0].index("path_length_m")
rows[1][col] = repr(float(rows[1][col]) * 1.1)
csv.writer(open(sys.argv[2], "w", newline=""), lineterminator="\n").writerows(rows)
PY
head -n 4 "$tmp/cov/results.csv" >"$tmp/fewer/results.csv"
rc=0
"$sarbench" compare "$tmp/cov" "$tmp/longer" >"$tmp/longer.md" || rc=$?
[ $rc -eq 1 ] || { echo "FAIL: compare of a 10 % longer path exited $rc"; exit 1; }
grep -q "| value changed | yes | table_6_4 | parallel_line | 0 | path_length_m |" "$tmp/longer.md"
rc=0
"$sarbench" compare "$tmp/cov" "$tmp/fewer" --format json >"$tmp/fewer.json" || rc=$?
[ $rc -eq 1 ] || { echo "FAIL: compare with a missing trial exited $rc"; exit 1; }
grep -q '"change": "group missing in new"' "$tmp/fewer.json"
echo "ok: compare exit codes 0 / 1 / 1"
# Search effectiveness: the report carries pos, poa, t_pos50_s and etd_s,
# pos to four decimals, as the CSV has it.
"$sarbench" run "$src/scenarios/sarenv_medium.json" --out "$tmp/sarenv" --quiet >/dev/null
"$sarbench" report "$tmp/sarenv" >"$tmp/sarenv.md"
pos=$(awk -F, 'NR > 1 && $5 == "density_strips" { printf "%.4f", $38 }' "$tmp/sarenv/results.csv")
grep -q "| density_strips | pos | 1 | $pos |" "$tmp/sarenv.md" || { echo "FAIL: report lacks density_strips pos $pos"; exit 1; }
for m in "poa" "t pos50 (s)" "etd (s)"; do grep -q "| density_strips | $m |" "$tmp/sarenv.md" || { echo "FAIL: report lacks $m"; exit 1; }; done
echo "ok: report carries the search metrics"
