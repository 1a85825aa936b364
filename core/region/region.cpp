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
  const bool on_boundary = boundary_distance(p) <= tol;
  if (on_boundary) return true;
  if (!inside_ring(outer_, p)) return false;
  for (const Ring& h : holes_)
    if (inside_ring(h, p)) return false;
  return true;
}

double Region::boundary_distance(Vec2 p) const {
  double d = ring_distance(outer_, p);
  for (const Ring& h : holes_) d = std::min(d, ring_distance(h, p));
  return d;
}

}  // namespace sarbench
