#include "core/terrain/sensor_scale.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/terrain/terrain_following.hpp"

namespace sarbench {

double SensorScale::at(std::size_t segment, double frac) const {
  const std::size_t lo = first[segment], hi = first[segment + 1];
  const auto begin = t.begin() + static_cast<std::ptrdiff_t>(lo), end = t.begin() + static_cast<std::ptrdiff_t>(hi);
  const std::size_t j = static_cast<std::size_t>(std::upper_bound(begin, end, frac) - t.begin());
  if (j <= lo) return k[lo];
  if (j >= hi) return k[hi - 1];
  const double u = (frac - t[j - 1]) / (t[j] - t[j - 1]);
  return k[j - 1] + u * (k[j] - k[j - 1]);
}

SensorScale sensor_scale(std::span<const Vec3> path, const TerrainGrid& grid, double ground_ref_m,
                         double nominal_agl_m) {
  SensorScale s;
  auto scale_at = [&](Vec3 p) {
    const double g = grid.height(xy(p));
    if (std::isnan(g)) {
      std::ostringstream m;
      m << "the terrain model has no data under the flight at (" << p.x << ", " << p.y << ")";
      throw std::invalid_argument(m.str());
    }
    return std::max(0.0, (p.z + ground_ref_m - g) / nominal_agl_m);
  };
  if (path.empty()) return s;
  s.at_start = scale_at(path.front());
  std::vector<double> fractions;
  s.first.push_back(0);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec3 a = path[i - 1], b = path[i];
    terrain_sample_fractions(xy(a), xy(b), grid, fractions);
    s.t.push_back(0.0), s.k.push_back(i == 1 ? s.at_start : s.k.back());
    for (double f : fractions)
      if (f > s.t.back()) s.t.push_back(f), s.k.push_back(scale_at(a + f * (b - a)));
    s.t.push_back(1.0), s.k.push_back(scale_at(b));
    s.first.push_back(s.t.size());
  }
  return s;
}

ScaleStats scale_stats(std::span<const Vec3> path, const SensorScale& scale, const std::vector<bool>& on) {
  ScaleStats out;
  double length = 0.0, sum = 0.0;
  auto note = [&](double k) {
    if (!out.any || k < out.min) out.min = k;
    if (!out.any || k > out.max) out.max = k;
    out.any = true;
  };
  for (std::size_t i = 0; i < scale.segments(); ++i) {
    if (!on.empty() && !(i < on.size() && on[i])) continue;
    const double len = norm(xy(path[i + 1]) - xy(path[i]));
    for (std::size_t j = scale.first[i]; j < scale.first[i + 1]; ++j) {
      note(scale.k[j]);
      if (j > scale.first[i]) {
        const double piece = (scale.t[j] - scale.t[j - 1]) * len;
        length += piece, sum += piece * 0.5 * (scale.k[j - 1] + scale.k[j]);
      }
    }
  }
  if (!out.any && on.empty() && !path.empty()) note(scale.at_start);
  out.length_m = length;
  if (length > 0.0) out.mean = sum / length;
  else if (out.any) out.mean = 0.5 * (out.min + out.max);
  return out;
}

}  // namespace sarbench
