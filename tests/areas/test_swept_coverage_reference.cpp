// The exact coverage figures against a slow reference on paths of many
// short oblique legs (a plane's sampled turns, random walks, spirals),
// over rectangles and over non-convex areas with holes. The reference is
// the plain slab integration with nothing left out: every footprint
// corner, ring vertex and crossing of any two edges is an event, every
// footprint is intersected in every slab. coverage_figures drops events
// it proves cannot bend the covered lengths and sweeps bands apart; both
// must give the same areas.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/coverage/swept_coverage.hpp"
#include "core/random/rng.hpp"
#include "core/region/search_area.hpp"

using namespace sarbench;

namespace {

struct Reference {
  double once = 0.0, twice = 0.0;
};

// Areas covered at least once and twice by the paths' footprints inside
// the searchable rings (even-odd), by slabs between all event abscissae.
Reference reference_areas(const SearchArea& area, const std::vector<Waypoints>& paths, double sw) {
  std::vector<std::array<Vec2, 4>> feet;
  for (const Waypoints& w : paths) {
    bool moved = false;
    for (std::size_t i = 1; i < w.size(); ++i)
      if (!(xy(w[i - 1]) == xy(w[i]))) feet.push_back(leg_footprint(xy(w[i - 1]), xy(w[i]), sw / 2)), moved = true;
    if (!w.empty() && !moved) feet.push_back(leg_footprint(xy(w[0]), xy(w[0]), sw / 2));
  }
  std::vector<std::pair<Vec2, Vec2>> ring_edges, all_edges;
  for (const Region& r : area.searchable) {
    auto add_ring = [&](const Ring& ring) {
      for (std::size_t i = 0; i < ring.size(); ++i) ring_edges.push_back({ring[i], ring[(i + 1) % ring.size()]});
    };
    add_ring(r.outer());
    for (const Ring& h : r.holes()) add_ring(h);
  }
  all_edges = ring_edges;
  std::vector<double> xs;
  for (const auto& f : feet)
    for (int j = 0; j < 4; ++j) all_edges.push_back({f[j], f[(j + 1) % 4]}), xs.push_back(f[j].x);
  for (const auto& e : ring_edges) xs.push_back(e.first.x);
  for (std::size_t i = 0; i < all_edges.size(); ++i)
    for (std::size_t j = i + 1; j < all_edges.size(); ++j) {
      const auto [p, p2] = all_edges[i];
      const auto [q, q2] = all_edges[j];
      const Vec2 d = p2 - p, h = q2 - q, w = q - p;
      const double den = d.x * h.y - d.y * h.x;
      if (den == 0.0) continue;
      const double t = (w.x * h.y - w.y * h.x) / den, u = (w.x * d.y - w.y * d.x) / den;
      if (t > 0.0 && t < 1.0 && u > 0.0 && u < 1.0) xs.push_back(p.x + t * d.x);
    }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  Reference out;
  auto at = [](Vec2 a, Vec2 b, double x) { return a.y + (x - a.x) * (b.y - a.y) / (b.x - a.x); };
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const double x = 0.5 * (xs[i] + xs[i + 1]), dx = xs[i + 1] - xs[i];
    std::vector<double> cuts;
    for (const auto& [a, b] : ring_edges)
      if ((a.x < x) != (b.x < x)) cuts.push_back(at(a, b, x));
    std::sort(cuts.begin(), cuts.end());
    std::vector<std::pair<double, int>> ev;
    for (const auto& f : feet) {
      double lo = 1e300, hi = -1e300;
      for (int j = 0; j < 4; ++j)
        if ((f[j].x < x) != (f[(j + 1) % 4].x < x)) {
          const double y = at(f[j], f[(j + 1) % 4], x);
          lo = std::min(lo, y), hi = std::max(hi, y);
        }
      if (hi > lo) ev.push_back({lo, 1}), ev.push_back({hi, -1});
    }
    for (std::size_t k = 0; k < cuts.size(); ++k) ev.push_back({cuts[k], k % 2 == 0 ? 1000 : -1000});
    std::sort(ev.begin(), ev.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    int depth = 0, inside = 0;
    for (std::size_t k = 0; k < ev.size(); ++k) {
      if (k > 0 && inside > 0) {
        const double dy = ev[k].first - ev[k - 1].first;
        if (depth >= 1) out.once += dy * dx;
        if (depth >= 2) out.twice += dy * dx;
      }
      if (std::abs(ev[k].second) == 1000) inside += ev[k].second / 1000;
      else depth += ev[k].second;
    }
  }
  return out;
}

void check_against_reference(const SearchArea& area, const std::vector<Waypoints>& paths, double sw) {
  const CoverageFigures f = paths.size() == 1 ? coverage_figures(area, paths[0], sw) : coverage_figures(area, paths, sw);
  const Reference r = reference_areas(area, paths, sw);
  const double a = area.searchable_area_m2;
  INFO("legs " << [&] {
    std::size_t n = 0;
    for (const auto& w : paths) n += w.size();
    return n;
  }() << ", sweep " << sw << ", area " << a);
  CHECK(f.coverage_ratio == Approx(std::clamp(r.once / a, 0.0, 1.0)).epsilon(0).margin(1e-9));
  CHECK(f.overlap_ratio == Approx(std::clamp(r.twice / a, 0.0, 1.0)).epsilon(0).margin(1e-9));
}

// A circular arc from the heading `h` (radians) at `p`, turning left
// (`side` +1) or right (-1) by `turn`, sampled every `step` metres.
void arc(Waypoints& w, Vec2& p, double& h, double radius, double turn, int side, double step) {
  const Vec2 c = p + radius * Vec2{-std::sin(h) * side, std::cos(h) * side};
  const double a0 = std::atan2(p.y - c.y, p.x - c.x);
  const int n = std::max(2, static_cast<int>(std::ceil(radius * turn / step)));
  for (int k = 1; k <= n; ++k) {
    const double a = a0 + side * turn * k / n;
    w.push_back({c.x + radius * std::cos(a), c.y + radius * std::sin(a), 50});
  }
  p = xy(w.back());
  h += side * turn;
}

// A plane's parallel line: straight tracks along `heading`, joined at both
// ends by sampled turns that skip `skip` tracks (loops out past the ends).
Waypoints plane_line(Rng& rng, Vec2 origin, double heading, double length, double spacing, int tracks, double radius,
                     double step) {
  Waypoints w;
  Vec2 p = origin;
  double h = heading;
  w.push_back({p.x, p.y, 50});
  for (int t = 0; t < tracks; ++t) {
    p = p + length * Vec2{std::cos(h), std::sin(h)};
    w.push_back({p.x, p.y, 50});
    const int side = t % 2 == 0 ? 1 : -1;
    const double r = radius * rng.uniform(0.8, 1.2);
    arc(w, p, h, r, std::numbers::pi / 2, side, step);
    const Vec2 across{std::cos(h), std::sin(h)};
    const double gap = std::max(0.0, spacing * rng.uniform(1.0, 3.0) - 2.0 * r);
    p = p + gap * across;
    w.push_back({p.x, p.y, 50});
    arc(w, p, h, r, std::numbers::pi / 2, side, step);
  }
  return w;
}

Waypoints random_walk(Rng& rng, Vec2 start, int n, double step_lo, double step_hi, double wiggle) {
  Waypoints w{{start.x, start.y, 50}};
  double h = rng.uniform(0.0, 2.0 * std::numbers::pi);
  Vec2 p = start;
  for (int k = 0; k < n; ++k) {
    h += rng.uniform(-wiggle, wiggle);
    p = p + rng.uniform(step_lo, step_hi) * Vec2{std::cos(h), std::sin(h)};
    w.push_back({p.x, p.y, 50});
  }
  return w;
}

// A star-shaped outline (non-convex) with square holes.
SearchArea star_with_holes(Rng& rng, double radius, int spikes, int holes) {
  Ring outer;
  for (int i = 0; i < 2 * spikes; ++i) {
    const double a = 2.0 * std::numbers::pi * i / (2 * spikes);
    const double r = radius * (i % 2 == 0 ? 1.0 : rng.uniform(0.45, 0.8));
    outer.push_back({r * std::cos(a), r * std::sin(a)});
  }
  std::vector<Ring> hs;
  for (int k = 0; k < holes; ++k) {
    const double a = 2.0 * std::numbers::pi * (k + 0.5) / holes, d = 0.25 * radius, s = 0.06 * radius;
    const Vec2 c{d * std::cos(a), d * std::sin(a)};
    hs.push_back({{c.x - s, c.y - s}, {c.x + s, c.y - s}, {c.x + s, c.y + s}, {c.x - s, c.y + s}});
  }
  return SearchArea::plain(Region(outer, hs));
}

}  // namespace

TEST_CASE("swept coverage equals the slab reference on planes' sampled turns", "[coverage][property]") {
  Rng rng(3001);
  for (int trial = 0; trial < 12; ++trial) {
    const double sw = rng.uniform(8.0, 30.0), spacing = sw * rng.uniform(0.8, 1.0);
    const double radius = rng.uniform(0.5, 1.2) * spacing, step = rng.uniform(0.8, 3.0);
    const double heading = trial % 3 == 0 ? 0.0 : rng.uniform(0.0, std::numbers::pi);
    const double length = rng.uniform(100.0, 400.0);
    const int tracks = static_cast<int>(rng.uniform(3.0, 7.0));
    const Waypoints w = plane_line(rng, {0.0, 0.0}, heading, length, spacing, tracks, radius, step);
    // The tracks' own rectangle (the turns loop out past it), or a star
    // round them with holes.
    const double span = length + 4.0 * radius + tracks * 3.0 * spacing;
    const SearchArea area =
        trial % 2 == 0 ? SearchArea::plain(Region({{-span, -span}, {span, -span}, {span, span}, {-span, span}}))
                       : star_with_holes(rng, 0.8 * span, 7, 3);
    check_against_reference(area, {w}, sw);
  }
}

TEST_CASE("swept coverage equals the slab reference on random walks and spirals", "[coverage][property]") {
  Rng rng(3002);
  for (int trial = 0; trial < 10; ++trial) {
    const double sw = rng.uniform(2.0, 20.0);
    const SearchArea area = star_with_holes(rng, rng.uniform(60.0, 200.0), static_cast<int>(rng.uniform(4.0, 9.0)), 4);
    std::vector<Waypoints> paths;
    if (trial % 2 == 0) {
      paths.push_back(random_walk(rng, {0.0, 0.0}, 150, 0.5, 4.0, 0.6));
    } else {
      // An inward spiral of short chords, and a second path (a fleet)
      // walking over it.
      Waypoints s;
      double r = 0.6 * std::sqrt(area.searchable_area_m2 / std::numbers::pi);
      for (double a = 0.0; r > sw; a += 0.12, r -= 0.12 * sw / (2.0 * std::numbers::pi))
        s.push_back({r * std::cos(a), r * std::sin(a), 50});
      paths.push_back(std::move(s));
      paths.push_back(random_walk(rng, {10.0, -5.0}, 60, 1.0, 6.0, 1.0));
    }
    check_against_reference(area, paths, sw);
  }
}

TEST_CASE("swept coverage equals the slab reference with turn clusters along the tracks", "[coverage][property]") {
  // Bunches of short oblique legs at several places along one long track
  // direction (each bunch its own band), with the long legs between.
  Rng rng(3003);
  for (int trial = 0; trial < 4; ++trial) {
    const double sw = rng.uniform(5.0, 15.0);
    const double heading = trial == 0 ? std::numbers::pi / 2 : rng.uniform(0.0, std::numbers::pi);
    const Vec2 u{std::cos(heading), std::sin(heading)};
    Waypoints w;
    Vec2 p = -500.0 * u;
    w.push_back({p.x, p.y, 50});
    for (int bunch = 0; bunch < 4; ++bunch) {
      Waypoints walk = random_walk(rng, p, 80, 0.5, 2.0, 0.8);
      w.insert(w.end(), walk.begin() + 1, walk.end());
      p = xy(w.back()) + rng.uniform(150.0, 300.0) * u;
      w.push_back({p.x, p.y, 50});
    }
    const SearchArea area = star_with_holes(rng, 900.0, 5, 2);
    check_against_reference(area, {w}, sw);
  }
}

TEST_CASE("swept coverage equals the slab reference where turns lie over other turns and the tracks' ends",
          "[coverage][property]") {
  // Narrow spacing for the sweep and finely sampled turns: each turn's
  // chords lie inside the tracks' ends and the neighbouring turns, which
  // are no neighbours along the path (the deep test's grid finds them).
  Rng rng(3004);
  for (int trial = 0; trial < 3; ++trial) {
    const double sw = rng.uniform(20.0, 30.0), spacing = sw * rng.uniform(0.5, 0.8);
    const double radius = rng.uniform(0.6, 1.0) * spacing, step = rng.uniform(0.6, 1.2);
    const double heading = trial == 0 ? std::numbers::pi / 2 : rng.uniform(0.0, std::numbers::pi);
    const Waypoints w = plane_line(rng, {0.0, 0.0}, heading, rng.uniform(150.0, 300.0), spacing, 8, radius, step);
    const double span = 400.0 + 30.0 * spacing;
    const SearchArea area =
        trial == 2 ? star_with_holes(rng, 0.8 * span, 6, 3)
                   : SearchArea::plain(Region({{-span, -span}, {span, -span}, {span, span}, {-span, span}}));
    check_against_reference(area, {w}, sw);
  }
}
