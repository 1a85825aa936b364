#include "core/path/transit.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/path/visibility_path.hpp"

namespace sarbench {

namespace {

bool clear(Vec2 a, Vec2 b, const std::vector<Ring>& zones) {
  for (const Ring& z : zones)
    if (segment_enters(z, a, b)) return false;
  return true;
}

double scale_of(const std::vector<Ring>& zones) {
  double scale = 1.0;
  for (const Ring& z : zones)
    for (const Vec2& p : z) scale = std::max({scale, std::abs(p.x), std::abs(p.y)});
  return scale;
}

// The zones a hair smaller: a point on a zone's boundary (where a clipped
// leg ends) is outside, whatever the rounding.
std::vector<Ring> shrunk(const std::vector<Ring>& zones) {
  std::vector<Ring> out;
  const double eps = 1e-7 * scale_of(zones);
  for (const Ring& z : zones) out.push_back(inflate_ring(z, -eps));
  return out;
}

std::string point_text(Vec2 p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f)", p.x, p.y);
  return buf;
}

}  // namespace

std::vector<std::pair<Vec2, Vec2>> outside_zones(const std::vector<Ring>& zones, Vec2 a, Vec2 b) {
  if (zones.empty()) return {{a, b}};
  const Vec2 d = b - a;
  std::vector<double> ts = {0.0, 1.0};
  add_edge_crossings(a, b, zones, ts);
  std::sort(ts.begin(), ts.end());
  std::vector<std::pair<Vec2, Vec2>> out;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    if (ts[i + 1] - ts[i] <= 1e-12) continue;
    const Vec2 mid = a + ((ts[i] + ts[i + 1]) / 2.0) * d;
    bool inside = false;
    for (const Ring& z : zones) inside = inside || ring_contains(z, mid);
    if (inside) continue;
    const Vec2 s = a + ts[i] * d, e = a + ts[i + 1] * d;
    if (!out.empty() && norm(out.back().second - s) <= 1e-9) out.back().second = e;
    else out.emplace_back(s, e);
  }
  return out;
}

std::vector<Vec2> detour(Vec2 a, Vec2 b, const std::vector<Ring>& zones) {
  if (zones.empty()) return {};
  const std::vector<Ring> keep_out = shrunk(zones);
  if (clear(a, b, keep_out)) return {};
  // Nodes: a, b, then every corner of the slightly grown zones.
  std::vector<Vec2> nodes = {a, b};
  const double scale = scale_of(zones);
  for (const Ring& z : zones)
    for (const Vec2& p : inflate_ring(z, 1e-7 * scale)) nodes.push_back(p);
  const auto corners = visibility_path(nodes, [&](Vec2 p, Vec2 q) { return clear(p, q, keep_out); });
  if (!corners) {
    // Name the end that is shut in (inside a zone, or closed off by them).
    auto inside = [&](Vec2 p) {
      return std::any_of(keep_out.begin(), keep_out.end(), [&](const Ring& z) { return ring_contains(z, p); });
    };
    const char* why = inside(a) ? ": the first lies inside a no-fly zone"
                      : inside(b) ? ": the second lies inside a no-fly zone"
                                  : ": the zones close off one from the other";
    throw std::invalid_argument("no transit around the no-fly zones from " + point_text(a) + " to " + point_text(b) +
                                why);
  }
  return *corners;
}

Waypoints route_around(const Waypoints& path, const std::vector<Ring>& keep_out) {
  if (keep_out.empty() || path.size() < 2) return path;
  Waypoints out;
  out.reserve(path.size());
  out.push_back(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    std::vector<Vec2> corners;
    try {
      corners = detour(xy(path[i - 1]), xy(path[i]), keep_out);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("from waypoint " + std::to_string(i - 1) + " to waypoint " + std::to_string(i) + ": " +
                                  e.what());
    }
    for (const Vec2& c : corners) append_waypoint(out, {c.x, c.y, path[i - 1].z});
    append_waypoint(out, path[i]);
  }
  return out;
}

HomeLegs home_legs(Vec2 home, const Waypoints& path, const std::vector<Ring>& keep_out) {
  return home_legs(home, path, home, keep_out);
}

HomeLegs home_legs(Vec2 takeoff, const Waypoints& path, Vec2 landing, const std::vector<Ring>& keep_out) {
  HomeLegs legs;
  if (keep_out.empty() || path.empty()) return legs;
  try {
    legs.outbound = detour(takeoff, xy(path.front()), keep_out);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("the takeoff transit to waypoint 0: ") + e.what());
  }
  try {
    legs.inbound = detour(xy(path.back()), landing, keep_out);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("the return from waypoint " + std::to_string(path.size() - 1) + ": " + e.what());
  }
  return legs;
}

}  // namespace sarbench
