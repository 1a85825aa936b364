#pragma once
// A table for a paper, as LaTeX: booktabs rules; the header wrapped over
// lines, the unit on its last; numbers right-aligned, their decimal
// points aligned (a column printed at one precision is so already; in one
// whose cells differ in decimals the shorter are padded with invisible
// digits); long text values
// abbreviated with a key letter and spelled out under the table; and the
// page fit chosen from an estimate of the width (latex_width.hpp): as it is
// when it fits \textwidth, scaled down a little when it is at most
// kScaleAtMost too wide, else on a landscape page (pdflscape), scaled down
// to that page only when wider still.
#include <string>
#include <utility>
#include <vector>

namespace sarbench {

struct LatexColumn {
  std::string label;  // plain text
  std::string unit;   // plain, "m", "m^2", "%"; empty: none
  bool numeric = false;
  std::vector<std::string> cells;  // plain text, one per row; "" prints as an en dash
};

struct LatexTable {
  std::string caption;  // plain text
  std::string label;    // \label key
  std::vector<LatexColumn> columns;
  // Leading columns that name the row's group: a value equal to the one
  // above it (and so are all the key values left of it) is left blank, and
  // a thin space separates the blocks of the first column.
  std::size_t key_columns = 0;
  std::vector<std::string> notes;  // plain text, a paragraph under the table
};

enum class PageFit { portrait, scaled, landscape, landscape_scaled };

struct LatexLayout {
  double width_pt = 0.0;  // estimated natural width of the tabular
  PageFit fit = PageFit::portrait;
  std::vector<std::pair<std::string, std::string>> legend;  // key letter, full value
};

// Text cells longer than this many characters are abbreviated: to at most
// 12 and the marks (about 3.5 characters wide), so that it saves something.
inline constexpr std::size_t kLongValue = 18;
// Wider than \textwidth by at most this factor: scaled down (fonts stay
// above 7.8 pt) rather than turned to landscape.
inline constexpr double kScaleAtMost = 1.15;

std::string page_fit_name(PageFit fit);
LatexLayout latex_layout(const LatexTable& table);
// The table float(s): more rows than fit one page go into parts, each a
// float of its own with the caption marked "(continued)". Preceded by a
// comment line with the width estimate and the fit chosen.
std::string render_latex_table(const LatexTable& table);
// The packages the rendered table needs beyond booktabs: "graphicx" when
// scaled, "pdflscape" when landscape.
std::vector<std::string> latex_table_packages(const LatexTable& table);

}  // namespace sarbench
