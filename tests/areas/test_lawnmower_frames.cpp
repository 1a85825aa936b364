// The lawnmowers' own frame over a polygon (core/coverage/sweep_frame.hpp):
// a rectangle read as a polygon, turned and moved at random, flies the
// legs of its length_m / breadth_m form (the same waypoint count and
// length, the first leg as long).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/coverage/pattern_registry.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/random/rng.hpp"

using namespace sarbench;

namespace {

Ring turned(const Ring& ring, double angle, Vec2 at) {
  const double c = std::cos(angle), s = std::sin(angle);
  Ring out;
  for (const Vec2& p : ring) out.push_back({at.x + c * p.x - s * p.y, at.y + s * p.x + c * p.y});
  return out;
}

Waypoints mow(const char* name, const SearchArea& area, double sw) {
  return generate_pattern(name, CoverageRequest{area, sw, 30, std::nullopt, std::nullopt});
}

}  // namespace

TEST_CASE("a turned rectangle given as a polygon flies the rectangle's lawnmowers", "[areas][lawnmower]") {
  Rng rng(2412);
  for (int n = 0; n < 200; ++n) {
    const double length = rng.uniform(50.0, 2000.0), breadth = rng.uniform(50.0, 2000.0);
    const double sw = std::min(length, breadth) * std::exp(rng.uniform(std::log(0.01), std::log(1.0)));
    const double angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const Vec2 at{rng.uniform(-5000.0, 5000.0), rng.uniform(-5000.0, 5000.0)};
    const SearchArea rect = SearchArea::plain(Region::rectangle(Rectangle{length, breadth}));
    const Ring unit = {{0, 0}, {length, 0}, {length, breadth}, {0, breadth}};
    const SearchArea poly = SearchArea::plain(Region(turned(unit, angle, at)));
    INFO("case " << n << ": " << length << " x " << breadth << " m, sweep " << sw << " m, turned " << angle << " rad");
    for (const char* name : {"parallel_line", "creeping_line"}) {
      INFO(name);
      const Waypoints a = mow(name, rect, sw), b = mow(name, poly, sw);
      CHECK(b.size() == a.size());
      CHECK(std::abs(path_length(b) - path_length(a)) <= 1e-6 * path_length(a));
      // The first leg runs along the side the name says.
      if (a.size() >= 2) CHECK(norm(xy(b[1]) - xy(b[0])) == Approx(norm(xy(a[1]) - xy(a[0]))).epsilon(1e-9));
    }
  }
}
