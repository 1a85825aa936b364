#include "core/terrain/terrain_following.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sarbench {

namespace {

// Samples per leg: every quarter cell (the bilinear surface is a quadratic
// along a line within a cell; a quarter cell keeps its bulge between the
// samples below a centimetre on real models).
std::size_t sample_count(double length, const TerrainGrid& grid) {
  const double step = 0.25 * grid.resolution_m();
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(length / step)));
}

[[noreturn]] void no_data_at(Vec2 p) {
  std::ostringstream s;
  s << "the terrain model has no data under the flight at (" << p.x << ", " << p.y << ")";
  throw std::invalid_argument(s.str());
}

}  // namespace

void AglRange::add(const AglRange& o) {
  if (o.nodata && !nodata) nodata = true, nodata_at = o.nodata_at;
  if (!o.sampled) return;
  if (!sampled || o.min_m < min_m) min_m = o.min_m, lowest = o.lowest;
  if (!sampled || o.max_m > max_m) max_m = o.max_m;
  sampled = true;
}

std::vector<Vec3> follow_terrain(std::span<const Vec2> route, const TerrainGrid& grid, double ground_ref_m,
                                 double agl_m, double tolerance_m, std::vector<std::uint32_t>* leg_of_segment) {
  std::vector<Vec3> out;
  if (leg_of_segment) leg_of_segment->clear();
  if (route.empty()) return out;
  const double split = 0.98 * tolerance_m;
  auto lifted = [&](Vec2 p) {
    const double g = grid.height(p);
    if (std::isnan(g)) no_data_at(p);
    return Vec3{p.x, p.y, g - ground_ref_m + agl_m};
  };
  out.push_back(lifted(route.front()));
  std::vector<Vec3> samples;
  std::vector<std::pair<std::size_t, std::size_t>> stack;
  std::vector<std::size_t> kept;
  for (std::size_t leg = 0; leg + 1 < route.size(); ++leg) {
    const Vec2 a = route[leg], b = route[leg + 1];
    const double length = norm(b - a);
    const std::size_t n = length > 0.0 ? sample_count(length, grid) : 1;
    samples.assign(1, out.back());
    for (std::size_t k = 1; k < n; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(n);
      samples.push_back(lifted(a + t * (b - a)));
    }
    samples.push_back(lifted(b));
    // Douglas-Peucker on the vertical deviation from the chord, by sample index.
    kept.assign(1, 0);
    stack.assign(1, {0, n});
    std::vector<bool> keep(n + 1, false);
    keep[0] = keep[n] = true;
    while (!stack.empty()) {
      const auto [i, j] = stack.back();
      stack.pop_back();
      if (j <= i + 1) continue;
      const double zi = samples[i].z, zj = samples[j].z;
      double worst = 0.0;
      std::size_t at = i;
      for (std::size_t k = i + 1; k < j; ++k) {
        const double t = static_cast<double>(k - i) / static_cast<double>(j - i);
        const double dev = std::abs(samples[k].z - (zi + t * (zj - zi)));
        if (dev > worst) worst = dev, at = k;
      }
      if (worst > split) {
        keep[at] = true;
        stack.push_back({i, at});
        stack.push_back({at, j});
      }
    }
    for (std::size_t k = 1; k <= n; ++k) {
      if (!keep[k]) continue;
      // The route's own vertex exactly as given (samples carry rounding).
      out.push_back(k == n ? Vec3{b.x, b.y, samples[n].z} : samples[k]);
      if (leg_of_segment) leg_of_segment->push_back(static_cast<std::uint32_t>(leg));
    }
  }
  return out;
}

AglRange agl_along(std::span<const Vec3> path, const TerrainGrid& grid, double ground_ref_m) {
  AglRange r;
  auto sample = [&](Vec3 p) {
    const double g = grid.height(xy(p));
    if (std::isnan(g)) {
      if (!r.nodata) r.nodata = true, r.nodata_at = xy(p);
      return;
    }
    const double agl = p.z + ground_ref_m - g;
    if (!r.sampled || agl < r.min_m) r.min_m = agl, r.lowest = p;
    if (!r.sampled || agl > r.max_m) r.max_m = agl;
    r.sampled = true;
  };
  if (path.empty()) return r;
  sample(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec3 a = path[i - 1], b = path[i];
    const double length = norm(xy(b) - xy(a));
    const std::size_t n = length > 0.0 ? sample_count(length, grid) : 1;
    for (std::size_t k = 1; k < n; ++k) sample(a + (static_cast<double>(k) / static_cast<double>(n)) * (b - a));
    sample(b);
  }
  return r;
}

}  // namespace sarbench
