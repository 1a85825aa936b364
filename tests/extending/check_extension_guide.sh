#!/usr/bin/env bash
# docs/extending.md is tested: new_pattern_and_column.patch adds a coverage
# pattern and a metric column touching exactly the files the guide lists.
# On a copy of the source tree, the patch is applied, `sarbench` is built
# (ccache reused), a scenario flies the new pattern, and results.csv must
# hold the new column with a value; the schema must agree with the
# registries and docs/columns.md with `sarbench columns`. Fails when the
# guide's files are not enough (the build, the run, the schema or the
# column-table check fails) or the patch no longer applies.
# Usage: check_extension_guide.sh SOURCE_DIR [JOBS]
set -u
src="$(cd "$1" && pwd)"
jobs="${2:-2}"
here="$(cd "$(dirname "$0")" && pwd)"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/sarbench-extending.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
start=$SECONDS
copy="$tmp/sarbench"
mkdir "$copy"
# The tree as checked out (untracked files included, build trees not).
if git -C "$src" rev-parse --show-toplevel >/dev/null 2>&1; then
  (cd "$src" && git ls-files -z --cached --others --exclude-standard | xargs -0 cp --parents -t "$copy" 2>/dev/null)
else
  (cd "$src" && tar --exclude='./build*' -cf - .) | tar -xf - -C "$copy"
fi
if ! patch -p1 -d "$copy" --no-backup-if-mismatch -s <"$here/new_pattern_and_column.patch"; then
  echo "FAIL: new_pattern_and_column.patch no longer applies"; exit 1
fi
echo "patched: $(grep -c '^+++ ' "$here/new_pattern_and_column.patch") files ($((SECONDS - start)) s)"
# The build directory at the same place relative to the sources as the
# main build (build/), and ccache's base directory at /, so that the
# relative paths it hashes are the same as the main build's: cache hits for
# every file the patch does not change.
export CCACHE_BASEDIR=/
if ! cmake -S "$copy" -B "$copy/build" -DCMAKE_BUILD_TYPE=Release >"$tmp/configure.log" 2>&1; then
  echo "FAIL: configure"; tail -30 "$tmp/configure.log"; exit 1
fi
if ! cmake --build "$copy/build" --target sarbench -j "$jobs" >"$tmp/build.log" 2>&1; then
  echo "FAIL: sarbench does not build with the guide's files:"; grep -E 'error|Error' "$tmp/build.log" | head -30; exit 1
fi
echo "built sarbench ($((SECONDS - start)) s)"
sarbench="$copy/build/sarbench"
cat >"$tmp/scenario.json" <<'JSON'
{ "format_version": 1, "name": "extending", "seed": 1,
  "experiments": [{"name": "cross", "kind": "coverage",
    "regions": [{"name": "r", "length_m": 300, "breadth_m": 200}],
    "sweep_width_m": 20, "altitude_m": 25, "speed_m_s": 10,
    "patterns": ["parallel_line", {"name": "datum_cross", "params": {"arm_m": [0, 50]}}]}] }
JSON
if ! "$sarbench" run "$tmp/scenario.json" --out "$tmp/out" >"$tmp/run.log" 2>&1; then
  echo "FAIL: the scenario with the new pattern does not run:"; tail -20 "$tmp/run.log"; exit 1
fi
csv="$(find "$tmp/out" -name results.csv | head -1)"
fail=0
python3 - "$csv" <<'PY' || fail=1
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
if not rows or "mean_leg_m" not in rows[0]:
    sys.exit("FAIL: results.csv has no mean_leg_m column")
cross = [r for r in rows if r["algorithm"] == "datum_cross"]
if len(cross) != 2 or any(r["status"] != "ok" for r in cross):
    sys.exit(f"FAIL: expected 2 ok datum_cross rows, got {[(r['algorithm'], r['status'], r['error']) for r in rows]}")
for r in rows:
    if not r["mean_leg_m"]:
        sys.exit(f"FAIL: mean_leg_m is empty for {r['algorithm']}: the coverage kind does not set it")
    v = float(r["mean_leg_m"])
    n, length = int(r["waypoints"]), float(r["path_length_m"])
    if not (v > 0 and math.isclose(v, length / (n - 1), rel_tol=1e-6)):
        sys.exit(f"FAIL: mean_leg_m {v} is not path_length_m / (waypoints - 1) for {r['algorithm']}")
print(f"ok: {len(rows)} rows, mean_leg_m = " + ", ".join(r["mean_leg_m"] for r in rows))
PY
if ! python3 "$copy/tests/schema/check_registry_enums.py" "$sarbench" "$copy" >"$tmp/enums.log" 2>&1; then
  echo "FAIL: schema.json and the registries differ after the patch:"; cat "$tmp/enums.log"; fail=1
fi
if ! bash "$copy/tests/cli/readme_columns.sh" "$sarbench" "$copy/docs/columns.md" >"$tmp/columns.log" 2>&1; then
  echo "FAIL: docs/columns.md and \`sarbench columns\` differ after the patch:"; cat "$tmp/columns.log"; fail=1
fi
echo "done in $((SECONDS - start)) s"
exit $fail
