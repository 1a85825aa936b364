#include "analysis/text_table.hpp"

#include "analysis/latex_escape.hpp"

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

std::string latex_line(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? " & " : "") + latex_escape(cells[i]);
  return s + " \\\\\n";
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

std::string TextTable::latex(const std::string& caption) const {
  std::string spec;
  for (std::size_t i = 0; i < header.size(); ++i) spec += (i < right_aligned.size() && right_aligned[i]) ? 'r' : 'l';
  std::string s = "\\begin{table}[htbp]\n\\centering\n\\small\n\\caption{" + latex_escape(caption) + "}\n";
  s += "\\begin{tabular}{" + spec + "}\n\\toprule\n" + latex_line(header) + "\\midrule\n";
  for (const auto& r : rows) s += latex_line(r);
  s += "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
  return s;
}

}  // namespace sarbench
