#!/bin/bash
# Bad input to the analysis subcommands: exit code 2, exactly one line on
# stderr starting "sarbench: error:", nothing on stdout, no output file.
# Usage: bad_input.sh SARBENCH SOURCE_DIR
set -uo pipefail
sarbench=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$sarbench" run "$src/scenarios/thesis_coverage.json" --out "$tmp/cov" --force --save-paths >/dev/null 2>&1 || exit 1
good="$tmp/cov"

mkdir -p "$tmp/empty" "$tmp/truncated" "$tmp/schema2" "$tmp/header" "$tmp/partial" "$tmp/nopaths"
cp "$good/results.csv" "$good/manifest.json" "$tmp/nopaths/"
: >"$tmp/empty/results.csv"
head -c 300 "$good/results.csv" >"$tmp/truncated/results.csv"
cp "$good/results.csv" "$tmp/schema2/"
sed 's/"csv_schema_version": [0-9]*/"csv_schema_version": "two"/' "$good/manifest.json" >"$tmp/schema2/manifest.json"
sed '1s/,status,/,state,/' "$good/results.csv" >"$tmp/header/results.csv"
cp "$good/results.csv" "$tmp/partial/results.csv.partial"

fail=0
expect_bad() {  # expect_bad DESCRIPTION EXPECTED_TEXT ARGS...
  local what=$1 want=$2
  shift 2
  rm -f "$tmp/out.any"
  "$sarbench" "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  local rc=$? lines
  lines=$(wc -l <"$tmp/stderr")
  if [ $rc -ne 2 ] || [ "$lines" -ne 1 ] || [ -s "$tmp/stdout" ] || [ -e "$tmp/out.any" ] ||
     ! grep -q '^sarbench: error: ' "$tmp/stderr" || ! grep -qF -- "$want" "$tmp/stderr"; then
    echo "FAIL: $what: exit $rc, $lines stderr line(s), wanted \"$want\":"
    cat "$tmp/stderr"
    fail=1
  else
    echo "ok: $what: $(cat "$tmp/stderr")"
  fi
}
expect_bad "empty CSV" "empty file" report "$tmp/empty"
expect_bad "truncated CSV" "truncated" report "$tmp/truncated"
expect_bad "schema version not a number" 'csv_schema_version is "two"' report "$tmp/schema2"
expect_bad "a needed column missing" 'missing column(s) status' report "$tmp/header"
expect_bad "a metric an older file lacks" 'added in CSV schema version 2' report "$src/tests/data/v1_results/thesis_coverage" --metrics coverage_ratio
expect_bad "unfinished run" "did not complete" report "$tmp/partial"
expect_bad "missing directory" "no such file" report "$tmp/nothing"
expect_bad "unknown --by column" 'unknown column "pattern"' report "$good" --by pattern
expect_bad "unknown --metrics column" 'unknown column "path_lenght_m"' report "$good" --metrics path_lenght_m
expect_bad "non-metric --metrics" "not a numeric metric" report "$good" --metrics region
expect_bad "unknown format" "--format" report "$good" --format html
expect_bad "compare: truncated new" "truncated" compare "$good" "$tmp/truncated"
expect_bad "compare: bad tolerance" "is not METRIC=REL" compare "$good" "$good" --tolerance path_length_m
expect_bad "compare: unknown tolerance metric" 'unknown column "lenght"' compare "$good" "$good" --tolerance lenght=0.1
expect_bad "compare: negative threshold" "--timing-threshold" compare "$good" "$good" --timing-threshold -1
expect_bad "export: coverage only" "no reach trials" export ompl "$good" --out "$tmp/out.any"
expect_bad "plot: unknown trial" "no trial 99" plot coverage "$good" --trial 99 --out "$tmp/out.any"
expect_bad "plot: no paths saved" "--save-paths" plot coverage "$tmp/nopaths" --trial 0 --out "$tmp/out.any"
expect_bad "plot: width out of range" "--width" plot coverage "$good" --trial 0 --out "$tmp/out.any" --width 10
expect_bad "plot: reach on coverage" "sarbench plot coverage" plot reach "$good" --trial 0 --out "$tmp/out.any"
expect_bad "plot: box unknown metric" 'unknown column "speed"' plot box "$good" --metric speed --out "$tmp/out.any"
expect_bad "plot: unknown --format" "use svg, png or pdf" plot coverage "$good" --trial 0 --out "$tmp/out.any" --format jpeg
# No rsvg-convert on PATH: PNG and PDF name the package to install.
mkdir -p "$tmp/nobin"
printf '#!/bin/sh\nPATH=%s exec %s "$@"\n' "$tmp/nobin" "$sarbench" >"$tmp/sarbench-without-converter"
chmod +x "$tmp/sarbench-without-converter"
with_converter=$sarbench
sarbench=$tmp/sarbench-without-converter
expect_bad "plot: no converter for png" "librsvg2-bin" plot coverage "$good" --trial 0 --out "$tmp/out.any" --format png
expect_bad "plot: no converter for .pdf" "librsvg2-bin" plot box "$good" --metric turns --out "$tmp/out.pdf"
sarbench=$with_converter
[ -e "$tmp/out.pdf" ] && { echo "FAIL: a PDF left behind without a converter"; fail=1; }
for fmt in plan wpl geojson kml; do
  expect_bad "export mission $fmt: unknown trial" "no trial 99" export mission "$good" --trial 99 --format "$fmt" --out "$tmp/out.any"
  expect_bad "export mission $fmt: no paths saved" "--save-paths" export mission "$tmp/nopaths" --trial 0 --format "$fmt" --out "$tmp/out.any"
done
expect_bad "export mission: unknown format" "--format" export mission "$good" --trial 0 --format shp --out "$tmp/out.any"
# An unwritable path: exit 1, one line, nothing left behind.
for fmt in plan geojson kml; do
  "$sarbench" export mission "$good" --trial 0 --format "$fmt" --out "$tmp/no_dir/x.$fmt" >"$tmp/stdout" 2>"$tmp/stderr"
  rc=$?
  if [ $rc -ne 1 ] || [ -e "$tmp/no_dir" ] || ! grep -q '^sarbench: error: ' "$tmp/stderr"; then
    echo "FAIL: export mission $fmt to an unwritable path: exit $rc: $(cat "$tmp/stderr")"
    fail=1
  else
    echo "ok: export mission $fmt unwritable: $(grep error "$tmp/stderr")"
  fi
done
exit $fail
