#!/usr/bin/python3
"""Checks the text of SVG figures: no two text elements' boxes overlap and
every text lies inside the canvas.

A text's box is estimated from DejaVu Sans' advance widths (the figures'
font; the table is read from the font's hmtx table, Book and Bold), its
font-size (inherited), text-anchor (start, middle, end) and a rotate()
transform: from 0.76 em above the baseline to 0.22 em below it.

Usage: svg_text_layout.py FILE.svg...   exit 0: all clean; 1: a problem (each printed)
"""
import math
import re
import sys
import xml.etree.ElementTree as ET

REGULAR = [
    0.3179, 0.4009, 0.4600, 0.8379, 0.6362, 0.9502, 0.7798, 0.2749, 0.3901, 0.3901,
    0.5000, 0.8379, 0.3179, 0.3608, 0.3179, 0.3369, 0.6362, 0.6362, 0.6362, 0.6362,
    0.6362, 0.6362, 0.6362, 0.6362, 0.6362, 0.6362, 0.3369, 0.3369, 0.8379, 0.8379,
    0.8379, 0.5308, 1.0000, 0.6841, 0.6860, 0.6982, 0.7700, 0.6318, 0.5752, 0.7749,
    0.7520, 0.2949, 0.2949, 0.6558, 0.5571, 0.8628, 0.7480, 0.7871, 0.6030, 0.7871,
    0.6948, 0.6348, 0.6108, 0.7319, 0.6841, 0.9888, 0.6851, 0.6108, 0.6851, 0.3901,
    0.3369, 0.3901, 0.8379, 0.5000, 0.5000, 0.6128, 0.6348, 0.5498, 0.6348, 0.6152,
    0.3521, 0.6348, 0.6338, 0.2778, 0.2778, 0.5791, 0.2778, 0.9741, 0.6338, 0.6118,
    0.6348, 0.6348, 0.4111, 0.5210, 0.3921, 0.6338, 0.5918, 0.8179, 0.5918, 0.5918,
    0.5249, 0.6362, 0.3369, 0.6362, 0.8379,
]
BOLD = [
    0.3481, 0.4561, 0.5210, 0.8379, 0.6958, 1.0020, 0.8721, 0.3062, 0.4570, 0.4570,
    0.5229, 0.8379, 0.3799, 0.4150, 0.3799, 0.3652, 0.6958, 0.6958, 0.6958, 0.6958,
    0.6958, 0.6958, 0.6958, 0.6958, 0.6958, 0.6958, 0.3999, 0.3999, 0.8379, 0.8379,
    0.8379, 0.5801, 1.0000, 0.7739, 0.7622, 0.7339, 0.8301, 0.6831, 0.6831, 0.8208,
    0.8369, 0.3721, 0.3721, 0.7749, 0.6372, 0.9951, 0.8369, 0.8501, 0.7329, 0.8501,
    0.7700, 0.7202, 0.6821, 0.8120, 0.7739, 1.1030, 0.7710, 0.7241, 0.7251, 0.4570,
    0.3652, 0.4570, 0.8379, 0.5000, 0.5000, 0.6748, 0.7158, 0.5928, 0.7158, 0.6782,
    0.4351, 0.7158, 0.7119, 0.3428, 0.3428, 0.6650, 0.3428, 1.0420, 0.7119, 0.6870,
    0.7158, 0.7158, 0.4932, 0.5952, 0.4780, 0.7119, 0.6519, 0.9238, 0.6450, 0.6519,
    0.5820, 0.7119, 0.3652, 0.7119, 0.8379,
]
ASCENT, DESCENT = 0.76, 0.22
SLACK = 0.5  # px: boxes that share an edge do not overlap


def text_width(s, size, bold):
    table = BOLD if bold else REGULAR
    return size * sum(table[ord(c) - 32] if 32 <= ord(c) < 127 else 1.0 for c in s)


def local(tag):
    return tag.rsplit("}", 1)[-1]


def boxes(path):
    root = ET.parse(path).getroot()
    width, height = float(root.get("width")), float(root.get("height"))
    out = []

    def walk(el, size, bold, anchor):
        size = float(el.get("font-size", size))
        weight = el.get("font-weight")
        if weight is not None:
            bold = weight in ("bold", "700", "800", "900")
        anchor = el.get("text-anchor", anchor)
        tag = local(el.tag)
        if tag in ("defs", "title", "pattern"):
            return
        if tag == "g" and el.get("transform"):
            raise SystemExit(f"{path}: a group with a transform ({el.get('transform')}): not supported by this check")
        if tag == "text":
            content = "".join(el.itertext())
            if not content.strip():
                return
            x, y = float(el.get("x", 0)), float(el.get("y", 0))
            w = text_width(content, size, bold)
            x0 = x - w / 2 if anchor == "middle" else x - w if anchor == "end" else x
            corners = [(x0, y - ASCENT * size), (x0 + w, y - ASCENT * size), (x0 + w, y + DESCENT * size),
                       (x0, y + DESCENT * size)]
            t = el.get("transform")
            if t:
                m = re.fullmatch(r"\s*rotate\(\s*([-0-9.e]+)(?:[ ,]+([-0-9.e]+)[ ,]+([-0-9.e]+))?\s*\)\s*", t)
                if not m:
                    raise SystemExit(f"{path}: text transform {t!r} not supported by this check")
                a = math.radians(float(m.group(1)))
                cx, cy = float(m.group(2) or 0), float(m.group(3) or 0)
                corners = [(cx + (px - cx) * math.cos(a) - (py - cy) * math.sin(a),
                            cy + (px - cx) * math.sin(a) + (py - cy) * math.cos(a)) for px, py in corners]
            xs, ys = [c[0] for c in corners], [c[1] for c in corners]
            out.append((content, min(xs), min(ys), max(xs), max(ys)))
            return
        for child in el:
            walk(child, size, bold, anchor)

    walk(root, 13.0, False, "start")
    return width, height, out


def problems(path):
    width, height, texts = boxes(path)
    found = []
    for t, x0, y0, x1, y1 in texts:
        if x0 < -SLACK or y0 < -SLACK or x1 > width + SLACK or y1 > height + SLACK:
            found.append(f"{path}: {t!r} leaves the {width:g} x {height:g} canvas "
                         f"(box {x0:.1f},{y0:.1f} - {x1:.1f},{y1:.1f})")
    for i in range(len(texts)):
        a = texts[i]
        for b in texts[i + 1:]:
            if (min(a[3], b[3]) - max(a[1], b[1]) > SLACK) and (min(a[4], b[4]) - max(a[2], b[2]) > SLACK):
                found.append(f"{path}: {a[0]!r} overlaps {b[0]!r}")
    return found, len(texts)


def main(paths):
    bad = 0
    total = 0
    for p in paths:
        found, n = problems(p)
        total += n
        for f in found:
            print("FAIL:", f)
        bad += len(found)
    if bad:
        print(f"{bad} text layout problem(s) in {len(paths)} SVG(s)")
        return 1
    print(f"ok: {total} texts in {len(paths)} SVGs, none overlapping, all on the canvas")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
