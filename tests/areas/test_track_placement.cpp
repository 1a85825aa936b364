// The lawnmowers' track placement (core/coverage/band_swaths.hpp): both
// placements see the whole area, the least-flight one keeps the bands
// touching and costs no more than the lattice, and ties go to the lattice.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/coverage/band_swaths.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/random/rng.hpp"
#include "support/coverage_checks.hpp"
#include "support/nonstar_areas.hpp"

using namespace sarbench;
using namespace sarbench::test;

namespace {

// What a placement flies, as the placement itself scores it: each swath
// and a turn of a sweep width onto it.
double flown(const std::vector<std::vector<Swath>>& tracks, double sw) {
  double c = 0.0;
  for (const auto& t : tracks)
    for (const Swath& s : t) c += norm(s.end - s.start) + sw;
  return c;
}

// The share of grid points (an eighth of a sweep apart, off the grid's
// lines by a random shift) of the parts that no swath's footprint holds.
double unseen_share(const std::vector<Region>& parts, const std::vector<std::vector<Swath>>& tracks, double sw,
                    Rng& rng) {
  std::vector<std::array<Vec2, 4>> quads;
  for (const auto& t : tracks)
    for (const Swath& s : t) quads.push_back(leg_footprint(s.start, s.end, sw / 2.0));
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Region& p : parts)
    for (const Vec2& q : p.outer()) x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  const double c = sw / 8.0, dx = rng.uniform(0.0, c), dy = rng.uniform(0.0, c);
  long inside = 0, unseen = 0;
  for (double y = y0 + dy; y < y1; y += c)
    for (double x = x0 + dx; x < x1; x += c) {
      const Vec2 p{x, y};
      if (!parts_contain(parts, p, 0.0)) continue;
      ++inside;
      if (std::none_of(quads.begin(), quads.end(), [&](const auto& q) { return detail_checks::in_quad(q, p, 1e-7 * sw); }))
        ++unseen;
    }
  return inside ? static_cast<double>(unseen) / static_cast<double>(inside) : 0.0;
}

// The tracks' positions across, in order.
std::vector<double> across(const std::vector<std::vector<Swath>>& tracks, const TrackFrame& f) {
  std::vector<double> v;
  for (const auto& t : tracks) v.push_back(dot(t.front().start, f.across));
  return v;
}

}  // namespace

TEST_CASE("both track placements see random non-star areas whole; least flight costs no more", "[areas][property][placement]") {
  Rng rng(20261225);
  int cheaper = 0;
  for (int n = 0; n < 120; ++n) {
    const NonStarArea a = nonstar_area(rng, n);
    const double sw = nonstar_sweep(rng, a);
    const TrackFrame f = TrackFrame::at_angle(rng.below(3) == 0 ? 0.0 : rng.uniform(0.0, 180.0));
    INFO("case " << n << " (" << a.describe() << "), sweep " << sw);
    const auto lattice = band_swaths(a.area.searchable, sw, f, TrackPlacement::lattice);
    const auto placed = band_swaths(a.area.searchable, sw, f, TrackPlacement::least_flight);
    CHECK(unseen_share(a.area.searchable, lattice, sw, rng) == 0.0);
    CHECK(unseen_share(a.area.searchable, placed, sw, rng) == 0.0);
    CHECK(flown(placed, sw) <= flown(lattice, sw) + 1e-6 * sw);
    if (flown(placed, sw) < flown(lattice, sw) - 1e-6 * sw) ++cheaper;
    // The bands touch: no track more than a sweep from the one before.
    const std::vector<double> v = across(placed, f);
    for (std::size_t k = 1; k < v.size(); ++k) CHECK(v[k] - v[k - 1] <= sw * (1.0 + 1e-9));
  }
  // The search is worth having: it finds cheaper tracks on many of them.
  CHECK(cheaper >= 20);
}

TEST_CASE("least-flight placement keeps the lattice on rectangles at any angle", "[areas][property][placement]") {
  Rng rng(7);
  for (int n = 0; n < 50; ++n) {
    const double w = rng.uniform(50.0, 900.0), h = rng.uniform(50.0, 900.0), sw = rng.uniform(3.0, 80.0);
    const double t = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const Vec2 c{rng.uniform(-500.0, 500.0), rng.uniform(-500.0, 500.0)};
    auto at = [&](double x, double y) {
      return Vec2{c.x + x * std::cos(t) - y * std::sin(t), c.y + x * std::sin(t) + y * std::cos(t)};
    };
    const std::vector<Region> parts{Region(Ring{at(0, 0), at(w, 0), at(w, h), at(0, h)})};
    const TrackFrame f = TrackFrame::at_angle(t * 180.0 / std::numbers::pi + (rng.below(2) ? 90.0 : 0.0));
    INFO("rectangle " << w << " x " << h << ", sweep " << sw);
    const auto lattice = band_swaths(parts, sw, f, TrackPlacement::lattice);
    const auto placed = band_swaths(parts, sw, f, TrackPlacement::least_flight);
    REQUIRE(placed.size() == lattice.size());
    const std::vector<double> a = across(lattice, f), b = across(placed, f);
    for (std::size_t k = 0; k < a.size(); ++k) CHECK(std::abs(a[k] - b[k]) <= 1e-6 * sw);
  }
}
