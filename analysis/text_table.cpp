#include "analysis/text_table.hpp"

namespace sarbench {

namespace {
std::string markdown_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out;
}

std::string markdown_line(const std::vector<std::string>& cells) {
  std::string s = "|";
  for (const std::string& c : cells) {
    s += ' ';
    s += markdown_cell(c) + " |";
  }
  return s + "\n";
}

}  // namespace

std::string TextTable::markdown() const {
  std::string s = markdown_line(header);
  s += "|";
  for (std::size_t i = 0; i < header.size(); ++i)
    s += (i < right_aligned.size() && right_aligned[i]) ? "---:|" : "---|";
  s += "\n";
  for (const auto& r : rows) s += markdown_line(r);
  return s;
}

}  // namespace sarbench
