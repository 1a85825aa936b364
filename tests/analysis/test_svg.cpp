// The SVG writer and axis scales.
#include <catch2/catch.hpp>

#include "analysis/svg/axis_scale.hpp"
#include "analysis/svg/svg_document.hpp"

using namespace sarbench;

TEST_CASE("SVG numbers are fixed, trimmed and locale-free; text is escaped") {
  CHECK(SvgDocument::num(12.5) == "12.5");
  CHECK(SvgDocument::num(3.0) == "3");
  CHECK(SvgDocument::num(-0.001) == "0");
  CHECK(SvgDocument::num(100.126) == "100.13");
  CHECK(SvgDocument::escape("a<b & \"c\">") == "a&lt;b &amp; &quot;c&quot;&gt;");
  SvgDocument svg(100, 50, "t & u");
  svg.text(1, 2, "x<y");
  const std::string s = svg.str();
  CHECK(s.rfind("<?xml", 0) == 0);
  CHECK_THAT(s, Catch::Contains("<title>t &amp; u</title>"));
  CHECK_THAT(s, Catch::Contains(">x&lt;y</text>"));
  CHECK_THAT(s, Catch::EndsWith("</svg>\n"));
}

TEST_CASE("axis ticks are 1, 2 or 5 times a power of ten") {
  CHECK(nice_step(100, 5) == 20);
  CHECK(nice_step(7, 6) == 2);
  CHECK(nice_step(0.3, 6) == Approx(0.05));
  const AxisScale a = AxisScale(3, 97, 0, 100).nice();
  CHECK(a.lo() == 0);
  CHECK(a.hi() == 100);
  CHECK(a.ticks() == std::vector<double>{0, 20, 40, 60, 80, 100});
  CHECK(a(50) == Approx(50));
  const AxisScale y(0, 10, 200, 0);
  CHECK(y(10) == Approx(0));
  const AxisScale l(10, 10000, 0, 300, true);
  CHECK(l.ticks() == std::vector<double>{10, 100, 1000, 10000});
  CHECK(l(100) == Approx(100));
  CHECK(AxisScale(0, 1, 0, 1).label(0.5) == "0.5");
}
