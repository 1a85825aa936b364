#pragma once
// A table of text cells, rendered as GitHub Markdown (reports and
// comparisons; the LaTeX report lays its tables out in report/latex_table).
#include <string>
#include <vector>

namespace sarbench {

struct TextTable {
  std::vector<std::string> header;
  std::vector<bool> right_aligned;  // per column; missing entries are left-aligned
  std::vector<std::vector<std::string>> rows;

  // Cells containing '|' are escaped so a parameter string cannot break the table.
  std::string markdown() const;
};

}  // namespace sarbench
