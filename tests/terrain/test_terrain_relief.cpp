// Shaded relief and contour lines of an elevation model (what plot
// coverage draws under a map): the hillshade of tilted planes on grids
// turned at random against the closed form, contour points on their level,
// rings closed round a bump, and the PNG the hillshade travels in decoded
// back by zlib.
#include <catch2/catch.hpp>

#include <zlib.h>

#include <cmath>
#include <numbers>

#include "analysis/svg/png_image.hpp"
#include "core/random/rng.hpp"
#include "core/terrain/contour_lines.hpp"
#include "core/terrain/hillshade.hpp"

using namespace sarbench;

namespace {

constexpr double kPi = std::numbers::pi;

// A grid of n x m cells of `cell` metres, turned by `angle`, heights f(centre).
template <class F>
TerrainGrid turned_grid(std::size_t rows, std::size_t cols, double cell, double angle, Vec2 o, F f) {
  const double c = std::cos(angle), s = std::sin(angle);
  const Vec2 U{cell * c, cell * s}, V{-cell * s, cell * c};
  GridPlacement p;
  const double det = U.x * V.y - V.x * U.y;
  p.cx = V.y / det, p.cy = -V.x / det, p.rx = -U.y / det, p.ry = U.x / det;
  p.c0 = -(p.cx * o.x + p.cy * o.y);
  p.r0 = -(p.rx * o.x + p.ry * o.y);
  std::vector<double> h(rows * cols);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t k = 0; k < cols; ++k) h[r * cols + k] = f(o + static_cast<double>(k) * U + static_cast<double>(r) * V);
  return TerrainGrid(rows, cols, std::move(h), p);
}

// ESRI's / gdaldem's hillshade formula from slope and aspect (rows running
// south, aspect clockwise from north as those tools count it), written
// independently of the normal-vector form in hillshade.cpp.
double esri_hillshade(double a, double b, double azimuth_deg, double altitude_deg) {
  const double zenith = (90.0 - altitude_deg) * kPi / 180.0;
  double az_math = 360.0 - azimuth_deg + 90.0;
  if (az_math >= 360.0) az_math -= 360.0;
  const double az = az_math * kPi / 180.0;
  const double dzdx = a, dzdy_south = -b;
  const double slope = std::atan(std::hypot(dzdx, dzdy_south));
  double aspect = 0.0;
  if (dzdx != 0.0) {
    aspect = std::atan2(dzdy_south, -dzdx);
    if (aspect < 0) aspect += 2 * kPi;
  } else {
    aspect = dzdy_south > 0 ? kPi / 2 : dzdy_south < 0 ? 2 * kPi - kPi / 2 : 0.0;
  }
  return std::max(0.0, std::cos(zenith) * std::cos(slope) + std::sin(zenith) * std::sin(slope) * std::cos(az - aspect));
}

}  // namespace

TEST_CASE("hillshade of tilted planes on turned grids is the closed form, edges included", "[terrain][relief]") {
  Rng rng(29);
  for (int trial = 0; trial < 200; ++trial) {
    const double a = rng.uniform(-1.5, 1.5), b = rng.uniform(-1.5, 1.5), c0 = rng.uniform(0.0, 3000.0);
    const double angle = rng.uniform(0.0, 2 * kPi), cell = rng.uniform(0.5, 30.0);
    const std::size_t rows = 2 + rng.below(8), cols = 2 + rng.below(8);
    const TerrainGrid grid = turned_grid(rows, cols, cell, angle, {rng.uniform(-500.0, 500.0), rng.uniform(-500.0, 500.0)},
                                         [&](Vec2 p) { return c0 + a * p.x + b * p.y; });
    Sun sun;
    if (trial % 2) sun = {rng.uniform(0.0, 360.0), rng.uniform(5.0, 85.0)};
    const double want = esri_hillshade(a, b, sun.azimuth_deg, sun.altitude_deg);
    const std::vector<double> cells = hillshade_cells(grid, sun);
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t k = 0; k < cols; ++k) {
        const Vec2 g = cell_gradient(grid, r, k);
        REQUIRE(g.x == Approx(a).margin(1e-9 * (1 + c0 / cell)));
        REQUIRE(g.y == Approx(b).margin(1e-9 * (1 + c0 / cell)));
        REQUIRE(cells[r * cols + k] == Approx(want).margin(1e-9 * (1 + c0 / cell)));
      }
  }
  // Lit from the north-west: a slope facing it is brighter than one facing away; flat ground is sin(45 deg).
  CHECK(hillshade({0, 0}) == Approx(std::sqrt(0.5)));
  CHECK(hillshade({0.5, -0.5}) > hillshade({0, 0}));
  CHECK(hillshade({-0.5, 0.5}) < hillshade({0, 0}));
  CHECK(hillshade({-100, 100}) == 0.0);
}

TEST_CASE("a no-data cell has no hillshade, its neighbours take the cell itself for it", "[terrain][relief]") {
  std::vector<double> h(25);
  for (std::size_t i = 0; i < 25; ++i) h[i] = 100.0 + 2.0 * static_cast<double>(i % 5);
  h[12] = std::nan("");
  const TerrainGrid grid = TerrainGrid::north_up(5, 5, h, {0, 0}, 10.0);
  const std::vector<double> cells = hillshade_cells(grid);
  CHECK(std::isnan(cells[12]));
  for (std::size_t i = 0; i < 25; ++i)
    if (i != 12) CHECK(std::isfinite(cells[i]));
}

TEST_CASE("contour lines lie on their level, rings round a bump close", "[terrain][relief]") {
  Rng rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const double angle = rng.uniform(0.0, 2 * kPi), cell = rng.uniform(2.0, 20.0);
    // A bump near the middle on a gentle plane that stays under the lowest
    // level asked for at the edges: every line is a ring.
    const double hx = rng.uniform(-3.0, 3.0) * cell, hy = rng.uniform(-3.0, 3.0) * cell, peak = rng.uniform(50.0, 300.0);
    const double a = rng.uniform(-0.1, 0.1) * peak / (15.0 * cell);
    const std::size_t n = 30;
    // The first centre such that the turned grid's middle is the origin.
    const double m = 0.5 * static_cast<double>(n - 1) * cell;
    const Vec2 o{-m * (std::cos(angle) - std::sin(angle)), -m * (std::sin(angle) + std::cos(angle))};
    const TerrainGrid grid = turned_grid(n, n, cell, angle, o, [&](Vec2 p) {
      return 1000.0 + a * p.x + peak * std::exp(-((p.x - hx) * (p.x - hx) + (p.y - hy) * (p.y - hy)) / (40.0 * cell * cell));
    });
    const double level = 1000.0 + rng.uniform(0.2, 0.8) * peak;
    const auto lines = contour_lines(grid, level, whole_grid(grid));
    REQUIRE(!lines.empty());
    std::size_t closed = 0;
    for (const auto& line : lines) {
      REQUIRE(line.size() >= 2);
      // On a side between two centres the bilinear surface is linear: the
      // crossing is exactly at the level.
      for (const Vec2& p : line) REQUIRE(grid.height(p) == Approx(level).margin(1e-7));
      if (line.size() > 3 && norm(line.front() - line.back()) < 1e-9) ++closed;
    }
    // The bump's top (well inside the grid) is ringed by closed lines only.
    CHECK(closed == lines.size());
  }
  // A plane: one open line across the window per level.
  const TerrainGrid plane = TerrainGrid::north_up(10, 10, [] {
    std::vector<double> h(100);
    for (std::size_t i = 0; i < 100; ++i) h[i] = 5.0 * static_cast<double>(i % 10);
    return h;
  }(), {0, 0}, 10.0);
  const auto lines = contour_lines(plane, 22.5, whole_grid(plane));
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].size() == 10);
  for (const Vec2& p : lines[0]) CHECK(p.x == Approx(45.0));
}

TEST_CASE("contour intervals are round and give about the lines asked for", "[terrain][relief]") {
  CHECK(contour_interval(1553, 1761, 10) == 25.0);
  CHECK(contour_interval(1536, 2843, 10) == 200.0);
  CHECK(contour_interval(0, 9, 10) == 1.0);
  Rng rng(3);
  for (int i = 0; i < 500; ++i) {
    const double lo = rng.uniform(-500.0, 4000.0), range = std::exp(rng.uniform(-3.0, 8.0));
    const double step = contour_interval(lo, lo + range, 10);
    const double lines = range / step;
    CHECK(lines <= 10.0 + 1e-9);
    CHECK(lines > 10.0 / 2.5 - 1e-9);
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
    CHECK((std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 2.5) < 1e-9 ||
           std::abs(mantissa - 5) < 1e-9));
  }
}

TEST_CASE("the hillshade PNG decodes back to its pixels", "[terrain][relief]") {
  Rng rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t w = 1 + rng.below(40), h = 1 + rng.below(40);
    std::vector<std::uint8_t> px(2 * w * h);
    for (auto& v : px) v = static_cast<std::uint8_t>(rng.below(256));
    const std::string png = png_grey_alpha(px, w, h);
    REQUIRE(png.substr(1, 3) == "PNG");
    // The IDAT chunk: after the 8-byte signature and the 25-byte IHDR chunk.
    const std::size_t at = 8 + 25;
    const std::uint32_t len = (static_cast<std::uint8_t>(png[at]) << 24) | (static_cast<std::uint8_t>(png[at + 1]) << 16) |
                              (static_cast<std::uint8_t>(png[at + 2]) << 8) | static_cast<std::uint8_t>(png[at + 3]);
    REQUIRE(png.substr(at + 4, 4) == "IDAT");
    std::string raw((2 * w + 1) * h, '\0');
    uLongf raw_len = static_cast<uLongf>(raw.size());
    REQUIRE(uncompress(reinterpret_cast<Bytef*>(raw.data()), &raw_len, reinterpret_cast<const Bytef*>(png.data() + at + 8), len) == Z_OK);
    REQUIRE(raw_len == raw.size());
    // Undo the Paeth filter row by row.
    std::vector<std::uint8_t> back(2 * w * h);
    for (std::size_t y = 0; y < h; ++y) {
      REQUIRE(raw[y * (2 * w + 1)] == 4);
      for (std::size_t x = 0; x < 2 * w; ++x) {
        const int A = x >= 2 ? back[y * 2 * w + x - 2] : 0, B = y ? back[(y - 1) * 2 * w + x] : 0,
                  C = x >= 2 && y ? back[(y - 1) * 2 * w + x - 2] : 0;
        const int p = A + B - C, pa = std::abs(p - A), pb = std::abs(p - B), pc = std::abs(p - C);
        const int pred = pa <= pb && pa <= pc ? A : pb <= pc ? B : C;
        back[y * 2 * w + x] = static_cast<std::uint8_t>(static_cast<std::uint8_t>(raw[y * (2 * w + 1) + 1 + x]) + pred);
      }
    }
    REQUIRE(back == px);
  }
  CHECK(base64("Man") == "TWFu");
  CHECK(base64("Ma") == "TWE=");
  CHECK(base64("M") == "TQ==");
}
