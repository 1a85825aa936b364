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

}  // namespace

// Between two lines through cell centres the ground is one quadratic
// along the leg.
void terrain_sample_fractions(Vec2 a, Vec2 b, const TerrainGrid& grid, std::vector<double>& out) {
  out.clear();
  const double length = norm(b - a);
  if (!(length > 0.0)) return;
  const std::size_t n = sample_count(length, grid);
  for (std::size_t k = 1; k < n; ++k) out.push_back(static_cast<double>(k) / static_cast<double>(n));
  const GridPlacement& g = grid.placement();
  const double ca = g.c0 + g.cx * a.x + g.cy * a.y, cb = g.c0 + g.cx * b.x + g.cy * b.y;
  const double ra = g.r0 + g.rx * a.x + g.ry * a.y, rb = g.r0 + g.rx * b.x + g.ry * b.y;
  auto crossings = [&](double u0, double u1) {
    if (u0 == u1) return;
    const double lo = std::min(u0, u1), hi = std::max(u0, u1);
    for (double line = std::floor(lo) + 1.0; line < hi; line += 1.0) {
      const double t = (line - u0) / (u1 - u0);
      if (t > 0.0 && t < 1.0) out.push_back(t);
    }
  };
  crossings(ca, cb);
  crossings(ra, rb);
  std::sort(out.begin(), out.end());
}

namespace {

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
  std::vector<double> fractions;
  std::vector<std::pair<std::size_t, std::size_t>> stack;
  for (std::size_t leg = 0; leg + 1 < route.size(); ++leg) {
    const Vec2 a = route[leg], b = route[leg + 1];
    terrain_sample_fractions(a, b, grid, fractions);
    samples.assign(1, out.back());
    for (double t : fractions) samples.push_back(lifted(a + t * (b - a)));
    samples.push_back(lifted(b));
    const std::size_t n = samples.size() - 1;
    // Douglas-Peucker on the vertical deviation from the chord, by sample index.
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
      // The chord by horizontal distance (the samples are not evenly spaced).
      const Vec2 pi = xy(samples[i]);
      const double span = norm(xy(samples[j]) - pi);
      for (std::size_t k = i + 1; k < j; ++k) {
        const double t = span > 0.0 ? norm(xy(samples[k]) - pi) / span : 0.0;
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
  std::vector<double> fractions;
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
    terrain_sample_fractions(xy(a), xy(b), grid, fractions);
    for (double t : fractions) sample(a + t * (b - a));
    sample(b);
  }
  return r;
}

}  // namespace sarbench
