#include "analysis/report/latex_table.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/latex_escape.hpp"
#include "analysis/number_format.hpp"
#include "analysis/report/latex_width.hpp"

namespace sarbench {

namespace {

// Rows of one float: what a page holds in \small (11 pt a row) under the
// caption, the header and the notes; a landscape page is \textwidth high.
constexpr std::size_t kRowsPortrait = 36;
constexpr std::size_t kRowsLandscape = 20;

std::size_t code_points(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

// The first characters of a long value: up to a separator that leaves 6 to
// 12 characters (so "spiral_long_edge_first" keeps "spiral_long"), else 10.
std::string abbreviation_prefix(const std::string& s) {
  std::size_t cut = 0;
  for (std::size_t i = 6; i <= 12 && i < s.size(); ++i)
    if (std::string("_ =;,-/.").find(s[i]) != std::string::npos) cut = i;
  if (cut == 0) {
    cut = std::min<std::size_t>(10, s.size());
    while (cut > 0 && (s[cut] & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
  }
  return s.substr(0, cut);
}

std::string key_name(std::size_t i) {
  std::string k;
  for (++i; i > 0; i = (i - 1) / 26) k.insert(k.begin(), static_cast<char>('a' + (i - 1) % 26));
  return k;
}

// "m^2" as m with a superscript 2.
std::string unit_tex(const std::string& unit) {
  const std::size_t caret = unit.find('^');
  if (caret == std::string::npos) return latex_escape(unit);
  return latex_escape(unit.substr(0, caret)) + "\\textsuperscript{" + latex_escape(unit.substr(caret + 1)) + "}";
}

// Escaped, with a permitted line break after each of `after`, for text
// that holds long values without spaces (a params string, a legend entry).
std::string breakable(const std::string& s, const std::string& after = ";,=/") {
  std::string out, run;
  for (char c : s) {
    run += c;
    if (after.find(c) != std::string::npos) {
      out += latex_escape(run) + "\\allowbreak{}";
      run.clear();
    }
  }
  return out + latex_escape(run);
}

// The label's words; a word of one or two letters stays with the next
// ("t POS50", not "t" over "POS50").
std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> words;
  std::string w;
  for (char c : s) {
    if (c == ' ') {
      if (w.size() > 2) {
        words.push_back(w);
        w.clear();
      } else if (!w.empty()) {
        w += ' ';
      }
    } else {
      w += c;
    }
  }
  if (!w.empty()) words.push_back(w);
  return words;
}

// The decimals of each cell of a number column, and the most: a column
// whose cells differ in decimals (one of several metrics' values) pads
// its shorter ones with invisible digits (\phantom), so that in the
// right-aligned column the decimal points align.
std::size_t decimals_of(const std::string& v) {
  const std::size_t point = v.find('.');
  return point == std::string::npos ? 0 : v.size() - point - 1;
}

std::size_t most_decimals(const LatexColumn& c) {
  std::size_t most = 0;
  for (const std::string& v : c.cells) most = std::max(most, decimals_of(v));
  return most;
}

struct Prepared {
  std::vector<std::vector<std::string>> header;  // per column: LaTeX lines, top to bottom
  std::vector<std::vector<std::string>> cells;   // per column, per row: LaTeX
  LatexLayout layout;
};

Prepared prepare(const LatexTable& t) {
  Prepared p;
  std::vector<std::string> keyed;  // full values in key order
  double total = 0.0;
  for (const LatexColumn& c : t.columns) {
    std::vector<std::string> tex;
    double width = 0.0;
    const std::size_t most = c.numeric ? most_decimals(c) : 0;
    for (const std::string& v : c.cells) {
      double w = 0.0;
      // The invisible rest of a number with fewer decimals than the column's most.
      std::string pad;
      if (c.numeric && decimals_of(v) < most) {
        if (v.find('.') == std::string::npos) pad += '.';
        pad.append(most - decimals_of(v), '0');
        w = small_text_width_pt(pad);
        pad.insert(0, "\\phantom{").append(1, '}');
      }
      if (v.empty()) {
        tex.push_back("--" + pad);
        w += small_text_width_pt("0");  // an en dash is as wide as a digit
      } else if (!c.numeric && code_points(v) > kLongValue) {
        auto it = std::find(keyed.begin(), keyed.end(), v);
        if (it == keyed.end()) it = keyed.insert(keyed.end(), v);
        const std::string key = key_name(static_cast<std::size_t>(it - keyed.begin()));
        const std::string prefix = abbreviation_prefix(v);
        tex.push_back(latex_escape(prefix) + "\\ldots{}\\textsuperscript{" + key + "}");
        w = small_text_width_pt(prefix) + abbreviation_marks_width_pt(key);
      } else {
        tex.push_back(latex_escape(v) + pad);
        w += small_text_width_pt(v);
      }
      width = std::max(width, w);
    }
    // The label wrapped to the column's width (or its longest word), the unit under it.
    const std::vector<std::string> words = split_words(c.label);
    double limit = width;
    for (const std::string& w : words) limit = std::max(limit, small_text_width_pt(w));
    std::vector<std::string> lines;
    for (const std::string& w : words) {
      if (!lines.empty() && small_text_width_pt(lines.back() + " " + w) <= limit)
        lines.back() += " " + w;
      else
        lines.push_back(w);
    }
    std::vector<std::string> header;
    for (const std::string& l : lines) {
      header.push_back(latex_escape(l));
      width = std::max(width, small_text_width_pt(l));
    }
    if (!c.unit.empty()) {
      // Appended to an empty string: GCC 12's -Wrestrict misfires on "(" + string.
      std::string unit_line, plain;
      unit_line.append(1, '(').append(unit_tex(c.unit)).append(1, ')');
      header.push_back(unit_line);
      for (char ch : c.unit)
        if (ch != '^') plain += ch;
      width = std::max(width, small_text_width_pt(plain) + small_text_width_pt("()"));
    }
    total += width + 2.0 * kTabColSepPt;
    p.header.push_back(header);
    p.cells.push_back(tex);
  }
  for (std::size_t i = 0; i < keyed.size(); ++i) p.layout.legend.push_back({key_name(i), keyed[i]});
  p.layout.width_pt = total;
  // A margin for what the estimate leaves out (kerning: a few tenths of a point a column).
  constexpr double kMarginPt = 2.0;
  if (total <= kTextWidthPt - kMarginPt)
    p.layout.fit = PageFit::portrait;
  else if (total <= kTextWidthPt * kScaleAtMost)
    p.layout.fit = PageFit::scaled;
  else if (total <= kTextHeightPt)
    p.layout.fit = PageFit::landscape;
  else
    p.layout.fit = PageFit::landscape_scaled;
  return p;
}

std::size_t row_count(const LatexTable& t) { return t.columns.empty() ? 0 : t.columns.front().cells.size(); }

bool landscape(PageFit f) { return f == PageFit::landscape || f == PageFit::landscape_scaled; }
bool scaled(PageFit f) { return f == PageFit::scaled || f == PageFit::landscape_scaled; }

std::string line(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? " & " : "") + cells[i];
  return s + " \\\\\n";
}

}  // namespace

std::string page_fit_name(PageFit fit) {
  switch (fit) {
    case PageFit::portrait:
      return "fits \\textwidth";
    case PageFit::scaled:
      return "scaled down to \\linewidth";
    case PageFit::landscape:
      return "landscape page";
    case PageFit::landscape_scaled:
      return "landscape page, scaled down to \\linewidth";
  }
  return "";
}

LatexLayout latex_layout(const LatexTable& table) { return prepare(table).layout; }

std::vector<std::string> latex_table_packages(const LatexTable& table) {
  const PageFit f = latex_layout(table).fit;
  std::vector<std::string> out;
  if (scaled(f)) out.push_back("graphicx");
  if (landscape(f)) out.push_back("pdflscape");
  return out;
}

std::string render_latex_table(const LatexTable& t) {
  const Prepared p = prepare(t);
  const PageFit fit = p.layout.fit;
  const std::size_t n = row_count(t);
  const std::size_t per_part = landscape(fit) ? kRowsLandscape : kRowsPortrait;
  const std::size_t parts = std::max<std::size_t>(1, (n + per_part - 1) / per_part);

  std::string spec;
  for (const LatexColumn& c : t.columns) spec += c.numeric ? 'r' : 'l';
  std::size_t header_rows = 0;
  for (const auto& h : p.header) header_rows = std::max(header_rows, h.size());
  std::string header;
  for (std::size_t r = 0; r < header_rows; ++r) {
    std::vector<std::string> cells;
    for (const auto& h : p.header) {
      const std::size_t first = header_rows - h.size();  // bottom-aligned
      cells.push_back(r >= first ? h[r - first] : "");
    }
    header += line(cells);
  }
  // Notes: the caller's, then the abbreviations' legend.
  std::string notes;
  for (const std::string& note : t.notes) notes += (notes.empty() ? "" : "\\par ") + breakable(note);
  if (!p.layout.legend.empty()) {
    std::string legend = "Abbreviated:";
    for (std::size_t i = 0; i < p.layout.legend.size(); ++i)
      legend += std::string(i ? ";" : "") + " \\textsuperscript{" + p.layout.legend[i].first + "}\\," +
                breakable(p.layout.legend[i].second, "_;,=/");
    notes += (notes.empty() ? "" : "\\par ") + legend + ".";
  }
  // The notes as wide as the table (at least 60 % of the line, at most all of it).
  const double note_width = std::clamp(p.layout.width_pt, 0.6 * kTextWidthPt, kTextWidthPt);
  const std::string note_box = scaled(fit) || landscape(fit) ? "\\linewidth" : fixed_number(note_width, 0) + "pt";

  std::string out;
  for (std::size_t part = 0; part < parts; ++part) {
    const std::size_t begin = part * per_part, end = std::min(n, begin + per_part);
    out += (part ? "\n% " : "% ") + t.label + ": estimated width " + fixed_number(p.layout.width_pt, 0) +
           " pt (\\textwidth " + fixed_number(kTextWidthPt, 0) + " pt): " + page_fit_name(fit) + "\n";
    if (landscape(fit)) out += "\\begin{landscape}\n";
    out += "\\begin{table}[htbp]\n\\centering\n\\small\n";
    out += "\\caption{" + breakable(t.caption) + (part ? " (continued)" : "") + "}\n";
    if (part == 0 && !t.label.empty()) out += "\\label{" + t.label + "}\n";
    out += "\\smallskip\n";
    if (scaled(fit)) out += "\\resizebox{\\linewidth}{!}{%\n";
    out += "\\begin{tabular}{" + spec + "}\n\\toprule\n" + header + "\\midrule\n";
    // A thin space between the first column's blocks, when they are blocks (two rows or more on average).
    std::size_t blocks = 1;
    for (std::size_t r = begin + 1; r < end; ++r) blocks += t.columns[0].cells[r] != t.columns[0].cells[r - 1];
    const bool spaced = t.key_columns > 1 && end - begin >= 2 * blocks;
    for (std::size_t r = begin; r < end; ++r) {
      std::vector<std::string> cells;
      bool same_so_far = r > begin;
      for (std::size_t c = 0; c < t.columns.size(); ++c) {
        const bool key = c < t.key_columns && c + 1 < t.key_columns;  // the last key column always shows
        same_so_far = same_so_far && key && t.columns[c].cells[r] == t.columns[c].cells[r - 1];
        cells.push_back(same_so_far ? "" : p.cells[c][r]);
      }
      if (spaced && r > begin && t.columns[0].cells[r] != t.columns[0].cells[r - 1]) out += "\\addlinespace\n";
      out += line(cells);
    }
    out += "\\bottomrule\n\\end{tabular}\n";
    if (scaled(fit)) out += "}\n";
    if (!notes.empty())
      out += "\\par\\smallskip\n\\parbox{" + note_box + "}{\\footnotesize\\raggedright " + notes + "}\n";
    out += "\\end{table}\n";
    if (landscape(fit)) out += "\\end{landscape}\n";
  }
  return out;
}

}  // namespace sarbench
