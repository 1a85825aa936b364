#pragma once
// A minimal SVG writer. Coordinates are printed with two decimals (fixed,
// locale-free), so the same figure gives the same bytes everywhere.
#include <string>
#include <utility>
#include <vector>

namespace sarbench {

using Point2 = std::pair<double, double>;

class SvgDocument {
 public:
  SvgDocument(int width, int height, const std::string& title);

  // `attributes` is raw attribute text, e.g. R"(stroke="#333" fill="none")".
  void line(double x1, double y1, double x2, double y2, const std::string& attributes);
  void polyline(const std::vector<Point2>& points, const std::string& attributes);
  void polygon(const std::vector<Point2>& points, const std::string& attributes);
  void rect(double x, double y, double w, double h, const std::string& attributes);
  void circle(double cx, double cy, double r, const std::string& attributes);
  void text(double x, double y, const std::string& content, const std::string& attributes = "");
  void begin_group(const std::string& attributes);
  void end_group();
  // Markup added verbatim (definitions such as arrow markers).
  void raw(const std::string& markup);

  int width() const { return width_; }
  int height() const { return height_; }
  std::string str() const;

  static std::string num(double v);
  static std::string escape(const std::string& text);

 private:
  int width_, height_;
  std::string body_;
};

}  // namespace sarbench
