#include "result_format/csv_text.hpp"

#include <algorithm>
#include <limits>

#include "result_format/columns.hpp"
#include "result_format/result_row.hpp"

namespace sarbench {

char* write_csv_field(char* at, const std::string& field) {
  // One pass over the characters (find_first_of searches the set once a
  // character: a memchr call each).
  bool plain = true;
  for (const char c : field)
    if (c == ',' || c == '"' || c == '\r' || c == '\n') {
      plain = false;
      break;
    }
  if (plain) return std::copy(field.begin(), field.end(), at);
  *at++ = '"';
  for (const char c : field) {
    if (c == '"') *at++ = '"';
    *at++ = c;
  }
  *at++ = '"';
  return at;
}

void append_csv_field(std::string& out, const std::string& field) {
  const std::size_t start = out.size();
  out.resize(start + 2 * field.size() + 2);
  char* const first = out.data() + start;
  out.resize(start + static_cast<std::size_t>(write_csv_field(first, field) - first));
}

std::string csv_escape(const std::string& field) {
  std::string out;
  append_csv_field(out, field);
  return out;
}

double parse_special(const std::string& s) {
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  return std::numeric_limits<double>::quiet_NaN();
}

std::string csv_header_line() {
  std::string line;
  for (const ColumnInfo& c : columns()) {
    if (!line.empty()) line += ',';
    line += c.name;
  }
  return line + "\n";
}

std::string csv_row_line(const ResultRow& row) {
  std::string line;  // append_csv sizes it once
  row.append_csv(line);
  return line;
}

}  // namespace sarbench
