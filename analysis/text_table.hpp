#pragma once
// A table of text cells, rendered as GitHub Markdown or as a LaTeX booktabs
// tabular. Reports and comparisons build the cells once for both.
#include <string>
#include <vector>

namespace sarbench {

struct TextTable {
  std::vector<std::string> header;
  std::vector<bool> right_aligned;  // per column; missing entries are left-aligned
  std::vector<std::vector<std::string>> rows;

  // Cells containing '|' are escaped so a parameter string cannot break the table.
  std::string markdown() const;
  // A table float with \toprule, \midrule, \bottomrule; every cell escaped.
  std::string latex(const std::string& caption) const;
};

}  // namespace sarbench
