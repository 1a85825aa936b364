#!/bin/bash
# The LaTeX report compiles in a minimal document with booktabs. Skipped
# (exit 77) when pdflatex is not installed; texlive is not installed here.
# Usage: latex_compiles.sh SARBENCH SOURCE_DIR
set -euo pipefail
sarbench=$1
src=$2
if ! command -v pdflatex >/dev/null 2>&1; then
  echo "SKIP: pdflatex not installed"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$sarbench" run "$src/scenarios/thesis_coverage.json" --out "$tmp/cov" --force >/dev/null 2>&1
"$sarbench" report "$tmp/cov" --format latex --output "$tmp/report.tex"
printf '%s\n' '\documentclass{article}' '\usepackage{booktabs}' '\begin{document}' '\input{report.tex}' '\end{document}' >"$tmp/doc.tex"
(cd "$tmp" && pdflatex -interaction=nonstopmode -halt-on-error doc.tex >/dev/null) || { cat "$tmp/doc.log"; exit 1; }
test -s "$tmp/doc.pdf"
echo "ok: report.tex compiles"
