#pragma once
// A results CSV read back into memory: header plus rows of string cells,
// parsed per RFC 4180 (quoted fields, doubled quotes, embedded newlines).
#include <string>
#include <vector>

namespace sarbench {

struct ResultsTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;

  // Index of a column, or -1.
  int column(const std::string& name) const;
};

// Throws std::runtime_error naming the file and line on malformed input.
ResultsTable parse_results_csv(const std::string& text, const std::string& file);
ResultsTable read_results_csv(const std::string& path);

}  // namespace sarbench
