#include "core/coverage/inside_transit.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace sarbench {

namespace {

constexpr double kNudge = 0.05;  // metres off a corner

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

Vec2 unit(Vec2 v) {
  const double n = norm(v);
  return n > 0.0 ? Vec2{v.x / n, v.y / n} : Vec2{0.0, 0.0};
}

// Whether segments a-b and p-q cross at a point inside both (touching or
// running along is not crossing).
bool properly_cross(Vec2 a, Vec2 b, Vec2 p, Vec2 q) {
  const double d1 = cross(b - a, p - a), d2 = cross(b - a, q - a);
  const double d3 = cross(q - p, a - p), d4 = cross(q - p, b - p);
  const double eps = 1e-9 * (norm(b - a) + norm(q - p) + 1.0);
  return ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps));
}

bool convex(const Ring& r) {
  const double s = signed_area(r) > 0.0 ? 1.0 : -1.0;
  for (std::size_t i = 0, n = r.size(); i < n; ++i)
    if (s * cross(r[(i + 1) % n] - r[i], r[(i + 2) % n] - r[(i + 1) % n]) < -1e-9) return false;
  return true;
}

// Within a centimetre of the ring's boundary.
bool near_boundary(const Ring& r, Vec2 p) {
  for (std::size_t i = 0, n = r.size(); i < n; ++i) {
    const Vec2 a = r[i], e = r[(i + 1) % n] - a;
    const double t = std::clamp(dot(p - a, e) / std::max(dot(e, e), 1e-300), 0.0, 1.0);
    if (norm(p - (a + t * e)) < 1e-2) return true;
  }
  return false;
}

// Inside the ring or on its boundary (within a centimetre).
bool in_or_on(const Ring& r, Vec2 p) { return ring_contains(r, p) || near_boundary(r, p); }

}  // namespace

InsideTransits::InsideTransits(const SearchArea& area) : zones_(area.keep_out) {
  for (std::size_t k = 0; k < area.part_count(); ++k) outers_.push_back(area.part(k).outer());
  trivial_ = zones_.empty() && std::all_of(outers_.begin(), outers_.end(), convex);
  if (trivial_) return;
  for (const Ring& r : outers_) {
    const double s = signed_area(r) > 0.0 ? 1.0 : -1.0;
    for (std::size_t i = 0, n = r.size(); i < n; ++i) {
      const Vec2 prev = r[(i + n - 1) % n], p = r[i], next = r[(i + 1) % n];
      const Vec2 e1 = unit(p - prev), e2 = unit(next - p);
      if (s * cross(e1, e2) >= 0.0) continue;  // convex corner: no shortest path bends there
      const Vec2 in = unit(s * Vec2{-e1.y, e1.x} + s * Vec2{-e2.y, e2.x});
      nodes_.push_back(p + kNudge * in);
    }
  }
  for (const Ring& z : zones_) {
    const double s = signed_area(z) > 0.0 ? 1.0 : -1.0;
    for (std::size_t i = 0, n = z.size(); i < n; ++i) {
      const Vec2 prev = z[(i + n - 1) % n], p = z[i], next = z[(i + 1) % n];
      const Vec2 e1 = unit(p - prev), e2 = unit(next - p);
      const Vec2 out = unit(s * Vec2{e1.y, -e1.x} + s * Vec2{e2.y, -e2.x});
      nodes_.push_back(p + kNudge * out);
    }
  }
  edges_.resize(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    for (std::size_t j = i + 1; j < nodes_.size(); ++j)
      if (clear(nodes_[i], nodes_[j])) {
        const double d = norm(nodes_[j] - nodes_[i]);
        edges_[i].push_back({j, d});
        edges_[j].push_back({i, d});
      }
}

bool InsideTransits::clear(Vec2 a, Vec2 b) const {
  if (trivial_) return true;
  // Into a zone: across one of its edges, or through its inside (sample
  // points; a corner passed exactly is a crossing of its two edges' lines).
  for (const Ring& z : zones_) {
    for (std::size_t i = 0, n = z.size(); i < n; ++i)
      if (properly_cross(a, b, z[i], z[(i + 1) % n])) return false;
    for (int k = 1; k < 8; ++k) {
      const Vec2 p = a + (k / 8.0) * (b - a);
      if (!ring_contains(z, p)) continue;
      // Within a centimetre of the boundary: a graze, unless the exact
      // test says it enters.
      if (!near_boundary(z, p) || segment_enters(z, a, b)) return false;
    }
  }
  // Inside one outer ring: no proper crossing of its edges and sample
  // points inside it.
  for (const Ring& r : outers_) {
    bool crosses = false;
    for (std::size_t i = 0, n = r.size(); i < n && !crosses; ++i) crosses = properly_cross(a, b, r[i], r[(i + 1) % n]);
    if (crosses) continue;
    bool inside = true;
    for (double t : {0.25, 0.5, 0.75})
      if (!in_or_on(r, a + t * (b - a))) inside = false;
    if (inside) return true;
  }
  return false;
}

std::vector<Vec2> InsideTransits::corners(Vec2 a, Vec2 b) const {
  if (clear(a, b)) return {};
  // Dijkstra from a (index n) to b (index n + 1) over the nodes.
  const std::size_t n = nodes_.size();
  const auto at = [&](std::size_t i) { return i < n ? nodes_[i] : (i == n ? a : b); };
  std::vector<double> dist(n + 2, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> from(n + 2, n + 2);
  std::vector<char> to_b(n, 0), from_a(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    from_a[i] = clear(a, nodes_[i]) ? 1 : 0;
    to_b[i] = clear(nodes_[i], b) ? 1 : 0;
  }
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[n] = 0.0;
  queue.push({0.0, n});
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[i] || i == n + 1) continue;
    const auto relax = [&](std::size_t j, double w) {
      if (d + w < dist[j]) dist[j] = d + w, from[j] = i, queue.push({dist[j], j});
    };
    if (i == n) {
      for (std::size_t j = 0; j < n; ++j)
        if (from_a[j]) relax(j, norm(nodes_[j] - a));
    } else {
      for (const auto& [j, w] : edges_[i]) relax(j, w);
      if (to_b[i]) relax(n + 1, norm(b - nodes_[i]));
    }
  }
  std::vector<Vec2> out;
  if (!std::isfinite(dist[n + 1])) return out;
  for (std::size_t i = from[n + 1]; i != n; i = from[i]) out.push_back(at(i));
  std::reverse(out.begin(), out.end());
  return out;
}

double InsideTransits::length(Vec2 a, Vec2 b) const {
  Vec2 p = a;
  double len = 0.0;
  for (const Vec2& c : corners(a, b)) len += norm(c - p), p = c;
  return len + norm(b - p);
}

}  // namespace sarbench
