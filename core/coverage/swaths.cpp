#include "core/coverage/swaths.hpp"

#include <algorithm>
#include <cmath>

namespace sarbench {

std::vector<double> track_positions(double extent, double sweep_width) {
  std::vector<double> tracks;
  const double first = sweep_width / 2.0;
  const double last = extent - sweep_width / 2.0;
  if (last <= first + 1e-9) {
    tracks.push_back(extent / 2.0);
    return tracks;
  }
  // Relative tolerance so that 100 / 10 gives exactly ten tracks despite rounding.
  const double eps = 1e-9 * std::max(1.0, extent);
  for (double p = first; p < last - eps; p += sweep_width) tracks.push_back(p);
  tracks.push_back(last);
  return tracks;
}

namespace {

// Along-coordinates where the line across == v crosses the ring's edges.
// Half-open edge spans count a vertex once.
void crossings(const Ring& ring, const TrackFrame& f, double v, std::vector<double>& out) {
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
    const Vec2 a = ring[i], b = ring[(i + 1) % n];
    const double av = dot(a, f.across), bv = dot(b, f.across);
    if (av == bv || v < std::min(av, bv) || v >= std::max(av, bv)) continue;
    const double au = dot(a, f.along), bu = dot(b, f.along);
    out.push_back(au + (v - av) * (bu - au) / (bv - av));
  }
}

}  // namespace

std::vector<std::vector<Swath>> region_swaths(const Region& region, double sw, const TrackFrame& f) {
  double lo = dot(region.outer().front(), f.across), hi = lo;
  for (const Vec2& p : region.outer()) {
    lo = std::min(lo, dot(p, f.across));
    hi = std::max(hi, dot(p, f.across));
  }
  std::vector<std::vector<Swath>> tracks;
  std::vector<double> u;
  for (double t : track_positions(hi - lo, sw)) {
    const double v = lo + t;
    u.clear();
    crossings(region.outer(), f, v, u);
    for (const Ring& h : region.holes()) crossings(h, f, v, u);
    std::sort(u.begin(), u.end());
    std::vector<Swath> track;
    for (std::size_t k = 0; k + 1 < u.size(); k += 2) {
      const double a = u[k], b = u[k + 1];
      const double leg_start = a + sw / 2.0;
      const double leg_end = b - sw / 2.0 > leg_start ? b - sw / 2.0 : (a + b) / 2.0;
      const double first = leg_end > leg_start ? leg_start : leg_end;
      track.push_back({f.point(first, v), f.point(leg_end, v)});
    }
    if (!track.empty()) tracks.push_back(std::move(track));
  }
  return tracks;
}

}  // namespace sarbench
