#!/bin/bash
# The LaTeX report is a table a paper can use as it comes out. For
# scenarios/fleet_sweep.json and scenarios/thesis_coverage.json it compiles
# with pdflatex -halt-on-error in a minimal article that loads exactly the
# packages the report's first line names, with no overfull box and no
# float too large for its page; fleet_sweep's report is one page, which
# pdftoppm renders; thesis_coverage's at most a page per table. Every table's width as the report estimates it (its
# "% ...: estimated width N pt" comment) is within 8 % of the width LaTeX
# sets, so the portrait/scaled/landscape choice rests on a real measure.
# With OUT_DIR, the fleet_sweep page is also written there as a PNG
# cropped to the table (the docs' picture).
# Usage: latex_compiles.sh SARBENCH SOURCE_DIR [OUT_DIR]
set -euo pipefail
sarbench=$1
src=$2
out_dir=${3:-}
. "$src/tests/analysis/need_tool.sh"
need_tool pdflatex texlive-latex-base texlive-latex-recommended
need_tool pdftoppm poppler-utils
need_tool pdfinfo poppler-utils
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}

# compile NAME RESULTS_DIR: NAME.tex, NAME-doc.pdf and NAME-doc.log in $tmp.
compile() {
  local name=$1 results=$2
  "$sarbench" report "$results" --format latex --output "$tmp/$name.tex"
  local packages
  packages=$(sed -n '1s/^% sarbench report; needs \\usepackage{\([a-z,]*\)}$/\1/p' "$tmp/$name.tex")
  [ -n "$packages" ] || fail "$name.tex: the first line does not name the packages to load: $(head -1 "$tmp/$name.tex")"
  # Each tabular is boxed before it is set, and the box's width logged.
  cat >"$tmp/$name-doc.tex" <<EOF
\\documentclass{article}
\\usepackage{$packages}
\\pagestyle{empty}
\\newsavebox\\measured
\\let\\measuredtabular\\tabular
\\let\\endmeasuredtabular\\endtabular
\\renewenvironment{tabular}{\\begin{lrbox}{\\measured}\\measuredtabular}%
  {\\endmeasuredtabular\\end{lrbox}\\typeout{tabular width: \\the\\wd\\measured}\\usebox{\\measured}}
\\begin{document}
\\input{$name.tex}
\\end{document}
EOF
  (cd "$tmp" && pdflatex -interaction=nonstopmode -halt-on-error "$name-doc.tex" >/dev/null) ||
    { tail -30 "$tmp/$name-doc.log"; fail "$name.tex does not compile"; }
  local log="$tmp/$name-doc.log"
  if grep -q -E "^(Overfull|Underfull) \\\\[hv]box" "$log"; then
    grep -A2 -E "^(Overfull|Underfull) \\\\[hv]box" "$log" | head -20
    fail "$name.tex: a box is overfull or underfull (a table or note wider than its space)"
  fi
  if grep -q "Float too large" "$log"; then fail "$name.tex: a table is taller than the page"; fi
  # The estimates against LaTeX's widths, table by table.
  grep -o 'estimated width [0-9.]* pt' "$tmp/$name.tex" | awk '{print $3}' >"$tmp/$name.estimated"
  sed -n 's/^tabular width: \([0-9.]*\)pt$/\1/p' "$log" >"$tmp/$name.measured"
  [ -s "$tmp/$name.measured" ] || fail "$name.tex: no tabular was set"
  [ "$(wc -l <"$tmp/$name.estimated")" = "$(wc -l <"$tmp/$name.measured")" ] ||
    fail "$name.tex: $(wc -l <"$tmp/$name.estimated") width estimates for $(wc -l <"$tmp/$name.measured") tables"
  paste "$tmp/$name.estimated" "$tmp/$name.measured" | awk -v name="$name" '
    { d = ($1 - $2) / $2; if (d < 0) d = -d
      printf "%s: table %d estimated %s pt, set %s pt (%.1f %%)\n", name, NR, $1, $2, 100 * d
      if (d > 0.08) bad = 1 }
    END { exit bad }' || fail "$name.tex: a width estimate is off by more than 8 %"
}

"$sarbench" run "$src/scenarios/fleet_sweep.json" --out "$tmp/fleet" --force --quiet >/dev/null 2>&1
compile fleet "$tmp/fleet"
pages=$(pdfinfo "$tmp/fleet-doc.pdf" | awk '/^Pages:/ {print $2}')
[ "$pages" = 1 ] || fail "fleet_sweep's report is $pages pages, not one"
grep -q "Output written on fleet-doc.pdf (1 page" "$tmp/fleet-doc.log" || fail "the log does not say one page"
pdftoppm -png -r 100 -f 1 -l 1 "$tmp/fleet-doc.pdf" "$tmp/fleet-page"
png=$(ls "$tmp"/fleet-page*.png)
[ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "pdftoppm wrote no PNG"
# Every varying parameter is a column of its own: no params string is left.
grep -q 'partition=' "$tmp/fleet.tex" && fail "fleet.tex still prints a params string"
grep -q -F '\toprule' "$tmp/fleet.tex" || fail "fleet.tex: no booktabs rules"

"$sarbench" run "$src/scenarios/thesis_coverage.json" --out "$tmp/cov" --force --quiet >/dev/null 2>&1
compile cov "$tmp/cov"
# Its two tables (groups, reference values) are floats: LaTeX may put them on a page each.
pages=$(pdfinfo "$tmp/cov-doc.pdf" | awk '/^Pages:/ {print $2}')
tables=$(grep -c -F '\begin{table}' "$tmp/cov.tex")
[ "$pages" -le "$tables" ] || fail "thesis_coverage's report is $pages pages for $tables tables"

if [ -n "$out_dir" ]; then
  need_tool pdftotext poppler-utils
  # The page cropped to its text (pdftotext's word boxes, in pt), with a margin.
  pdftotext -bbox "$tmp/fleet-doc.pdf" "$tmp/fleet-words.html"
  read -r x0 y0 x1 y1 < <(sed -n 's/.*xMin="\([0-9.]*\)" yMin="\([0-9.]*\)" xMax="\([0-9.]*\)" yMax="\([0-9.]*\)".*/\1 \2 \3 \4/p' \
    "$tmp/fleet-words.html" | awk 'NR == 1 {a = $1; b = $2; c = $3; d = $4}
      {if ($1 < a) a = $1; if ($2 < b) b = $2; if ($3 > c) c = $3; if ($4 > d) d = $4}
      END {m = 8; print a - m, b - m, c + m, d + m}')
  dpi=150
  s=$(awk -v d=$dpi 'BEGIN {print d / 72}')
  px() { awk -v v="$1" -v s="$s" 'BEGIN {printf "%d", v * s}'; }
  pdftoppm -png -r $dpi -singlefile -x "$(px "$x0")" -y "$(px "$y0")" -W "$(px "$(awk -v a="$x0" -v b="$x1" 'BEGIN {print b - a}')")" \
    -H "$(px "$(awk -v a="$y0" -v b="$y1" 'BEGIN {print b - a}')")" "$tmp/fleet-doc.pdf" "$out_dir/report_latex_fleet_sweep"
  echo "$out_dir/report_latex_fleet_sweep.png"
fi
echo "ok: the LaTeX reports of fleet_sweep and thesis_coverage compile to one page each, fit, and render"
