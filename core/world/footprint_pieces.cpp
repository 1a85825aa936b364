#include "core/world/footprint_pieces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace sarbench {

namespace {

// > 0 when p, q, r turn counter-clockwise.
double orient(Vec2 p, Vec2 q, Vec2 r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); }

// Inside or on the boundary of the counter-clockwise triangle abc.
bool in_triangle(Vec2 a, Vec2 b, Vec2 c, Vec2 p) {
  return orient(a, b, p) >= 0.0 && orient(b, c, p) >= 0.0 && orient(c, a, p) >= 0.0;
}

// Consecutive duplicates and straight-through vertices dropped, wound
// counter-clockwise (ccw) or clockwise.
Ring clean(const Ring& ring, bool ccw) {
  Ring r;
  for (const Vec2& p : ring)
    if (r.empty() || !(r.back() == p)) r.push_back(p);
  while (r.size() > 1 && r.front() == r.back()) r.pop_back();
  for (bool changed = true; changed && r.size() > 3;) {
    changed = false;
    for (std::size_t i = 0; i < r.size() && r.size() > 3; ++i) {
      const Vec2 a = r[(i + r.size() - 1) % r.size()], b = r[i], c = r[(i + 1) % r.size()];
      if (orient(a, b, c) == 0.0 && dot(b - a, c - b) > 0.0) {
        r.erase(r.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      }
    }
  }
  if ((signed_area(r) > 0.0) != ccw) std::reverse(r.begin(), r.end());
  return r;
}

// The polygon as one counter-clockwise ring of vertex indices, holes
// joined to it by bridges (each bridge's two ends appear twice).
struct JoinedRing {
  std::vector<Vec2> points;
  std::vector<int> ring;  // indices into points
};

// Whether b lies in the wedge of the ring's interior at position k.
bool locally_inside(const JoinedRing& j, std::size_t k, Vec2 b) {
  const std::size_t n = j.ring.size();
  const Vec2 prev = j.points[j.ring[(k + n - 1) % n]], a = j.points[j.ring[k]], next = j.points[j.ring[(k + 1) % n]];
  if (orient(prev, a, next) >= 0.0) return orient(prev, a, b) >= 0.0 && orient(a, next, b) >= 0.0;
  return orient(prev, a, b) >= 0.0 || orient(a, next, b) >= 0.0;
}

// Eberly's bridge: from the hole's rightmost vertex m, a ray towards +x
// hits the ring's nearest edge; the bridge goes to the visible ring vertex
// there (the edge's right end, or a reflex vertex in the triangle between
// m, the hit and that end, whichever is nearest in angle to the ray).
std::size_t bridge_position(const JoinedRing& j, Vec2 m) {
  const std::size_t n = j.ring.size();
  double hit_x = std::numeric_limits<double>::infinity();
  std::size_t best = n;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 p = j.points[j.ring[k]], q = j.points[j.ring[(k + 1) % n]];
    // Upward edges: those with the interior on m's side.
    if (!(p.y <= m.y && m.y <= q.y && p.y != q.y)) continue;
    const double x = p.x + (m.y - p.y) * (q.x - p.x) / (q.y - p.y);
    if (x >= m.x && x < hit_x) {
      hit_x = x;
      best = p.x > q.x ? k : (k + 1) % n;
    }
  }
  if (best == n) throw std::invalid_argument("footprint: a hole lies outside the outer ring");
  const Vec2 end = j.points[j.ring[best]];
  const Vec2 hit{hit_x, m.y};
  // The triangle m, hit, end, counter-clockwise.
  const bool above = end.y > m.y;
  const Vec2 t0 = m, t1 = above ? hit : end, t2 = above ? end : hit;
  double best_tan = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 p = j.points[j.ring[k]];
    if (!(p.x > m.x) || !in_triangle(t0, t1, t2, p) || !locally_inside(j, k, m)) continue;
    if (p == end && k != best && !locally_inside(j, best, m)) {
      best = k;
      continue;
    }
    const double tan = std::abs(p.y - m.y) / (p.x - m.x);
    if (tan < best_tan || (tan == best_tan && p.x < j.points[j.ring[best]].x)) {
      best_tan = tan;
      best = k;
    }
  }
  return best;
}

JoinedRing join_holes(const std::vector<Ring>& rings) {
  JoinedRing j;
  const Ring outer = clean(rings.front(), true);
  for (const Vec2& p : outer) {
    j.ring.push_back(static_cast<int>(j.points.size()));
    j.points.push_back(p);
  }
  std::vector<Ring> holes;
  for (std::size_t h = 1; h < rings.size(); ++h) holes.push_back(clean(rings[h], false));
  auto rightmost = [](const Ring& r) {
    return static_cast<std::size_t>(std::max_element(r.begin(), r.end(), [](Vec2 a, Vec2 b) {
                                      return a.x < b.x || (a.x == b.x && a.y < b.y);
                                    }) - r.begin());
  };
  // Rightmost holes first, so that no later bridge crosses an earlier hole.
  std::sort(holes.begin(), holes.end(), [&](const Ring& a, const Ring& b) { return a[rightmost(a)].x > b[rightmost(b)].x; });
  for (const Ring& hole : holes) {
    const std::size_t mi = rightmost(hole);
    const std::size_t at = bridge_position(j, hole[mi]);
    std::vector<int> spliced(j.ring.begin(), j.ring.begin() + static_cast<std::ptrdiff_t>(at) + 1);
    for (std::size_t k = 0; k <= hole.size(); ++k) {
      spliced.push_back(static_cast<int>(j.points.size()));
      j.points.push_back(hole[(mi + k) % hole.size()]);
    }
    spliced.push_back(static_cast<int>(j.points.size()));
    j.points.push_back(j.points[j.ring[at]]);
    spliced.insert(spliced.end(), j.ring.begin() + static_cast<std::ptrdiff_t>(at) + 1, j.ring.end());
    j.ring = std::move(spliced);
  }
  return j;
}

using Triangle = std::array<int, 3>;

// Ear clipping of the joined ring: an ear is a convex corner whose triangle
// holds no other vertex (vertices at the triangle's own corners, the
// bridges' twins, do not count).
std::vector<Triangle> clip_ears(const JoinedRing& j) {
  std::vector<int> ring = j.ring;
  std::vector<Triangle> out;
  const auto& pts = j.points;
  std::size_t k = 0, since_last_ear = 0;
  while (ring.size() > 3) {
    const std::size_t n = ring.size();
    const int ia = ring[(k + n - 1) % n], ib = ring[k], ic = ring[(k + 1) % n];
    const Vec2 a = pts[ia], b = pts[ib], c = pts[ic];
    const double turn = orient(a, b, c);
    bool ear = turn > 0.0;
    for (std::size_t q = 0; ear && q < n; ++q) {
      const Vec2 p = pts[ring[q]];
      if (p == a || p == b || p == c) continue;
      if (in_triangle(a, b, c, p)) ear = false;
    }
    // A straight or doubled-back corner of zero area (left where bridges
    // meet) is dropped without a triangle once no proper ear is left.
    const bool flat = turn == 0.0 && since_last_ear >= n;
    if (ear || flat) {
      if (ear) out.push_back({ia, ib, ic});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      since_last_ear = 0;
      k = (k + ring.size() - 1) % ring.size();  // the previous corner changed: look at it again
      continue;
    }
    k = (k + 1) % n;
    if (++since_last_ear > 2 * n) throw std::invalid_argument("footprint: cannot be triangulated (degenerate polygon)");
  }
  if (orient(pts[ring[0]], pts[ring[1]], pts[ring[2]]) > 0.0) out.push_back({ring[0], ring[1], ring[2]});
  return out;
}

Ring to_ring(const std::vector<Vec2>& pts, const std::vector<int>& idx) {
  Ring r;
  for (int i : idx) r.push_back(pts[static_cast<std::size_t>(i)]);
  return r;
}

// Convex up to rounding: no corner turns clockwise by more than a
// relative 1e-12 (collinear corners allowed).
bool convex(const std::vector<Vec2>& pts, const std::vector<int>& idx) {
  const std::size_t n = idx.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = pts[idx[(i + n - 1) % n]], b = pts[idx[i]], c = pts[idx[(i + 1) % n]];
    if (orient(a, b, c) < -1e-12 * norm(b - a) * norm(c - b)) return false;
  }
  return true;
}

}  // namespace

std::vector<Ring> triangulate_footprint(const std::vector<Ring>& rings) {
  if (rings.empty()) throw std::invalid_argument("footprint: no rings");
  if (const std::string p = polygon_problem(rings.front(), {rings.begin() + 1, rings.end()}); !p.empty())
    throw std::invalid_argument("footprint: " + p);
  const JoinedRing j = join_holes(rings);
  std::vector<Ring> out;
  for (const Triangle& t : clip_ears(j)) out.push_back(to_ring(j.points, {t[0], t[1], t[2]}));
  return out;
}

std::vector<Ring> convex_pieces(const std::vector<Ring>& rings) {
  if (rings.empty()) throw std::invalid_argument("footprint: no rings");
  if (const std::string p = polygon_problem(rings.front(), {rings.begin() + 1, rings.end()}); !p.empty())
    throw std::invalid_argument("footprint: " + p);
  const JoinedRing j = join_holes(rings);
  std::vector<std::vector<int>> pieces;
  for (const Triangle& t : clip_ears(j)) pieces.push_back({t[0], t[1], t[2]});
  // Hertel-Mehlhorn: drop a diagonal between two pieces while their union
  // stays convex. Pieces meet along an edge u -> v in one and v -> u in the
  // other (indices, so the two sides of a bridge never merge).
  for (bool merged = true; merged;) {
    merged = false;
    std::map<std::pair<int, int>, std::size_t> edge_owner;
    for (std::size_t p = 0; p < pieces.size(); ++p)
      for (std::size_t i = 0; i < pieces[p].size(); ++i)
        edge_owner[{pieces[p][i], pieces[p][(i + 1) % pieces[p].size()]}] = p;
    for (std::size_t p = 0; p < pieces.size() && !merged; ++p) {
      const std::vector<int>& a = pieces[p];
      for (std::size_t i = 0; i < a.size() && !merged; ++i) {
        const int u = a[i], v = a[(i + 1) % a.size()];
        const auto it = edge_owner.find({v, u});
        if (it == edge_owner.end() || it->second == p) continue;
        const std::vector<int>& b = pieces[it->second];
        // a from v round to u, then b's vertices strictly between u and v.
        std::vector<int> joined;
        for (std::size_t k = 0; k < a.size(); ++k) joined.push_back(a[(i + 1 + k) % a.size()]);
        const std::size_t bu = static_cast<std::size_t>(std::find(b.begin(), b.end(), u) - b.begin());
        for (std::size_t k = 1; k + 1 < b.size(); ++k) joined.push_back(b[(bu + k) % b.size()]);
        if (!convex(j.points, joined)) continue;
        const std::size_t q = it->second;
        pieces[p] = std::move(joined);
        pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(q));
        merged = true;
      }
    }
  }
  std::vector<Ring> out;
  for (const std::vector<int>& piece : pieces) {
    Ring r = to_ring(j.points, piece);
    // Collinear corners left by the merges carry nothing: drop them.
    Ring strict;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Vec2 a = r[(i + r.size() - 1) % r.size()], b = r[i], c = r[(i + 1) % r.size()];
      if (orient(a, b, c) > 1e-12 * norm(b - a) * norm(c - b)) strict.push_back(b);
    }
    if (strict.size() >= 3) out.push_back(std::move(strict));
  }
  return out;
}

}  // namespace sarbench
