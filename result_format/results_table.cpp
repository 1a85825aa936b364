#include "result_format/results_table.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sarbench {

int ResultsTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

ResultsTable parse_results_csv(const std::string& text, const std::string& file) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, field_started = false;
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"' && !field_started) {
      quoted = field_started = true;
    } else if (c == ',') {
      record.push_back(std::move(field));
      field.clear();
      field_started = false;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      record.push_back(std::move(field));
      field.clear();
      field_started = false;
      records.push_back(std::move(record));
      record.clear();
      ++line;
    } else {
      field += c;
      field_started = true;
    }
  }
  if (quoted) throw std::runtime_error(file + ": line " + std::to_string(line) + ": unterminated quoted field");
  if (field_started || !record.empty())
    throw std::runtime_error(file + ": line " + std::to_string(line) + ": last line is not terminated (truncated file?)");
  if (records.empty()) throw std::runtime_error(file + ": empty file, expected a header line");
  ResultsTable t;
  t.columns = std::move(records.front());
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != t.columns.size())
      throw std::runtime_error(file + ": record " + std::to_string(r + 1) + " has " + std::to_string(records[r].size()) +
                               " fields, the header has " + std::to_string(t.columns.size()));
    t.rows.push_back(std::move(records[r]));
  }
  return t;
}

ResultsTable read_results_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_results_csv(ss.str(), path);
}

}  // namespace sarbench
