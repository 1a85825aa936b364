#include "analysis/svg/text_metrics.hpp"

#include <array>

namespace sarbench {

namespace {

// Advance widths in em of the printable ASCII characters (32-126) of
// DejaVu Sans Book and Bold (fonts-dejavu-core 2.37).
constexpr std::array<double, 95> kRegular = {
    0.3179, 0.4009, 0.4600, 0.8379, 0.6362, 0.9502, 0.7798, 0.2749, 0.3901, 0.3901,
    0.5000, 0.8379, 0.3179, 0.3608, 0.3179, 0.3369, 0.6362, 0.6362, 0.6362, 0.6362,
    0.6362, 0.6362, 0.6362, 0.6362, 0.6362, 0.6362, 0.3369, 0.3369, 0.8379, 0.8379,
    0.8379, 0.5308, 1.0000, 0.6841, 0.6860, 0.6982, 0.7700, 0.6318, 0.5752, 0.7749,
    0.7520, 0.2949, 0.2949, 0.6558, 0.5571, 0.8628, 0.7480, 0.7871, 0.6030, 0.7871,
    0.6948, 0.6348, 0.6108, 0.7319, 0.6841, 0.9888, 0.6851, 0.6108, 0.6851, 0.3901,
    0.3369, 0.3901, 0.8379, 0.5000, 0.5000, 0.6128, 0.6348, 0.5498, 0.6348, 0.6152,
    0.3521, 0.6348, 0.6338, 0.2778, 0.2778, 0.5791, 0.2778, 0.9741, 0.6338, 0.6118,
    0.6348, 0.6348, 0.4111, 0.5210, 0.3921, 0.6338, 0.5918, 0.8179, 0.5918, 0.5918,
    0.5249, 0.6362, 0.3369, 0.6362, 0.8379,
};
constexpr std::array<double, 95> kBold = {
    0.3481, 0.4561, 0.5210, 0.8379, 0.6958, 1.0020, 0.8721, 0.3062, 0.4570, 0.4570,
    0.5229, 0.8379, 0.3799, 0.4150, 0.3799, 0.3652, 0.6958, 0.6958, 0.6958, 0.6958,
    0.6958, 0.6958, 0.6958, 0.6958, 0.6958, 0.6958, 0.3999, 0.3999, 0.8379, 0.8379,
    0.8379, 0.5801, 1.0000, 0.7739, 0.7622, 0.7339, 0.8301, 0.6831, 0.6831, 0.8208,
    0.8369, 0.3721, 0.3721, 0.7749, 0.6372, 0.9951, 0.8369, 0.8501, 0.7329, 0.8501,
    0.7700, 0.7202, 0.6821, 0.8120, 0.7739, 1.1030, 0.7710, 0.7241, 0.7251, 0.4570,
    0.3652, 0.4570, 0.8379, 0.5000, 0.5000, 0.6748, 0.7158, 0.5928, 0.7158, 0.6782,
    0.4351, 0.7158, 0.7119, 0.3428, 0.3428, 0.6650, 0.3428, 1.0420, 0.7119, 0.6870,
    0.7158, 0.7158, 0.4932, 0.5952, 0.4780, 0.7119, 0.6519, 0.9238, 0.6450, 0.6519,
    0.5820, 0.7119, 0.3652, 0.7119, 0.8379,
};

const std::string kEllipsis = "\xE2\x80\xA6";

// Byte length of the UTF-8 character that starts with `lead`.
std::size_t char_length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if ((lead >> 5) == 0x6) return 2;
  if ((lead >> 4) == 0xE) return 3;
  if ((lead >> 3) == 0x1E) return 4;
  return 1;
}

}  // namespace

double text_width(const std::string& s, double font_px, bool bold) {
  const auto& table = bold ? kBold : kRegular;
  double em = 0.0;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    em += c >= 32 && c < 127 ? table[c - 32] : 1.0;
    i += char_length(c);
  }
  return em * font_px;
}

std::string shorten_text(const std::string& s, double max_px, double font_px, bool bold) {
  if (text_width(s, font_px, bold) <= max_px) return s;
  // Whole characters only, then the ellipsis.
  std::vector<std::size_t> ends;
  for (std::size_t i = 0; i < s.size();) {
    i += char_length(static_cast<unsigned char>(s[i]));
    ends.push_back(std::min(i, s.size()));
  }
  std::string best = kEllipsis;
  for (std::size_t end : ends) {
    std::string candidate = s.substr(0, end);
    while (!candidate.empty() && (candidate.back() == ' ' || candidate.back() == ',')) candidate.pop_back();
    if (text_width(candidate + kEllipsis, font_px, bold) > max_px) break;
    best = candidate + kEllipsis;
  }
  return best;
}

std::vector<std::string> wrap_text(const std::string& s, double max_px, double font_px, bool bold,
                                   std::size_t max_lines) {
  std::vector<std::string> words;
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t j = s.find(' ', i);
    const std::size_t end = j == std::string::npos ? s.size() : j;
    if (end > i) words.push_back(s.substr(i, end - i));
    i = end + 1;
  }
  std::vector<std::string> lines;
  std::string line;
  for (std::size_t w = 0; w < words.size(); ++w) {
    const std::string candidate = line.empty() ? words[w] : line + " " + words[w];
    if (line.empty() || text_width(candidate, font_px, bold) <= max_px) {
      line = candidate;
      continue;
    }
    lines.push_back(line);
    line = words[w];
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  if (max_lines == 0) max_lines = 1;
  if (lines.size() > max_lines) {
    std::string rest = lines[max_lines - 1];
    for (std::size_t k = max_lines; k < lines.size(); ++k) rest += " " + lines[k];
    lines.resize(max_lines);
    lines.back() = rest;
  }
  for (std::string& l : lines) l = shorten_text(l, max_px, font_px, bold);
  return lines;
}

}  // namespace sarbench
