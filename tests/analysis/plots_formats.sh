#!/bin/bash
# `plot --format`: PNG and PDF through rsvg-convert, chosen by --format or
# by --out's extension; the PNG has the SVG's size in pixels and the same
# input gives the same bytes (PDF too: dated by SOURCE_DATE_EPOCH, 0 unless set).
# Usage: plots_formats.sh SARBENCH SOURCE_DIR
set -euo pipefail
sarbench=$1
src=$2
. "$src/tests/analysis/need_tool.sh"
need_tool rsvg-convert librsvg2-bin
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$sarbench" run "$src/scenarios/battery_sorties.json" --out "$tmp/res" --force --save-paths --quiet >/dev/null 2>&1

"$sarbench" plot coverage "$tmp/res" --trial 0 --out "$tmp/map.svg"
"$sarbench" plot coverage "$tmp/res" --trial 0 --out "$tmp/map.png"
"$sarbench" plot coverage "$tmp/res" --trial 0 --out "$tmp/again.png"
"$sarbench" plot coverage "$tmp/res" --trial 0 --out "$tmp/map.pdf"
sleep 1  # a PDF dated by the clock would differ now
"$sarbench" plot coverage "$tmp/res" --trial 0 --out "$tmp/again.pdf"
"$sarbench" plot box "$tmp/res" --metric energy_wh --format png --out "$tmp/box.img"
"$sarbench" plot box "$tmp/res" --metric energy_wh --format svg --out "$tmp/box.png"
/usr/bin/python3 - "$tmp" <<'PY'
import re, struct, sys
d = sys.argv[1]
svg = open(f"{d}/map.svg").read()
w, h = (int(v) for v in re.search(r'<svg [^>]*width="(\d+)" height="(\d+)"', svg).groups())
png = open(f"{d}/map.png", "rb").read()
if png[:8] != b"\x89PNG\r\n\x1a\n":
    sys.exit("FAIL: map.png is not a PNG")
pw, ph = struct.unpack(">II", png[16:24])
if (pw, ph) != (w, h):
    sys.exit(f"FAIL: the PNG is {pw} x {ph}, the SVG {w} x {h}")
if not open(f"{d}/map.pdf", "rb").read(5) == b"%PDF-":
    sys.exit("FAIL: map.pdf is not a PDF")
if open(f"{d}/box.img", "rb").read(8) != b"\x89PNG\r\n\x1a\n":
    sys.exit("FAIL: --format png did not write a PNG")
if not open(f"{d}/box.png").read().startswith("<?xml"):
    sys.exit("FAIL: --format svg did not write an SVG")
PY
cmp "$tmp/map.png" "$tmp/again.png" || { echo "FAIL: the same figure gave different PNG bytes"; exit 1; }
cmp "$tmp/map.pdf" "$tmp/again.pdf" || { echo "FAIL: the same figure gave different PDF bytes"; exit 1; }
# Nothing left beside the outputs.
leftover=$(find "$tmp" -maxdepth 1 -name '*.tmp*' | wc -l)
[ "$leftover" = 0 ] || { echo "FAIL: temporary files left beside the figures"; exit 1; }
echo "ok: PNG and PDF figures through rsvg-convert"
