#pragma once
// How wide text prints in a LaTeX table, estimated from Computer Modern's
// character widths (the cmr10 metrics, scaled to cmr9 for \small in a 10 pt
// article), so a report can decide before LaTeX runs whether its table fits
// the page. Kerning and ligatures are ignored: they change a word by a few
// tenths of a point.
#include <string_view>

namespace sarbench {

// The page of a 10 pt article (letter or A4): what a table must fit.
inline constexpr double kTextWidthPt = 345.0;   // \textwidth
inline constexpr double kTextHeightPt = 550.0;  // \textheight: the width of a landscape page
inline constexpr double kTabColSepPt = 6.0;     // \tabcolsep, on both sides of every column

// Width in points of `text` (plain, before escaping) set in \small
// (9 pt) upright Computer Modern. Bytes of a multi-byte UTF-8 character
// count once, as a lowercase letter.
double small_text_width_pt(std::string_view text);

// Width of the marks an abbreviated cell adds to its prefix: \ldots and a
// superscript key letter.
double abbreviation_marks_width_pt(std::string_view key);

}  // namespace sarbench
