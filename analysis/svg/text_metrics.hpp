#pragma once
// How wide a line of text is in the figures' font (DejaVu Sans, the first
// of the SVG's font-family and what Debian's rsvg-convert and Chromium
// draw): per-character advance widths from the font's hmtx table, so that
// layout can wrap, shorten and place labels without overlaps.
#include <string>
#include <vector>

namespace sarbench {

// Width in px of `s` (UTF-8) at `font_px`; characters beyond ASCII count
// one em, more than any of DejaVu Sans' Latin letters.
double text_width(const std::string& s, double font_px = 13.0, bool bold = false);

// `s` broken at spaces into lines of at most `max_px` (a word longer than
// that is shortened); at most `max_lines`, the last shortened to fit.
std::vector<std::string> wrap_text(const std::string& s, double max_px, double font_px, bool bold = false,
                                   std::size_t max_lines = 2);

// `s` cut to fit `max_px` with a trailing ellipsis ("…") when it must be.
std::string shorten_text(const std::string& s, double max_px, double font_px, bool bold = false);

}  // namespace sarbench
