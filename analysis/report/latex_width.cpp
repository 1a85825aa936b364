#include "analysis/report/latex_width.hpp"

namespace sarbench {

namespace {

// cmr10 advance widths in em (the TFM's design units), ASCII 32..126, as
// LaTeX prints them through latex_escape: \_ is a 0.36 em rule, \{ \}
// \textbackslash, \textasciitilde and \textasciicircum are 0.5 em, `<` `>`
// `|` are \textless, \textgreater, \textbar.
constexpr double kEm[95] = {
    // space ! " # $ % & ' ( ) * + , - . /
    0.3333, 0.2778, 0.5, 0.8333, 0.5, 0.8333, 0.7778, 0.2778, 0.3889, 0.3889, 0.5, 0.7778, 0.2778, 0.3333, 0.2778, 0.5,
    // 0..9
    0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5,
    // :      ;       <       =       >       ?       @
    0.2778, 0.2778, 0.7778, 0.7778, 0.7778, 0.4722, 0.7778,
    // A..Z
    0.75, 0.7083, 0.7222, 0.7639, 0.6806, 0.6528, 0.7847, 0.75, 0.3611, 0.5139, 0.7778, 0.625, 0.9167, 0.75, 0.7778,
    0.6806, 0.7778, 0.7361, 0.5556, 0.7222, 0.75, 0.75, 1.0278, 0.75, 0.75, 0.6111,
    // [      \     ]       ^    _     `
    0.2778, 0.5, 0.2778, 0.5, 0.36, 0.2778,
    // a..z
    0.5, 0.5556, 0.4444, 0.5556, 0.4444, 0.3056, 0.5, 0.5556, 0.2778, 0.3056, 0.5278, 0.2778, 0.8333, 0.5556, 0.5,
    0.5556, 0.5278, 0.3917, 0.3944, 0.3889, 0.5556, 0.5278, 0.7222, 0.5278, 0.5278, 0.4444,
    // {    |       }    ~
    0.5, 0.2778, 0.5, 0.5};

// cmr9 is drawn a little wider than cmr10 scaled down: its digits are 4.625 pt.
constexpr double kSmallEmPt = 9.0 * 4.625 / 4.5;

double char_em(unsigned char c) {
  if (c >= 32 && c <= 126) return kEm[c - 32];
  return 0.5;
}

}  // namespace

double small_text_width_pt(std::string_view text) {
  double em = 0.0;
  for (unsigned char c : text) {
    if ((c & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte
    em += char_em(c);
  }
  return em * kSmallEmPt;
}

double abbreviation_marks_width_pt(std::string_view key) {
  constexpr double kLdotsPt = 12.33;  // \ldots in \small
  // \textsuperscript sets the key in 6 pt letters (cmr6: wider per em,
  // about 8.1 pt to the em of cmr10's widths).
  double em = 0.0;
  for (unsigned char c : key) em += char_em(c);
  return kLdotsPt + em * 8.1;
}

}  // namespace sarbench
