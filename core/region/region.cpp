#include "core/region/region.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sarbench {

double signed_area(const Ring& ring) {
  double a = 0.0;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
    const Vec2 p = ring[i], q = ring[(i + 1) % n];
    a += p.x * q.y - q.x * p.y;
  }
  return a / 2.0;
}

namespace {

void orient(Ring& ring, bool counter_clockwise) {
  if ((signed_area(ring) > 0.0) != counter_clockwise) std::reverse(ring.begin(), ring.end());
}

void check_ring(const Ring& ring, const char* what) {
  if (ring.size() < 3) throw std::invalid_argument(std::string(what) + " needs at least three vertices");
  if (!(std::abs(signed_area(ring)) > 0.0)) throw std::invalid_argument(std::string(what) + " has zero area");
}

// Even-odd crossing test; boundary points count via `tol` in contains().
bool inside_ring(const Ring& ring, Vec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len2 = dot(d, d);
  const double t = len2 > 0.0 ? std::clamp(dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * d));
}

double ring_distance(const Ring& ring, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ring.size(); ++i)
    best = std::min(best, segment_distance(p, ring[i], ring[(i + 1) % ring.size()]));
  return best;
}

}  // namespace

Region::Region(Ring outer, std::vector<Ring> holes) : outer_(std::move(outer)), holes_(std::move(holes)) {
  check_ring(outer_, "the outer ring");
  orient(outer_, true);
  for (Ring& h : holes_) {
    check_ring(h, "a hole");
    orient(h, false);
  }
}

Region Region::rectangle(const Rectangle& r) {
  if (!(r.length_m > 0.0) || !(r.breadth_m > 0.0)) throw std::invalid_argument("region sides must be positive");
  Region region({{0.0, 0.0}, {r.length_m, 0.0}, {r.length_m, r.breadth_m}, {0.0, r.breadth_m}});
  region.rectangle_ = r;
  return region;
}

double Region::area() const {
  double a = signed_area(outer_);
  for (const Ring& h : holes_) a += signed_area(h);  // holes are clockwise: negative
  return a;
}

Vec2 Region::centroid() const {
  if (rectangle_) return rectangle_->centre();
  double cx = 0.0, cy = 0.0, a = 0.0;
  auto add = [&](const Ring& ring) {
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
      const Vec2 p = ring[i], q = ring[(i + 1) % n];
      const double w = p.x * q.y - q.x * p.y;
      a += w;
      cx += (p.x + q.x) * w;
      cy += (p.y + q.y) * w;
    }
  };
  add(outer_);
  for (const Ring& h : holes_) add(h);
  return {cx / (3.0 * a), cy / (3.0 * a)};
}

Box2 Region::bounds() const {
  Box2 b{outer_.front(), outer_.front()};
  for (const Vec2& p : outer_) {
    b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y)};
    b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y)};
  }
  return b;
}

bool Region::contains(Vec2 p, double tol) const {
  if (rectangle_) return rectangle_->contains(p, tol);
  // Inside, or within tol of the boundary: the cheap test first (the
  // distance costs a square root per edge).
  bool inside = inside_ring(outer_, p);
  for (std::size_t k = 0; inside && k < holes_.size(); ++k) inside = !inside_ring(holes_[k], p);
  return inside || boundary_distance(p) <= tol;
}

double Region::boundary_distance(Vec2 p) const {
  double d = ring_distance(outer_, p);
  for (const Ring& h : holes_) d = std::min(d, ring_distance(h, p));
  return d;
}

namespace {

double orient2d(Vec2 a, Vec2 b, Vec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

// Closed segments a-b and c-d share a point.
bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = orient2d(c, d, a), d2 = orient2d(c, d, b), d3 = orient2d(a, b, c), d4 = orient2d(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) || (d3 == 0 && on_segment(a, b, c)) ||
         (d4 == 0 && on_segment(a, b, d));
}

}  // namespace

bool ring_contains(const Ring& ring, Vec2 p) { return inside_ring(ring, p); }

void add_edge_crossings(Vec2 a, Vec2 b, const std::vector<Ring>& rings, std::vector<double>& ts) {
  const Vec2 d = b - a;
  for (const Ring& ring : rings)
    for (std::size_t k = 0, n = ring.size(); k < n; ++k) {
      const Vec2 p = ring[k], e = ring[(k + 1) % n] - p;
      const double den = d.x * e.y - d.y * e.x;
      if (den == 0.0) continue;
      const Vec2 w = p - a;
      const double t = (w.x * e.y - w.y * e.x) / den, s = (w.x * d.y - w.y * d.x) / den;
      if (t > 0.0 && t < 1.0 && s >= 0.0 && s <= 1.0) ts.push_back(t);
    }
}

std::string ring_problem(const Ring& ring) {
  Ring r;
  for (const Vec2& p : ring)
    if (r.empty() || !(r.back() == p)) r.push_back(p);
  while (r.size() > 1 && r.front() == r.back()) r.pop_back();
  if (r.size() < 3) return "needs at least three distinct vertices";
  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a vertex
      if (segments_meet(r[i], r[(i + 1) % n], r[j], r[(j + 1) % n]))
        return "is self-intersecting (edges " + std::to_string(i) + " and " + std::to_string(j) + " meet)";
    }
  if (!(std::abs(signed_area(r)) > 0.0)) return "has zero area";
  return "";
}

bool rings_touch(const Ring& a, const Ring& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (segments_meet(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
  return false;
}

std::string polygon_problem(const Ring& outer, const std::vector<Ring>& holes) {
  if (const std::string p = ring_problem(outer); !p.empty()) return "the outer ring " + p;
  for (std::size_t h = 0; h < holes.size(); ++h) {
    const std::string which = "hole " + std::to_string(h);
    if (const std::string p = ring_problem(holes[h]); !p.empty()) return which + " " + p;
    if (rings_touch(outer, holes[h]) || !inside_ring(outer, holes[h].front())) return which + " is not inside the outer ring";
    for (std::size_t k = 0; k < h; ++k)
      if (rings_touch(holes[k], holes[h]) || inside_ring(holes[k], holes[h].front()) || inside_ring(holes[h], holes[k].front()))
        return which + " overlaps hole " + std::to_string(k);
  }
  return "";
}

}  // namespace sarbench
