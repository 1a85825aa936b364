#pragma once
// Synthetic result sets for the analysis tests: rows with the schema's
// columns, written to a temporary directory as results.csv.
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "result_format/columns.hpp"
#include "result_format/csv_text.hpp"

namespace sarbench::test {

using Cells = std::map<std::string, std::string>;

inline std::string csv_text(const std::vector<Cells>& rows) {
  std::string out = csv_header_line();
  for (const Cells& r : rows) {
    std::string line;
    bool first = true;
    for (const std::string& c : column_names()) {
      if (!first) line += ',';
      first = false;
      const auto it = r.find(c);
      if (it != r.end()) line += csv_escape(it->second);
    }
    out += line + "\n";
  }
  return out;
}

// A fresh, empty directory under the system temp directory.
inline std::filesystem::path temp_dir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("sarbench_analysis_test_" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// Writes DIR/results.csv (no manifest) and returns DIR.
inline std::string write_results(const std::string& name, const std::vector<Cells>& rows) {
  const std::filesystem::path dir = temp_dir(name);
  write_file(dir / "results.csv", csv_text(rows));
  return dir.string();
}

}  // namespace sarbench::test
