#include "core/coverage/sweep_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sarbench {

namespace {

double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Andrew's monotone chain, counter-clockwise, collinear points dropped.
std::vector<Vec2> convex_hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

struct Extents {
  double along = 0.0, across = 0.0;  // along d and along its left normal
};

Extents extents(const std::vector<Vec2>& hull, Vec2 d) {
  const Vec2 n{-d.y, d.x};
  double u0 = std::numeric_limits<double>::infinity(), u1 = -u0, v0 = u0, v1 = -u0;
  for (const Vec2& p : hull) {
    const double u = p.x * d.x + p.y * d.y, v = p.x * n.x + p.y * n.y;
    u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
  }
  return {u1 - u0, v1 - v0};
}

}  // namespace

namespace {

// The direction modulo 90 degrees, in [0, pi/2).
double quarter_angle(Vec2 e) {
  double a = std::fmod(std::atan2(e.y, e.x), std::numbers::pi / 2.0);
  if (a < 0.0) a += std::numbers::pi / 2.0;
  return a;
}

// Legs along d's long (or short) extent, tracks to their left; the axes
// exactly as TrackFrame's own (legs along y stack their tracks eastward).
TrackFrame frame_along(const std::vector<Vec2>& hull, double a, bool legs_along_long) {
  const Vec2 d = a == 0.0 ? Vec2{1.0, 0.0} : Vec2{std::cos(a), std::sin(a)};
  const Extents x = extents(hull, d);
  const bool d_is_long = x.along >= x.across;
  const Vec2 legs = d_is_long == legs_along_long ? d : Vec2{-d.y, d.x};
  if (a == 0.0) return legs.x == 1.0 ? TrackFrame{{1.0, 0.0}, {0.0, 1.0}} : TrackFrame{{0.0, 1.0}, {1.0, 0.0}};
  return {legs, {-legs.y, legs.x}};
}

}  // namespace

std::vector<TrackFrame> own_track_frames(const std::vector<Region>& parts, double sweep_width, bool legs_along_long) {
  std::vector<Vec2> points;
  for (const Region& r : parts) points.insert(points.end(), r.outer().begin(), r.outer().end());
  const std::vector<Vec2> hull = convex_hull(points);
  auto tracks = [&](double a) {
    const Extents x = extents(hull, {std::cos(a), std::sin(a)});
    return std::pair{track_positions(std::min(x.along, x.across), sweep_width).size(), std::min(x.along, x.across)};
  };
  // Fewest tracks, then the narrowest width; the axes keep a tie.
  double fewest = 0.0;
  auto best = tracks(0.0);
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const double a = quarter_angle(hull[(i + 1) % hull.size()] - hull[i]);
    const auto t = tracks(a);
    if (t.first < best.first || (t.first == best.first && fewest != 0.0 && t.second < best.second)) fewest = a, best = t;
  }
  // The dominant edge direction: edge lengths summed per direction.
  std::vector<std::pair<double, double>> directions;  // angle, length
  for (const Region& r : parts) {
    const Ring& ring = r.outer();
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 e = ring[(i + 1) % ring.size()] - ring[i];
      if (const double len = norm(e); len > 0.0) directions.emplace_back(quarter_angle(e), len);
    }
  }
  std::sort(directions.begin(), directions.end());
  double dominant = 0.0, most = -1.0;
  for (std::size_t i = 0; i < directions.size();) {
    std::size_t j = i;
    double sum = 0.0;
    while (j < directions.size() && directions[j].first - directions[i].first <= 1e-9) sum += directions[j++].second;
    if (sum > most) most = sum, dominant = directions[i].first;
    i = j;
  }
  std::vector<TrackFrame> out{frame_along(hull, 0.0, legs_along_long)};
  if (fewest != 0.0) out.push_back(frame_along(hull, fewest, legs_along_long));
  if (dominant != 0.0 && dominant != fewest) out.push_back(frame_along(hull, dominant, legs_along_long));
  return out;
}

}  // namespace sarbench
