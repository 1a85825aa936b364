#!/bin/bash
# `sarbench report --html` on a single-vehicle run with a raster prior and a
# fleet sweep with sorties and a no-fly zone: the page is one file that
# loads nothing, renders in headless Chromium with the network off without
# a console message or error, keeps its view in the URL hash (the chosen
# metric changes what is drawn; a filter and a sort change the table), and
# bad output paths exit 2 leaving nothing behind.
# Usage: html_page.sh SARBENCH SOURCE_DIR
set -euo pipefail
sarbench=$1
src=$2
. "$src/tests/analysis/need_tool.sh"
need_tool chromium chromium
# libjs-vega is files, not a binary: installed as need_tool would, else skipped.
if [ ! -f /usr/share/javascript/vega/vega-view.js ]; then
  sudo=()
  [ "$(id -u)" = 0 ] || { sudo -n true 2>/dev/null && sudo=(sudo -n); } || { echo "SKIP: libjs-vega missing"; exit 77; }
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y --no-install-recommends libjs-vega >/dev/null 2>&1 ||
    { "${sudo[@]}" apt-get update >/dev/null 2>&1;
      DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y --no-install-recommends libjs-vega >/dev/null 2>&1; }
  [ -f /usr/share/javascript/vega/vega-view.js ] || { echo "FAIL: could not install libjs-vega"; exit 1; }
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$sarbench" run "$src/scenarios/sarenv_medium.json" --out "$tmp/sarenv" --force --save-paths --save-curves >/dev/null 2>&1
"$sarbench" run "$src/scenarios/fleet_sweep.json" --out "$tmp/fleet" --force --save-paths --save-curves >/dev/null 2>&1
"$sarbench" report "$tmp/sarenv" "$tmp/fleet" --html "$tmp/page.html" 2>"$tmp/report.err"
[ -s "$tmp/page.html" ] || fail "no page written"
grep -q "results page" "$tmp/report.err" || fail "no summary line: $(cat "$tmp/report.err")"
# Self-contained: no external script, style sheet, image or frame.
if grep -Eqi '<(script|img|iframe)[^>]* src=|<link[^>]* href=' "$tmp/page.html"; then fail "the page references a file"; fi
# The same inputs give the same bytes.
"$sarbench" report "$tmp/sarenv" "$tmp/fleet" --html "$tmp/again.html" 2>/dev/null
cmp -s "$tmp/page.html" "$tmp/again.html" || fail "two writes of the page differ"

# Network off: every host name fails to resolve and the proxy is a closed port.
chrome=(/usr/bin/chromium --headless --no-sandbox --disable-gpu --no-first-run --hide-scrollbars
        --host-resolver-rules="MAP * ~NOTFOUND" --proxy-server=127.0.0.1:9 --user-data-dir="$tmp/profile"
        --virtual-time-budget=10000 --window-size=1300,2400)
dom() {  # dom HASH OUT: the rendered DOM; Chromium's log (console messages included) in OUT.log
  timeout 120 "${chrome[@]}" --enable-logging=stderr --v=0 --dump-dom "file://$tmp/page.html$1" >"$2" 2>"$2.log" ||
    fail "chromium failed on $1: $(tail -3 "$2.log")"
  grep -q '<div id="status" class="status">ok</div>' "$2" ||
    fail "page $1 did not render: $(grep -o '<div id="status"[^<]*</div>' "$2" || echo 'no status element')"
  if grep -q "CONSOLE" "$2.log"; then fail "console output on $1: $(grep CONSOLE "$2.log" | head -3)"; fi
}
dom "#metric=pos" "$tmp/pos.html"
dom "#metric=path_length_m&by=algorithm,vehicles&trial=1:20" "$tmp/length.html"
grep -q '<h2 id="box-title">pos by' "$tmp/pos.html" || fail "#metric=pos: the box plot is not of pos"
grep -q '<h2 id="box-title">path length (m) by algorithm, vehicles' "$tmp/length.html" ||
  fail "#metric=path_length_m&by=algorithm,vehicles: the box plot is not of path length by algorithm, vehicles"
grep -q 'aria-label="trial 1:20 path"' "$tmp/length.html" || fail "#trial=1:20: the map is not of that trial"
# Four vehicles in trial 20 of the fleet sweep: four path colours in the legend.
[ "$(grep -o '>vehicle [0-9]<' "$tmp/length.html" | sort -u | wc -l)" = 4 ] || fail "trial 1:20: not four vehicles mapped"

# The table: a filter keeps the matching groups, a sort orders them.
/usr/bin/python3 - "$tmp" "$sarbench" <<'PY' || exit 1
import json, re, subprocess, sys
tmp, sarbench = sys.argv[1], sys.argv[2]
page = open(tmp + "/page.html").read()
data = json.loads(re.search(r'<script type="application/json" id="sarbench-data">(.*?)</script>', page, re.S).group(1))
# Every group the report has, with its confidence interval.
report = json.loads(subprocess.run([sarbench, "report", tmp + "/sarenv", tmp + "/fleet", "--format", "json"],
                                   capture_output=True, text=True, check=True).stdout)
want = [(g["key"], g["metrics"]["pos"]["ci95"]) for s in report["sections"] for g in s["groups"]]
got = [(g["key"], g["metrics"]["pos"]["ci95"]) for g in data["groups"]]
assert got == want, "the page's groups differ from `sarbench report --format json`"
# Priors are embedded in at most 200 x 200 blocks.
for s in data["scenes"]:
    p = s["prior"]
    assert p and p["cols"] <= 200 and p["rows"] <= 200 and len(p["values"]) == p["cols"] * p["rows"], "prior blocks"
    assert max(p["values"]) == 1000
PY
dom "#metric=pos&filter=spiral" "$tmp/filter.html"
rows=$(/usr/bin/python3 -c "
import re,sys; t=open(sys.argv[1]).read(); body=re.search(r'<table id=\"groups\">.*?<tbody>(.*?)</tbody>', t, re.S).group(1)
print(body.count('<tr'))" "$tmp/filter.html")
[ "$rows" = 1 ] || fail "#filter=spiral: $rows table rows, not 1 (spiral_long_edge_first)"
dom "#metric=pos&sort=pos&desc=1" "$tmp/sort.html"
/usr/bin/python3 - "$tmp/sort.html" <<'PY' || fail "#sort=pos&desc=1: the pos column is not descending"
import re, sys
t = open(sys.argv[1]).read()
body = re.search(r'<table id="groups">.*?<tbody>(.*?)</tbody>', t, re.S).group(1)
cells = [float(c) for c in re.findall(r'<td class="chosen"[^>]*>([-0-9.e]+)', body)]
assert len(cells) > 10 and cells == sorted(cells, reverse=True), cells
PY

# Two hash states, two different pictures.
timeout 120 "${chrome[@]}" --screenshot="$tmp/pos.png" "file://$tmp/page.html#metric=pos" >/dev/null 2>&1
timeout 120 "${chrome[@]}" --screenshot="$tmp/length.png" "file://$tmp/page.html#metric=path_length_m" >/dev/null 2>&1
[ -s "$tmp/pos.png" ] && [ -s "$tmp/length.png" ] || fail "no screenshot"
if cmp -s "$tmp/pos.png" "$tmp/length.png"; then fail "#metric=pos and #metric=path_length_m look the same"; fi

# Bad output paths: exit 2, one line, nothing left behind.
bad() {  # bad PATH WHAT
  set +e
  "$sarbench" report "$tmp/sarenv" --html "$1" >/dev/null 2>"$tmp/bad.err"
  local rc=$?
  set -e
  [ "$rc" = 2 ] || fail "--html $2: exit $rc, not 2"
  [ "$(wc -l <"$tmp/bad.err")" = 1 ] || fail "--html $2: not one line: $(cat "$tmp/bad.err")"
  grep -q -- "--html" "$tmp/bad.err" || fail "--html $2: the message does not name the option: $(cat "$tmp/bad.err")"
}
touch "$tmp/plain"
bad "$tmp/plain/page.html" "under a regular file"
mkdir "$tmp/adir"
bad "$tmp/adir" "onto a directory"
[ -z "$(ls -A "$tmp/adir")" ] && [ ! -e "$tmp/adir.tmp" ] || fail "--html onto a directory left a file behind"
ls "$tmp" | grep -q '\.tmp' && fail "a temporary file was left behind: $(ls "$tmp")"
# libjs-vega missing: exit 2 naming the package, no page.
set +e
SARBENCH_JAVASCRIPT_DIR="$tmp/none" "$sarbench" report "$tmp/sarenv" --html "$tmp/novega.html" >/dev/null 2>"$tmp/bad.err"
rc=$?
set -e
[ "$rc" = 2 ] && [ "$(wc -l <"$tmp/bad.err")" = 1 ] && grep -q libjs-vega "$tmp/bad.err" ||
  fail "without libjs-vega: exit $rc, $(cat "$tmp/bad.err")"
[ ! -e "$tmp/novega.html" ] || fail "without libjs-vega a page was written"
echo "html page: ok"
