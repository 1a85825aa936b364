#include "core/coverage/occluded_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/terrain/line_of_sight.hpp"

namespace sarbench {

namespace {

// The along-segment stretch [lo, hi] (in metres from a) during which the
// point at (u, x) (along, across) lies in the square footprint of half-side
// half x k(u), k piecewise linear at the scale's stations.
bool footprint_stretch(double u, double x, double len, const SensorScale& sc, std::size_t seg, double half, double& lo,
                       double& hi) {
  bool any = false;
  for (std::size_t j = sc.first[seg] + 1; j < sc.first[seg + 1]; ++j) {
    const double u0 = sc.t[j - 1] * len, u1 = sc.t[j] * len, plen = u1 - u0;
    const double r0 = half * sc.k[j - 1], r1 = half * sc.k[j];
    const double mr = plen > 0.0 ? (r1 - r0) / plen : 0.0;
    double a = 0.0, b = plen;
    auto keep = [&](double alpha, double beta) {  // alpha + beta v >= 0
      if (beta == 0.0) {
        if (alpha < 0.0) a = plen + 1.0;
        return;
      }
      const double v = -alpha / beta;
      if (beta > 0.0) a = std::max(a, v);
      else b = std::min(b, v);
    };
    const double w = u - u0;
    keep(r0 - std::fabs(x), mr);
    keep(r0 + w, mr - 1.0);
    keep(r0 - w, mr + 1.0);
    if (!(b >= a)) continue;
    lo = any ? std::min(lo, u0 + a) : u0 + a;
    hi = any ? std::max(hi, u0 + b) : u0 + b;
    any = true;
  }
  return any;
}

}  // namespace

CoverageFigures occluded_coverage_figures(const SearchArea& area, const std::vector<const Waypoints*>& paths,
                                          const std::vector<const SensorScale*>& scales,
                                          const std::vector<double>& ground_ref_m, double sweep_width,
                                          const TerrainGrid& grid) {
  CoverageFigures f;
  f.area_m2 = area.searchable_area_m2;
  if (!(sweep_width > 0.0) || !(f.area_m2 > 0.0)) return f;
  const double half = 0.5 * sweep_width, cell = grid.resolution_m(), step = 0.25 * cell;
  const Box2 box = area.bounds();
  const std::size_t cols = static_cast<std::size_t>(std::ceil(box.width() / cell));
  const std::size_t rows = static_cast<std::size_t>(std::ceil(box.height() / cell));
  auto centre = [&](std::size_t r, std::size_t c) {
    return Vec2{box.min.x + (static_cast<double>(c) + 0.5) * cell, box.min.y + (static_cast<double>(r) + 0.5) * cell};
  };
  // Per cell: -1 not searchable, else how many segments see it (up to 2).
  std::vector<std::int8_t> seen(rows * cols, -1);
  std::size_t counted = 0;
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) {
      const Vec2 p = centre(r, c);
      for (const Region& piece : area.searchable)
        if (piece.contains(p, 0.0)) {
          seen[r * cols + c] = 0, ++counted;
          break;
        }
    }
  if (counted == 0) return f;
  std::vector<std::uint32_t> stamp(rows * cols, 0);
  std::uint32_t group = 0;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const Waypoints& path = *paths[k];
    const SensorScale& sc = *scales[k];
    const double ref = ground_ref_m[k];
    // A path that never moves: one footprint at its first point.
    const bool still = std::all_of(path.begin(), path.end(), [&](const Vec3& q) { return xy(q) == xy(path.front()); });
    for (std::size_t i = 1; i < path.size() || (still && i == 1 && !path.empty()); ++i) {
      ++group;
      const Vec3 a = path[i - 1], b = still ? path[i - 1] : path[i];
      const double len = norm(xy(b) - xy(a));
      if (!still && !(len > 0.0)) continue;
      const Vec2 d = len > 0.0 ? (1.0 / len) * (xy(b) - xy(a)) : Vec2{1.0, 0.0}, n{-d.y, d.x};
      double kmax = still ? sc.at_start : 0.0;
      if (!still)
        for (std::size_t j = sc.first[i - 1]; j < sc.first[i]; ++j) kmax = std::max(kmax, sc.k[j]);
      const double reach = half * kmax * std::sqrt(2.0);
      const double x0 = std::min(a.x, b.x) - reach, x1 = std::max(a.x, b.x) + reach;
      const double y0 = std::min(a.y, b.y) - reach, y1 = std::max(a.y, b.y) + reach;
      const double c_lo = std::max(0.0, std::floor((x0 - box.min.x) / cell)), c_hi = std::min(static_cast<double>(cols) - 1.0, std::floor((x1 - box.min.x) / cell));
      const double r_lo = std::max(0.0, std::floor((y0 - box.min.y) / cell)), r_hi = std::min(static_cast<double>(rows) - 1.0, std::floor((y1 - box.min.y) / cell));
      for (double fr = r_lo; fr <= r_hi; fr += 1.0)
        for (double fc = c_lo; fc <= c_hi; fc += 1.0) {
          const std::size_t idx = static_cast<std::size_t>(fr) * cols + static_cast<std::size_t>(fc);
          if (seen[idx] < 0 || seen[idx] >= 2 || stamp[idx] == group) continue;
          const Vec2 p = centre(static_cast<std::size_t>(fr), static_cast<std::size_t>(fc));
          const double u = dot(p - xy(a), d), x = dot(p - xy(a), n);
          double lo = 0.0, hi = 0.0;
          if (still) {
            const double h = half * sc.at_start;
            if (!(std::fabs(u) <= h && std::fabs(x) <= h)) continue;
          } else {
            // In the sweep of the coverage model (the pieces' trapezoids, the
            // end squares), then seen from where the square holds it.
            const double h0 = half * sc.k[sc.first[i - 1]], h1 = half * sc.k[sc.first[i] - 1];
            const bool in = (u >= 0.0 && u <= len && std::fabs(x) <= half * sc.at(i - 1, u / len)) ||
                            (std::fabs(u) <= h0 && std::fabs(x) <= h0) || (std::fabs(u - len) <= h1 && std::fabs(x) <= h1);
            if (!in || !footprint_stretch(u, x, len, sc, i - 1, half, lo, hi)) continue;
          }
          const int samples = std::max(1, static_cast<int>(std::ceil((hi - lo) / step)));
          bool visible = false;
          for (int s = 0; s <= samples && !visible; ++s) {
            const double v = lo + (hi - lo) * s / samples;
            const double t = len > 0.0 ? v / len : 0.0;
            const Vec3 eye = a + t * (b - a);
            visible = line_of_sight({eye.x, eye.y, eye.z + ref}, p, grid);
          }
          if (!visible) continue;
          stamp[idx] = group;
          if (seen[idx] < 2) ++seen[idx];
        }
      if (still) break;
    }
  }
  std::size_t once = 0, twice = 0;
  for (std::int8_t s : seen) once += s >= 1 ? 1 : 0, twice += s >= 2 ? 1 : 0;
  f.coverage_ratio = static_cast<double>(once) / static_cast<double>(counted);
  f.overlap_ratio = static_cast<double>(twice) / static_cast<double>(counted);
  f.covered_area_m2 = f.coverage_ratio * f.area_m2;
  return f;
}

}  // namespace sarbench
