// The SVG writer and axis scales.
#include <catch2/catch.hpp>

#include "analysis/svg/axis_scale.hpp"
#include "analysis/svg/svg_document.hpp"
#include "analysis/svg/text_metrics.hpp"
#include "analysis/plot/group_labels.hpp"

#include <random>
#include <string>
#include <vector>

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

TEST_CASE("text widths follow DejaVu Sans; wrapped and shortened text fits its width") {
  // The font's advances: "i" is narrower than "m", bold wider than book.
  CHECK(text_width("i", 10) == Approx(2.778));
  CHECK(text_width("m", 10) == Approx(9.741));
  CHECK(text_width("0123", 12) == Approx(4 * 0.6362 * 12));
  CHECK(text_width("Title", 15, true) > text_width("Title", 15, false));
  CHECK(text_width("\xC3\x97", 10) == Approx(10.0));  // one character beyond ASCII: one em
  // Random sentences: every wrapped line and every shortened text fits.
  std::mt19937 rng(20261225);
  const std::vector<std::string> words = {"parallel_line", "vehicles=4", "partition=balanced", "sweep", "width",
                                          "38.39", "m", "region", "thesis_300x100", "(300 m x 100 m),", "trial"};
  for (int k = 0; k < 300; ++k) {
    std::string s;
    const int n = 1 + static_cast<int>(rng() % 12);
    for (int i = 0; i < n; ++i) s += (i ? " " : "") + words[rng() % words.size()];
    const double max_px = 40 + static_cast<double>(rng() % 400);
    const double font = 10 + static_cast<double>(rng() % 6);
    const std::size_t lines = 1 + rng() % 3;
    const std::vector<std::string> wrapped = wrap_text(s, max_px, font, k % 2 == 0, lines);
    CHECK(!wrapped.empty());
    CHECK(wrapped.size() <= lines);
    for (const std::string& line : wrapped) CHECK(text_width(line, font, k % 2 == 0) <= max_px + 1e-9);
    const std::string shortened = shorten_text(s, max_px, font);
    CHECK(text_width(shortened, font) <= max_px + 1e-9);
    if (text_width(s, font) <= max_px) CHECK(shortened == s);
    // Nothing is lost when it fits: the wrapped lines are the words again.
    std::string joined;
    for (const std::string& line : wrapped) joined += (joined.empty() ? "" : " ") + line;
    if (joined.find("\xE2\x80\xA6") == std::string::npos) CHECK(joined == s);
  }
}

TEST_CASE("group labels: the algorithm and what tells the groups apart, rounded, each value once") {
  Section s{"parcel", {"algorithm", "sweep_width_m", "altitude_m", "vehicles", "params"}, {}};
  s.groups = {{{"parallel_line", "38.39111111111111", "32", "2", "vehicles=2;partition=strips"}, {}},
              {{"creeping_line", "38.39111111111111", "32", "2", "vehicles=2;partition=balanced"}, {}},
              {{"parallel_line", "47.98199999999999", "40", "2", "vehicles=2;partition=strips"}, {}}};
  const std::vector<LabelledGroup> g = label_groups({s});
  REQUIRE(g.size() == 3);
  // The altitude follows the sweep width one for one, the fleet size never
  // varies: neither is shown; 38.39111111111111 at its column's precision.
  CHECK(g[0].label == "parallel_line, sweep_width_m=38.39, partition=strips");
  CHECK(g[1].label == "creeping_line, sweep_width_m=38.39, partition=balanced");
  CHECK(g[2].label == "parallel_line, sweep_width_m=47.98, partition=strips");
  // A value as written when rounding would not shorten it (0.05, not 0.0500).
  Section r{"rrt", {"algorithm", "params"}, {{{"rrt", "goal_bias=0.05;step=5"}, {}}, {{"rrt", "goal_bias=0.1;step=5"}, {}}}};
  const std::vector<LabelledGroup> rl = label_groups({r});
  CHECK(rl[0].label == "rrt, goal_bias=0.05");
  CHECK(rl[1].label == "rrt, goal_bias=0.1");
  CHECK(g[0].full.find("altitude_m=32") != std::string::npos);
  // Groups of two experiments are prefixed with theirs.
  Section t{"other", {"algorithm"}, {{{"spiral"}, {}}}};
  const std::vector<LabelledGroup> both = label_groups({s, t});
  CHECK(both.back().label == "other: spiral");
  CHECK(both.front().label.rfind("parcel: parallel_line", 0) == 0);
}
