#include "core/path/inside_transit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <stdexcept>

#include "core/path/transit.hpp"
#include "core/path/visibility_path.hpp"

namespace sarbench {

namespace {

double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Whether segments p-q and r-s cross at a point interior to both.
bool proper_cross(Vec2 p, Vec2 q, Vec2 r, Vec2 s) {
  const double d1 = cross(r, s, p), d2 = cross(r, s, q), d3 = cross(p, q, r), d4 = cross(p, q, s);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Inside the ring or on it (within tol).
bool in_ring(const Ring& ring, Vec2 p, double tol) {
  if (ring_contains(ring, p)) return true;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
    const Vec2 a = ring[i], b = ring[(i + 1) % n], ab = b - a;
    const double l2 = dot(ab, ab);
    const double t = l2 > 0.0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
    if (norm(p - (a + t * ab)) <= tol) return true;
  }
  return false;
}

// The segment a-b lies within the (grown) ring: its ends inside, no edge
// crossed, its midpoint inside (a segment along a concave corner).
bool within(const Ring& grown, Vec2 a, Vec2 b) {
  if (!ring_contains(grown, a) || !ring_contains(grown, b)) return false;
  for (std::size_t i = 0, n = grown.size(); i < n; ++i)
    if (proper_cross(a, b, grown[i], grown[(i + 1) % n])) return false;
  return ring_contains(grown, 0.5 * (a + b));
}

bool clear_of(const std::vector<Ring>& zones, Vec2 a, Vec2 b) {
  for (const Ring& z : zones)
    if (segment_enters(z, a, b)) return false;
  return true;
}

double scale_of(const std::vector<Ring>& rings, const std::vector<Ring>& zones) {
  double s = 1.0;
  for (const auto* set : {&rings, &zones})
    for (const Ring& r : *set)
      for (const Vec2& p : r) s = std::max({s, std::abs(p.x), std::abs(p.y)});
  return s;
}

}  // namespace

std::vector<Ring> outer_rings(const SearchArea& area) {
  std::vector<Ring> out;
  for (std::size_t k = 0; k < area.part_count(); ++k) out.push_back(area.part(k).outer());
  return out;
}

std::vector<Vec2> inside_detour(Vec2 a, Vec2 b, const std::vector<Ring>& rings, const std::vector<Ring>& keep_out) {
  const double eps = 1e-7 * scale_of(rings, keep_out);
  std::vector<Ring> zones;
  for (const Ring& z : keep_out) zones.push_back(inflate_ring(z, -eps));
  for (const Ring& ring : rings) {
    if (!in_ring(ring, a, 10 * eps) || !in_ring(ring, b, 10 * eps)) continue;
    const Ring grown = inflate_ring(ring, 20 * eps);
    const auto ok = [&](Vec2 p, Vec2 q) { return within(grown, p, q) && clear_of(zones, p, q); };
    if (ok(a, b)) return {};
    std::vector<Vec2> nodes = {a, b};
    for (const Vec2& p : inflate_ring(ring, -eps)) nodes.push_back(p);
    for (const Ring& z : keep_out)
      for (const Vec2& p : inflate_ring(z, eps))
        if (ring_contains(grown, p)) nodes.push_back(p);
    if (auto corners = visibility_path(nodes, ok)) return *corners;
  }
  throw std::invalid_argument("no way inside the area between the two points");
}

Waypoints route_inside(const Waypoints& path, const std::vector<Ring>& rings, const std::vector<Ring>& wider,
                       const std::vector<Ring>& keep_out) {
  if (path.size() < 2 || rings.empty()) return path;
  const double eps = 1e-7 * scale_of(rings, keep_out);
  std::vector<Ring> zones;
  for (const Ring& z : keep_out) zones.push_back(inflate_ring(z, -eps));
  const auto good = [&](Vec2 p) {
    bool in = false;
    for (const Ring& r : rings) in = in || in_ring(r, p, 10 * eps);
    if (!in) return false;
    for (const Ring& z : zones)
      if (ring_contains(z, p)) return false;
    return true;
  };
  // The way from p to q (both on the area's boundary or inside it).
  const auto way = [&](Vec2 p, Vec2 q) -> std::vector<Vec2> {
    try {
      return inside_detour(p, q, rings, keep_out);
    } catch (const std::invalid_argument&) {
    }
    if (!wider.empty()) try {
        return inside_detour(p, q, wider, keep_out);
      } catch (const std::invalid_argument&) {
      }
    return detour(p, q, keep_out);
  };
  const double snap = 1e3 * eps;
  Waypoints out;
  out.push_back(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = xy(path[i - 1]), b = xy(path[i]);
    const double z = path[i - 1].z;
    // Where the segment crosses a ring's or a zone's edge (the zone as
    // given: a point there is outside the zones every router shrinks).
    std::vector<double> ts = {0.0, 1.0};
    const Vec2 d = b - a;
    add_edge_crossings(a, b, rings, ts);
    add_edge_crossings(a, b, keep_out, ts);
    std::sort(ts.begin(), ts.end());
    // Stretches out of the area (or in a zone) between stretches inside:
    // flown as the way inside from the last point inside to the next.
    std::optional<Vec2> left;  // where the bad stretch began
    for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
      if (ts[k + 1] - ts[k] <= 1e-12) continue;
      // Crossings a hair from an end (a waypoint on a zone's edge) are the end.
      Vec2 s = a + ts[k] * d;
      if (norm(s - a) <= snap) s = a;
      if (norm(s - b) <= snap) s = b;
      const bool bad = !good(a + (0.5 * (ts[k] + ts[k + 1])) * d);
      if (bad && !left) left = s;
      if (!bad && left) {
        for (const Vec2& c : way(*left, s)) append_waypoint(out, {c.x, c.y, z});
        append_waypoint(out, {s.x, s.y, z});
        left.reset();
      }
    }
    if (left) {
      // The last stretch is outside. Its end on the boundary (a track's end
      // on a bay's edge): the way inside to it; the end itself outside (a
      // home leg's end, or a point the caller placed outside): around the
      // zones only.
      const std::vector<Vec2> corners = good(b) ? way(*left, b) : detour(*left, b, keep_out);
      for (const Vec2& c : corners) append_waypoint(out, {c.x, c.y, z});
    }
    append_waypoint(out, path[i]);
  }
  return out;
}

}  // namespace sarbench
