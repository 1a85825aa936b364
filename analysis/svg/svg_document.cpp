#include "analysis/svg/svg_document.hpp"

#include <cmath>

#include "analysis/number_format.hpp"

namespace sarbench {

SvgDocument::SvgDocument(int width, int height, const std::string& title) : width_(width), height_(height) {
  body_ += "<title>" + escape(title) + "</title>\n";
  body_ += "<rect x=\"0\" y=\"0\" width=\"" + std::to_string(width) + "\" height=\"" + std::to_string(height) +
           "\" fill=\"#ffffff\"/>\n";
}

std::string SvgDocument::num(double v) {
  if (!std::isfinite(v)) return "0";
  std::string s = fixed_number(v, 2);
  // Trim trailing zeros: "12.50" -> "12.5", "3.00" -> "3".
  while (s.find('.') != std::string::npos && (s.back() == '0' || s.back() == '.')) {
    const bool dot = s.back() == '.';
    s.pop_back();
    if (dot) break;
  }
  return s == "-0" ? "0" : s;
}

std::string SvgDocument::escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

namespace {
std::string points_text(const std::vector<Point2>& points) {
  std::string s;
  for (const auto& [x, y] : points) {
    if (!s.empty()) s += ' ';
    s += SvgDocument::num(x) + "," + SvgDocument::num(y);
  }
  return s;
}
}  // namespace

void SvgDocument::line(double x1, double y1, double x2, double y2, const std::string& a) {
  body_ +=
      "<line x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" + num(y2) + "\" " + a + "/>\n";
}

void SvgDocument::polyline(const std::vector<Point2>& points, const std::string& a) {
  body_ += "<polyline points=\"" + points_text(points) + "\" " + a + "/>\n";
}

void SvgDocument::polygon(const std::vector<Point2>& points, const std::string& a) {
  body_ += "<polygon points=\"" + points_text(points) + "\" " + a + "/>\n";
}

void SvgDocument::rect(double x, double y, double w, double h, const std::string& a) {
  body_ += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" + num(h) + "\" " + a +
           "/>\n";
}

void SvgDocument::circle(double cx, double cy, double r, const std::string& a) {
  body_ += "<circle cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\" r=\"" + num(r) + "\" " + a + "/>\n";
}

void SvgDocument::text(double x, double y, const std::string& content, const std::string& a) {
  body_ += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\"" + (a.empty() ? "" : " " + a) + ">" + escape(content) +
           "</text>\n";
}

void SvgDocument::begin_group(const std::string& a) { body_ += "<g " + a + ">\n"; }
void SvgDocument::end_group() { body_ += "</g>\n"; }
void SvgDocument::raw(const std::string& markup) { body_ += markup; }

std::string SvgDocument::str() const {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
         std::to_string(width_) + "\" height=\"" + std::to_string(height_) + "\" viewBox=\"0 0 " +
         std::to_string(width_) + " " + std::to_string(height_) +
         "\" font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"13\">\n" + body_ + "</svg>\n";
}

}  // namespace sarbench
