#include "core/coverage/swept_coverage.hpp"

#include <algorithm>
#include <span>
#include <array>
#include <tuple>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <functional>
#include <vector>

namespace sarbench {

namespace {

struct Rect {
  double x0, y0, x1, y1;
};

// Up to this many rectangles the banded pass beats the segment tree, and
// beyond them while bands x rectangles stays below kBandedWork.
constexpr std::size_t kBandedMax = 96;
constexpr std::size_t kBandedWork = 96 * 192;

// Areas covered at least once and at least twice by axis-aligned
// rectangles: a sweep along x over the rectangles' edges with a segment
// tree over the (compressed) y coordinates that keeps, per node, how many
// rectangles cover it whole and the length covered once and twice below
// it. O(n log n) whatever the pattern's shape.
class CoverTree {
 public:
  explicit CoverTree(std::vector<double> ys) : ys_(std::move(ys)), n_(ys_.size() - 1), node_(4 * n_ + 4) {}
  void add(double y0, double y1, int delta) {
    const auto lo = static_cast<std::size_t>(std::lower_bound(ys_.begin(), ys_.end(), y0) - ys_.begin());
    const auto hi = static_cast<std::size_t>(std::lower_bound(ys_.begin(), ys_.end(), y1) - ys_.begin());
    if (lo < hi) update(1, 0, n_, lo, hi, delta);
  }
  double once() const { return node_[1].len1; }
  double twice() const { return node_[1].len2; }

 private:
  struct Node {
    int count = 0;
    double len1 = 0.0, len2 = 0.0;
  };
  void update(std::size_t v, std::size_t l, std::size_t r, std::size_t lo, std::size_t hi, int delta) {
    if (hi <= l || r <= lo) return;
    if (lo <= l && r <= hi) {
      node_[v].count += delta;
    } else {
      const std::size_t m = (l + r) / 2;
      update(2 * v, l, m, lo, hi, delta);
      update(2 * v + 1, m, r, lo, hi, delta);
    }
    pull(v, l, r);
  }
  void pull(std::size_t v, std::size_t l, std::size_t r) {
    Node& x = node_[v];
    const double full = ys_[r] - ys_[l];
    const bool leaf = r - l == 1;
    const double below1 = leaf ? 0.0 : node_[2 * v].len1 + node_[2 * v + 1].len1;
    const double below2 = leaf ? 0.0 : node_[2 * v].len2 + node_[2 * v + 1].len2;
    if (x.count >= 2) x.len1 = x.len2 = full;
    else if (x.count == 1) x.len1 = full, x.len2 = below1;
    else x.len1 = below1, x.len2 = below2;
  }
  std::vector<double> ys_;
  std::size_t n_;
  std::vector<Node> node_;
};

// By start, then x0: each band's newcomers arrive already in x0 order.
// A parallel line's rectangles come in that order already (it climbs track
// by track): checked first, which costs one pass.
void sort_by_start(std::vector<Rect>& rects) {
  const auto by_start = [](const Rect& a, const Rect& b) { return a.y0 < b.y0 || (a.y0 == b.y0 && a.x0 < b.x0); };
  if (!std::is_sorted(rects.begin(), rects.end(), by_start)) std::sort(rects.begin(), rects.end(), by_start);
}

// The lengths of one band covered at least once and at least twice, from
// its rectangles' x intervals fed in x0 order (equal x0 in any order).
// A point is covered twice when a later-starting interval begins before
// the furthest end seen so far, so both lengths come from the same pass.
struct BandLengths {
  double end1 = -1e300, run1_start = 0.0, len1 = 0.0;  // the union, merged in x0 order
  double end2 = -1e300, run2_start = 0.0, len2 = 0.0;  // the twice-covered part, the same way
  void add(double s, double e) {
    const double te = std::min(e, end1);  // covered by this one and an earlier one
    if (te > s) {
      if (s > end2) {
        if (end2 > run2_start) len2 += end2 - run2_start;
        run2_start = s, end2 = te;
      } else if (te > end2) {
        end2 = te;
      }
    }
    if (s > end1) {
      if (end1 > run1_start) len1 += end1 - run1_start;
      run1_start = s, end1 = e;
    } else if (e > end1) {
      end1 = e;
    }
  }
  void finish() {
    if (end1 > run1_start) len1 += end1 - run1_start;
    if (end2 > run2_start) len2 += end2 - run2_start;
  }
};

// The same two areas for a few rectangles (a pattern over a rectangle has
// tens): bands between consecutive distinct y edges, each crossed by the
// rectangles active in it (started below, not yet ended), kept in x0 order
// by insertion so that a band is one linear merge. A lawnmower has two or
// three rectangles active per band, so this is far cheaper than building
// the segment tree.
// `rects` sorted by sort_by_start, `ys` their distinct edges in order.
std::pair<double, double> banded_areas(const std::vector<Rect>& rects, const double* ys, std::size_t m) {
  const std::size_t n = rects.size();
  const Rect* on_stack[2 * kBandedMax];
  std::vector<const Rect*> on_heap(n > kBandedMax ? 2 * n : 0);
  const Rect** active = n > kBandedMax ? on_heap.data() : on_stack;
  const Rect** staged = active + n;
  std::size_t n_active = 0, next = 0;
  double once = 0.0, twice = 0.0;
  for (std::size_t j = 0; j + 1 < m; ++j) {
    const double lo = ys[j], hi = ys[j + 1];
    // Every edge is a band edge: an active rectangle spans the whole band.
    // Drop the ended ones and merge in the newcomers, both lists in x0 order.
    const std::size_t first_new = next;
    while (next < n && rects[next].y0 <= lo) ++next;
    std::size_t merged = 0, a = 0, b = first_new;
    while (a < n_active || b < next) {
      if (a < n_active && active[a]->y1 <= lo) {
        ++a;
      } else if (b < next && (a == n_active || rects[b].x0 < active[a]->x0)) {
        staged[merged++] = &rects[b++];
      } else {
        staged[merged++] = active[a++];
      }
    }
    std::swap(active, staged);
    n_active = merged;
    BandLengths band;
    for (std::size_t k = 0; k < n_active; ++k) band.add(active[k]->x0, active[k]->x1);
    band.finish();
    once += band.len1 * (hi - lo);
    twice += band.len2 * (hi - lo);
  }
  return {once, twice};
}

// Few distinct edges (a creeping line's tall tracks and short steps have
// four): bands are few, so each band simply scans every rectangle in x0
// order, and the x0 order is often the path's own (a creeping line advances
// along x). No sort by start, no sorted edge lists: the edges are collected
// as distinct values. The same BandLengths in the same order as
// banded_areas, so the same sums to the bit.
constexpr std::size_t kFewEdges = 16;

// The distinct edges in order (their count), or 0 when there are more than
// kFewEdges.
std::size_t few_edges(const std::vector<Rect>& rects, double (&ys)[kFewEdges]) {
  std::size_t m = 0;
  auto note = [&](double y) {
    for (std::size_t i = 0; i < m; ++i)
      if (ys[i] == y) return true;
    if (m == kFewEdges || std::isnan(y)) return false;
    ys[m++] = y;
    return true;
  };
  for (const Rect& r : rects)
    if (!note(r.y0) || !note(r.y1)) return 0;
  std::sort(ys, ys + m);
  return m;
}

std::pair<double, double> few_band_areas(std::vector<Rect>& rects, const double* ys, std::size_t m) {
  const auto by_x0 = [](const Rect& a, const Rect& b) { return a.x0 < b.x0; };
  if (!std::is_sorted(rects.begin(), rects.end(), by_x0)) std::sort(rects.begin(), rects.end(), by_x0);
  double once = 0.0, twice = 0.0;
  for (std::size_t j = 0; j + 1 < m; ++j) {
    const double lo = ys[j], hi = ys[j + 1];
    BandLengths band;
    for (const Rect& r : rects)
      if (r.y0 <= lo && r.y1 > lo) band.add(r.x0, r.x1);  // spans the band (every edge is a band edge)
    band.finish();
    once += band.len1 * (hi - lo);
    twice += band.len2 * (hi - lo);
  }
  return {once, twice};
}

std::pair<double, double> union_and_overlap_area(std::vector<Rect>& rects) {
  if (rects.empty()) return {0.0, 0.0};
  const std::size_t n = rects.size();
  if (n <= kBandedMax) {
    double few[kFewEdges];
    if (const std::size_t m = few_edges(rects, few)) return m < 2 ? std::pair{0.0, 0.0} : few_band_areas(rects, few, m);
    // Sorted by start, the starts are the lower edges in order: only the
    // upper ones need sorting, then the two lists merge (half the sorting).
    sort_by_start(rects);
    double lower[kBandedMax], upper[kBandedMax], ys[2 * kBandedMax];
    for (std::size_t i = 0; i < n; ++i) lower[i] = rects[i].y0, upper[i] = rects[i].y1;
    if (!std::is_sorted(upper, upper + n)) std::sort(upper, upper + n);
    const std::size_t m = static_cast<std::size_t>(std::unique(ys, std::merge(lower, lower + n, upper, upper + n, ys)) - ys);
    if (m < 2) return {0.0, 0.0};
    return banded_areas(rects, ys, m);
  }
  // More than kBandedMax: the edges on the heap.
  std::vector<double> edges(2 * n);
  double* ys = edges.data();
  std::size_t m = 0;
  for (const Rect& r : rects) ys[m++] = r.y0, ys[m++] = r.y1;
  std::sort(ys, ys + m);
  m = static_cast<std::size_t>(std::unique(ys, ys + m) - ys);
  if (m < 2) return {0.0, 0.0};
  // Bands cost at most bands x rectangles: few rectangles, or few distinct
  // edges (a creeping line's tall tracks all span the same three bands,
  // however many there are), and they beat the segment tree.
  if (m * n <= kBandedWork) {
    sort_by_start(rects);
    return banded_areas(rects, ys, m);
  }
  struct Event {
    double x;
    int delta;
    double y0, y1;
  };
  std::vector<Event> events;
  events.reserve(rects.size() * 2);
  for (const Rect& r : rects) {
    events.push_back({r.x0, +1, r.y0, r.y1});
    events.push_back({r.x1, -1, r.y0, r.y1});
  }
  std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.x < b.x; });
  CoverTree tree(std::vector<double>(ys, ys + m));
  double once = 0.0, twice = 0.0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (i > 0) {
      const double dx = events[i].x - events[i - 1].x;
      once += tree.once() * dx;
      twice += tree.twice() * dx;
    }
    tree.add(events[i].y0, events[i].y1, events[i].delta);
  }
  return {once, twice};
}

// A slab holds a dozen events or so: insertion beats introsort there.
template <class It, class Less>
void insertion_sort(It first, It last, Less less) {
  if (first == last) return;
  for (It i = first + 1; i != last; ++i) {
    auto v = std::move(*i);
    It j = i;
    for (; j != first && less(v, *(j - 1)); --j) *j = std::move(*(j - 1));
    *j = std::move(v);
  }
}

// The footprints of the paths' legs (one square for a path that does not
// move), in path order, computed where they are visited rather than
// stored: a long path's would be fresh memory on every call.
struct PathFeet {
  std::span<const Waypoints* const> paths;
  double half;
  template <class Visit>
  void each(Visit&& visit) const {
    for (const Waypoints* one : paths) {
      const Waypoints& path = *one;
      if (path.empty()) continue;
      bool moved = false;
      for (std::size_t i = 1; i < path.size(); ++i)
        if (!(xy(path[i - 1]) == xy(path[i]))) visit(leg_footprint(xy(path[i - 1]), xy(path[i]), half)), moved = true;
      if (!moved) visit(leg_footprint(xy(path[0]), xy(path[0]), half));
    }
  }
};

// Sorts a range that is mostly in order already (the events of a sweep
// pattern, pushed track by track): insertion while it stays cheap, the
// general sort once the moves exceed a few per element.
template <class It, class Less>
void sort_mostly_sorted(It first, It last, Less less) {
  const auto n = last - first;
  std::ptrdiff_t moves = 0;
  for (It i = first + (n > 0 ? 1 : 0); i < last; ++i) {
    auto v = std::move(*i);
    It j = i;
    for (; j != first && less(v, *(j - 1)); --j, ++moves) *j = std::move(*(j - 1));
    *j = std::move(v);
    if (moves > 8 * n) {
      std::sort(first, last, less);
      return;
    }
  }
}

// The pieces of slab_areas' sweep (described there).
struct Span {
  double x0, x1;
  std::size_t index;  // footprints: their leg (path order); ring edges: into `edges`
  bool box = false;
  double y0 = 0.0, y1 = 0.0;
  std::uint32_t quad = 0;  // oblique footprints: into `quads`
};
struct Inner {
  Vec2 c, u;  // centre, unit vector along the first side
  double hu, hv;
};
// A footprint's bottom is convex, its top concave: each the larger
// (smaller) of its two sides' lines over the footprint's extent, so no
// branch picks the side (which side is due flips unpredictably from end to
// end of a slab). A top is kept negated (sign -1), its lines too, so that
// both are a max.
struct End {
  double x1;      // the footprint's right end: gone past it
  double lx, ly;  // the chain's first corner
  double mx, my;  // its middle corner
  double s1, s2;  // the slopes of its two sides
  double sign;    // +1: a bottom; -1: a top, ly, my, s1 and s2 negated
  double at(double x) const { return sign * std::max(ly + (x - lx) * s1, my + (x - mx) * s2); }
};
struct FootEvent {
  double y;
  std::uint32_t ref;  // an oblique footprint's end: into ends; a box: kBoxRef + its index in feet
  int delta;          // +1: a footprint's bottom, -1: its top
};
struct Item {
  double x0, x1, y0, y1;
  std::uint32_t index;  // into feet, or ring_spans
  bool ring, box;
};
// slab_areas' vectors, kept per thread: a long path's footprints would be
// fresh pages on every call.
struct SlabScratch {
  std::vector<Span> foot_spans, band_feet;
  std::vector<std::array<Vec2, 4>> quads;
  std::vector<Inner> inner;
  std::vector<double> xs;
  std::vector<End> ends;
  std::vector<FootEvent> events;
  std::vector<Item> items;
  std::vector<std::uint32_t> cell_start, cell_feet;  // NearGrid's
};

// The footprints near a point, for the deep test's second look: a grid
// over a band's oblique footprints, each cell listing the footprints (path
// order) whose bounding box meets it. A footprint that would fill more
// than kCellsPerFoot cells is left out: the test then asks fewer
// footprints and keeps more events, never drops a true one.
struct NearGrid {
  static constexpr std::size_t kMaxSide = 256, kCellsPerFoot = 36;
  double x0 = 0.0, y0 = 0.0, inv_w = 0.0, inv_h = 0.0;
  std::size_t nx = 0, ny = 0;  // 0: no grid
  std::vector<std::uint32_t>* start = nullptr;
  std::vector<std::uint32_t>* feet = nullptr;
  // The cell holding a coordinate, clamped to the grid (NaN: the first).
  static std::size_t cell(double g, std::size_t n) {
    return g > 0.0 ? static_cast<std::size_t>(std::min(g, static_cast<double>(n) - 1.0)) : 0;
  }
  std::size_t cell_x(double x) const { return cell((x - x0) * inv_w, nx); }
  std::size_t cell_y(double y) const { return cell((y - y0) * inv_h, ny); }
};

// Areas covered at least once and at least twice by convex footprints,
// inside the rings (even-odd). Between consecutive event abscissae each
// footprint and ring meets a vertical line in intervals whose ends move
// linearly, so the covered length is linear in x there and the midpoint
// rule integrates it exactly. The events are the abscissae of the vertices
// of the covered regions: footprint corners, crossings of two edges, the
// rings' vertices. Only intervals are compared: nothing depends on the
// topology that makes polygon unions fragile with nearly coincident edges
// (neighbouring tracks share their long sides).
//
// The sweep runs across the path's longest leg (the frame is rotated so
// that leg is vertical): a sweep pattern's tracks then each span a narrow
// range of x, and a slab meets only the few footprints and boundary edges
// active there (kept in lists as the sweep advances), not all of them.
//
// Paths with many short oblique legs (a plane's Dubins turns, a spiral
// round a circle) make most of the work: each short chord's footprint
// overlaps dozens of its neighbours and crosses them all. Two things keep
// that local:
// - A corner or crossing strictly inside two other footprints has the
//   twice-covered region on every side: it bends neither length and is no
//   event. The legs next to its own along the path are asked (a turn's
//   chords overlap their neighbours almost whole), then, if not found
//   there, the footprints near it on a grid (a track's end under a turn,
//   another turn looping over it). One not found inside two stays an
//   event, so the test only ever drops true non-events.
// - The oblique footprints cluster along y (a parallel line's turns at the
//   two ends of its tracks): the plane is cut into bands at the gaps
//   between clusters and each band swept on its own, the footprints
//   clipped to it, so a turn's events make slabs only in its own band. No
//   oblique footprint meets a band's edge; a ring edge that does adds its
//   crossing there as an event.
constexpr std::size_t kBandMinOblique = 64;  // fewer: one band
constexpr std::size_t kMaxBands = 8;         // boxes spanning every band are swept once a band
constexpr std::size_t kNeighbourLegs = 3;    // either side of a crossing's legs, asked for the deep test

std::pair<double, double> slab_areas(const PathFeet& feet_in, const std::vector<const Ring*>& rings_in) {
  thread_local SlabScratch kept;  // one thread_local: each costs a call in a shared library
  SlabScratch& scratch = kept;
  // The frame: the longest footprint side becomes the y axis.
  Vec2 dir{0.0, 1.0};
  double longest = -1.0;
  std::size_t n_feet = 0;
  feet_in.each([&](const std::array<Vec2, 4>& f) {
    ++n_feet;
    for (int i = 0; i < 2; ++i) {
      const Vec2 d = f[i + 1] - f[i];
      if (dot(d, d) > longest) longest = dot(d, d), dir = d;
    }
  });
  const double len = norm(dir);
  dir = len > 0.0 ? (1.0 / len) * dir : Vec2{0.0, 1.0};
  const Vec2 ex{dir.y, -dir.x};  // x' across the longest leg, y' along it
  auto to_frame = [&](Vec2 p) { return Vec2{dot(p, ex), dot(p, dir)}; };

  // Footprints by the left end of their x extent, made active as the sweep
  // reaches it and dropped once it has passed. Most are boxes, rectangles
  // square to this frame (a track, a step between tracks): their interval
  // is the same all along their extent (their bounding box stands for
  // them); the others are intersected edge by edge.
  // The flat tolerance scales with the frame's x extent.
  double lo_x = 1e300, hi_x = -1e300;
  feet_in.each([&](const std::array<Vec2, 4>& f) {
    for (const Vec2& p : f) {
      const double x = dot(p, ex);
      lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
    }
  });
  for (const Ring* r : rings_in)
    for (const Vec2& p : *r) {
      const double x = dot(p, ex);
      lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
    }
  // An edge vertical in this frame (a track's long side) crosses others
  // only at its own abscissa, already an event; a footprint whose sides
  // are all vertical or horizontal within this is a box.
  const double flat = 1e-9 * (1.0 + std::max(std::abs(lo_x), std::abs(hi_x)));
  std::vector<Span>& foot_spans = scratch.foot_spans;
  foot_spans.clear();
  std::vector<std::array<Vec2, 4>>& quads = scratch.quads;  // the oblique footprints in this frame
  quads.clear();
  // Strictly inside a footprint, by more than the flat tolerance: each
  // footprint as a rectangle about its centre, its half sides less that
  // (a box as its bounding box, which stands for it in the sweep).
  std::vector<Inner>& inner = scratch.inner;  // every footprint, in path order
  inner.clear();
  std::size_t ring_edges = 0;
  for (const Ring* r : rings_in) ring_edges += r->size();
  foot_spans.reserve(n_feet);
  feet_in.each([&](const std::array<Vec2, 4>& f_in) {
    std::array<Vec2, 4> f;
    for (int i = 0; i < 4; ++i) f[i] = to_frame(f_in[i]);
    Span sp{f[0].x, f[0].x, foot_spans.size()};
    sp.y0 = sp.y1 = f[0].y;
    sp.box = true;
    for (int j = 0; j < 4; ++j) {
      const Vec2 a = f[j], b = f[(j + 1) % 4];
      sp.x0 = std::min(sp.x0, a.x), sp.x1 = std::max(sp.x1, a.x);
      sp.y0 = std::min(sp.y0, a.y), sp.y1 = std::max(sp.y1, a.y);
      if (std::abs(b.x - a.x) > flat && std::abs(b.y - a.y) > flat) sp.box = false;
    }
    if (!sp.box) {
      sp.quad = static_cast<std::uint32_t>(quads.size());
      quads.push_back(f);
    }
    foot_spans.push_back(sp);
  });
  const std::size_t n_oblique = quads.size();
  // Only crossings and corners of oblique footprints are asked (two
  // boxes' sides never cross).
  if (n_oblique > 0) {
    inner.reserve(foot_spans.size());
    for (const Span& sp : foot_spans) {  // still in path order
      if (sp.box) {
        inner.push_back({{0.5 * (sp.x0 + sp.x1), 0.5 * (sp.y0 + sp.y1)}, {1.0, 0.0}, 0.5 * (sp.x1 - sp.x0) - flat,
                         0.5 * (sp.y1 - sp.y0) - flat});
        continue;
      }
      const auto& f = quads[sp.quad];
      const Vec2 s0 = f[1] - f[0], s1 = f[2] - f[1];
      const double l0 = std::sqrt(dot(s0, s0)), l1 = std::sqrt(dot(s1, s1));  // (no overflow: metres)
      inner.push_back({0.5 * (f[0] + f[2]), l0 > 0.0 ? (1.0 / l0) * s0 : Vec2{1.0, 0.0}, 0.5 * l0 - flat, 0.5 * l1 - flat});
    }
  }

  // The boundary's edges.
  struct Edge {
    Vec2 a, b;
    double x0, x1;
  };
  std::vector<Edge> edges;
  edges.reserve(ring_edges);
  for (const Ring* r : rings_in)
    for (std::size_t i = 0; i < r->size(); ++i) {
      const Vec2 a = to_frame((*r)[i]), b = to_frame((*r)[(i + 1) % r->size()]);
      edges.push_back({a, b, std::min(a.x, b.x), std::max(a.x, b.x)});
    }
  auto by_x0 = [](const Span& a, const Span& b) { return a.x0 < b.x0; };
  sort_mostly_sorted(foot_spans.begin(), foot_spans.end(), by_x0);
  std::vector<Span> ring_spans;
  ring_spans.reserve(edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const Edge& e = edges[i];
    ring_spans.push_back({e.x0, e.x1, i, false, std::min(e.a.y, e.b.y), std::max(e.a.y, e.b.y)});
  }
  std::sort(ring_spans.begin(), ring_spans.end(), by_x0);

  // The band edges: gaps between the oblique footprints' y extents, each
  // band holding at least its share of them.
  std::vector<double> band_edges;
  if (n_oblique >= kBandMinOblique) {
    std::vector<std::pair<double, double>> extents;
    extents.reserve(n_oblique);
    for (const Span& sp : foot_spans)
      if (!sp.box) extents.emplace_back(sp.y0, sp.y1);
    std::sort(extents.begin(), extents.end());
    const std::size_t share = std::max<std::size_t>(kBandMinOblique / 2, extents.size() / kMaxBands);
    double end = extents.front().second;
    std::size_t in_band = 0;
    for (std::size_t k = 0; k < extents.size(); ++k) {
      if (extents[k].first > end && in_band >= share && extents.size() - k >= share) {
        band_edges.push_back(0.5 * (end + extents[k].first));
        in_band = 0;
      }
      end = std::max(end, extents[k].second);
      ++in_band;
    }
  }

  auto well_inside = [&](const Inner& r, Vec2 p) {
    const Vec2 d = p - r.c;
    const double along = dot(d, r.u), across = r.u.x * d.y - r.u.y * d.x;
    return std::abs(along) < r.hu && std::abs(across) < r.hv;
  };
  NearGrid grid;
  grid.start = &scratch.cell_start, grid.feet = &scratch.cell_feet;
  // The band's grid, made when the deep test first needs it: cells about
  // a third as large as the band's oblique footprints.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::vector<Span>* band_now = nullptr;
  enum class GridState { unbuilt, built, off } grid_state = GridState::unbuilt;
  std::size_t grid_asked = 0, grid_found = 0;  // over the whole sweep
  auto build_grid = [&] {
    const std::vector<Span>& feet = *band_now;
    grid.nx = 0;
    grid_state = GridState::built;
    double gx0 = kInf, gy0 = kInf, gx1 = -kInf, gy1 = -kInf, sides = 0.0;
    std::size_t n_obl = 0;
    for (const Span& sp : feet)
      if (!sp.box) {
        gx0 = std::min(gx0, sp.x0), gx1 = std::max(gx1, sp.x1), gy0 = std::min(gy0, sp.y0), gy1 = std::max(gy1, sp.y1);
        sides += (sp.x1 - sp.x0) + (sp.y1 - sp.y0), ++n_obl;
      }
    double cell = n_obl > 0 ? sides / (6.0 * static_cast<double>(n_obl)) : 0.0;  // a third of their mean side
    // No more cells than a few per oblique footprint (sparse ones over a
    // wide area: the grid would cost more to clear than it saves).
    if (const double cap = 4.0 * static_cast<double>(n_obl) + 16.0; cell > 0.0 && (gx1 - gx0) * (gy1 - gy0) > cap * cell * cell)
      cell = std::sqrt((gx1 - gx0) * (gy1 - gy0) / cap);
    if (n_obl > 0 && cell > 0.0 && gx1 > gx0 && gy1 > gy0) {
      auto side = [&](double extent) {
        return static_cast<std::size_t>(std::clamp(std::ceil(extent / cell), 1.0, static_cast<double>(NearGrid::kMaxSide)));
      };
      grid.nx = side(gx1 - gx0), grid.ny = side(gy1 - gy0);
      grid.x0 = gx0, grid.y0 = gy0;
      grid.inv_w = static_cast<double>(grid.nx) / (gx1 - gx0), grid.inv_h = static_cast<double>(grid.ny) / (gy1 - gy0);
      std::vector<std::uint32_t>& start = *grid.start;
      std::vector<std::uint32_t>& cells = *grid.feet;
      start.assign(grid.nx * grid.ny + 1, 0);
      // Counted, then placed (the counts' prefix sums are the cells' starts).
      for (int pass = 0; pass < 2; ++pass) {
        for (const Span& sp : feet) {
          if (sp.x1 < gx0 || sp.x0 > gx1 || sp.y1 < gy0 || sp.y0 > gy1) continue;
          const std::size_t ix0 = grid.cell_x(sp.x0), ix1 = grid.cell_x(sp.x1);
          const std::size_t iy0 = grid.cell_y(sp.y0), iy1 = grid.cell_y(sp.y1);
          if ((ix1 - ix0 + 1) * (iy1 - iy0 + 1) > NearGrid::kCellsPerFoot) continue;
          for (std::size_t iy = iy0; iy <= iy1; ++iy)
            for (std::size_t ix = ix0; ix <= ix1; ++ix) {
              const std::size_t c = iy * grid.nx + ix;
              if (pass == 0) ++start[c + 1];
              else cells[start[c]++] = static_cast<std::uint32_t>(sp.index);
            }
        }
        if (pass == 0) {
          for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
          cells.resize(start.back());
          // Placing advances each cell's start to the next one's: shifted back after.
        } else {
          for (std::size_t c = start.size() - 1; c > 0; --c) start[c] = start[c - 1];
          start[0] = 0;
        }
      }
    }
  };
  // Inside two footprints other than those of legs a and b (path order),
  // found among their neighbours along the path, the nearest first, then
  // on the grid.
  auto deep = [&](Vec2 p, std::size_t a, std::size_t b) {
    const std::size_t n = inner.size();
    int found = 0;
    auto ask = [&](std::size_t base, std::size_t k, bool after) {
      if (after ? base + k >= n : base < k) return false;
      const std::size_t c = after ? base + k : base - k;
      if (c == a || c == b || (base == b && a != b && (c + kNeighbourLegs >= a && c <= a + kNeighbourLegs)))
        return false;  // a's own, or one a's side asks too
      return well_inside(inner[c], p) && ++found == 2;
    };
    for (std::size_t k = 1; k <= kNeighbourLegs; ++k)
      if (ask(a, k, false) || ask(a, k, true) || (a != b && (ask(b, k, false) || ask(b, k, true)))) return true;
    // Not found among the neighbours: the footprints near it (a track's
    // end under a turn, another turn), counted afresh. Given up once it
    // seldom finds any (sparse oblique legs, a lawnmower's boundary steps).
    if (grid_state == GridState::off) return false;
    if (grid_state == GridState::unbuilt) build_grid();
    if (++grid_asked >= 512 && 8 * grid_found < grid_asked) grid_state = GridState::off;
    if (grid.nx == 0) return false;
    const double gx = (p.x - grid.x0) * grid.inv_w, gy = (p.y - grid.y0) * grid.inv_h;
    if (!(gx >= 0.0 && gx < static_cast<double>(grid.nx) && gy >= 0.0 && gy < static_cast<double>(grid.ny))) return false;
    const std::size_t cell = grid.cell_y(p.y) * grid.nx + grid.cell_x(p.x);
    found = 0;
    for (std::uint32_t k = (*grid.start)[cell]; k < (*grid.start)[cell + 1]; ++k) {
      const std::uint32_t c = (*grid.feet)[k];
      if (c != a && c != b && well_inside(inner[c], p) && ++found == 2) return ++grid_found, true;
    }
    return false;
  };

  std::vector<Span>& band_feet = scratch.band_feet;  // a band's footprints, by x0, when there are bands
  band_feet.clear();
  std::vector<double>& xs = scratch.xs;
  xs.clear();
  std::vector<double> cuts;
  // Each footprint's bottom and top where a vertical line at x strictly
  // inside its x extent meets them: a box's are constant; an oblique
  // one's bottom lies on the chain of two sides from its leftmost corner
  // through the corner below the diagonal to its rightmost one, its top on
  // the chain through the corner above (no side of it is vertical: it is
  // no box).
  std::vector<End>& ends = scratch.ends;  // the oblique footprints' bottoms, then their tops
  ends.resize(2 * n_oblique);
  End* bottoms = ends.data();
  End* tops = ends.data() + n_oblique;
  for (const Span& sp : foot_spans) {
    if (sp.box) continue;
    std::array<Vec2, 4> c = quads[sp.quad];
    std::sort(c.begin(), c.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    const Vec2 l = c[0], r = c[3], diag = r - l, m = c[1] - l;
    const bool first_below = diag.x * m.y - diag.y * m.x < 0.0;
    const Vec2 d = first_below ? c[1] : c[2], u = first_below ? c[2] : c[1];
    // A side vertical in this frame (its ends' x equal) is never met
    // strictly inside the extent: the chain's other side stands for it.
    auto chain = [&](Vec2 m, double sign) {
      const bool first = m.x > l.x, second = r.x > m.x;
      const double s1 = first ? (m.y - l.y) / (m.x - l.x) : 0.0, s2 = second ? (r.y - m.y) / (r.x - m.x) : 0.0;
      End e{sp.x1, l.x, l.y, m.x, m.y, first ? s1 : s2, second ? s2 : s1, sign};
      if (!first) e.lx = m.x, e.ly = m.y;
      e.ly *= sign, e.my *= sign, e.s1 *= sign, e.s2 *= sign;
      return e;
    };
    bottoms[sp.quad] = chain(d, 1.0);
    tops[sp.quad] = chain(u, -1.0);
  }
  constexpr std::uint32_t kBoxRef = 0x80000000u;
  std::vector<FootEvent>& events = scratch.events;
  events.clear();
  std::vector<std::size_t> rings_on, fresh;  // into ring_spans; feet reached since the events were last made
  constexpr std::size_t kNoLeg = static_cast<std::size_t>(-1);
  std::vector<Item>& items = scratch.items;
  double once = 0.0, twice = 0.0;

  for (std::size_t band = 0; band <= band_edges.size(); ++band) {
    const double y_lo = band == 0 ? -kInf : band_edges[band - 1];
    const double y_hi = band == band_edges.size() ? kInf : band_edges[band];
    band_feet.clear();
    if (!band_edges.empty())
      for (const Span& sp : foot_spans)
        if (sp.y1 > y_lo && sp.y0 < y_hi) band_feet.push_back(sp);
    const std::vector<Span>& feet = band_edges.empty() ? foot_spans : band_feet;
    if (feet.empty()) continue;
    band_now = &feet;
    if (grid_state != GridState::off) grid_state = GridState::unbuilt;
    xs.clear();
    for (const Span& sp : feet)
      if (sp.box) xs.push_back(sp.x0), xs.push_back(sp.x1);
    // The abscissae come in runs that are each mostly in order (boxes and
    // crossings in path or sweep order): each run sorted, then merged.
    std::vector<std::size_t> runs = {0, xs.size()};
    for (const Edge& e : edges) {
      xs.push_back(e.a.x);
      // Where it crosses the band's edges.
      for (const double y : {y_lo, y_hi})
        if (std::isfinite(y) && (e.a.y < y) != (e.b.y < y)) xs.push_back(e.a.x + (y - e.a.y) * (e.b.x - e.a.x) / (e.b.y - e.a.y));
    }
    for (const Span& sp : feet)
      if (!sp.box)
        for (const Vec2& p : quads[sp.quad])
          if (!deep(p, sp.index, sp.index)) xs.push_back(p.x);
    runs.push_back(xs.size());

    // Crossings: every pair of items (footprints and boundary edges) whose
    // x extents meet, by a sweep over them in x0 order, their sides
    // compared. Sides vertical in this frame (a track's long sides) cross
    // others only at their own abscissa, already an event: left out. Two
    // boxes' sides never cross (parallel or vertical), and a convex
    // footprint's own sides meet only at its corners.
    {
      items.clear();
      items.reserve(feet.size() + ring_spans.size());
      for (std::size_t f = 0, r = 0; f < feet.size() || r < ring_spans.size();) {
        if (r < ring_spans.size() && !(ring_spans[r].y1 >= y_lo && ring_spans[r].y0 <= y_hi)) {
          ++r;
          continue;
        }
        const bool ring = f == feet.size() || (r < ring_spans.size() && ring_spans[r].x0 < feet[f].x0);
        const Span& sp = ring ? ring_spans[r] : feet[f];
        items.push_back({sp.x0, sp.x1, sp.y0, sp.y1, static_cast<std::uint32_t>(ring ? r++ : f++), ring, !ring && sp.box});
      }
      using Side = std::pair<Vec2, Vec2>;
      auto sides = [&](const Item& it, std::array<Side, 4>& out) -> int {
        int n = 0;
        auto add = [&](Vec2 a, Vec2 b) {
          if (std::abs(b.x - a.x) > flat) out[n++] = {a, b};
        };
        if (it.ring) {
          const Edge& e = edges[ring_spans[it.index].index];
          add(e.a, e.b);
        } else if (const Span& sp = feet[it.index]; sp.box) {
          add({sp.x0, sp.y0}, {sp.x1, sp.y0});
          add({sp.x0, sp.y1}, {sp.x1, sp.y1});
        } else {
          const auto& q = quads[sp.quad];
          for (int j = 0; j < 4; ++j) add(q[j], q[(j + 1) % 4]);
        }
        return n;
      };
      auto leg = [&](const Item& it) { return it.ring ? kNoLeg : feet[it.index].index; };
      // Two footprints' crossing (legs fa and fb) is asked whether it is
      // deep; one with a ring edge (no leg) always counts.
      auto cross = [&](std::pair<Vec2, Vec2> e, std::pair<Vec2, Vec2> g, std::size_t fa, std::size_t fb) {
        if (std::max(e.first.y, e.second.y) < std::min(g.first.y, g.second.y) ||
            std::max(g.first.y, g.second.y) < std::min(e.first.y, e.second.y))
          return;
        const Vec2 d = e.second - e.first, h = g.second - g.first;
        double den = d.x * h.y - d.y * h.x;
        if (den == 0.0) return;
        const Vec2 w = g.first - e.first;
        double tn = w.x * h.y - w.y * h.x, un = w.x * d.y - w.y * d.x;
        if (den < 0.0) den = -den, tn = -tn, un = -un;
        // Strictly inside both (t, u in (0, 1)), decided before dividing.
        if (!(tn > 0.0 && tn < den && un > 0.0 && un < den)) return;
        const double t = tn / den;
        const Vec2 p{e.first.x + t * d.x, e.first.y + t * d.y};
        if (p.y < y_lo || p.y > y_hi) return;  // another band's
        if (fa != kNoLeg && fb != kNoLeg && deep(p, fa, fb)) return;
        xs.push_back(p.x);
      };
      // Only sides that reach into the other's bounding box can cross it.
      auto reaches = [](const Side& e, const Item& o) {
        return std::max(e.first.x, e.second.x) >= o.x0 && std::min(e.first.x, e.second.x) <= o.x1 &&
               std::max(e.first.y, e.second.y) >= o.y0 && std::min(e.first.y, e.second.y) <= o.y1;
      };
      std::array<Side, 4> si, sj;
      for (std::size_t i = 0; i < items.size(); ++i) {
        const Item& a = items[i];
        int ni = -1;
        for (std::size_t j = i + 1; j < items.size() && items[j].x0 <= a.x1; ++j) {
          const Item& b = items[j];
          if ((a.box && b.box) || b.y0 > a.y1 || a.y0 > b.y1) continue;
          if (ni < 0) ni = sides(a, si);
          const int nj = sides(b, sj);
          int nb = 0;
          for (int q = 0; q < nj; ++q)
            if (reaches(sj[q], a)) sj[nb++] = sj[q];
          if (nb == 0) continue;
          for (int p = 0; p < ni; ++p)
            if (reaches(si[p], b))
              for (int k = 0; k < nb; ++k) cross(si[p], sj[k], leg(a), leg(b));
        }
      }
    }
    runs.push_back(xs.size());
    for (std::size_t r = 0; r + 1 < runs.size(); ++r) {
      sort_mostly_sorted(xs.begin() + runs[r], xs.begin() + runs[r + 1], std::less<double>());
      if (r > 0) std::inplace_merge(xs.begin(), xs.begin() + runs[r], xs.begin() + runs[r + 1]);
    }
    if (xs.empty()) continue;
    // Events closer than rounding are one event: a crossing with a side
    // that is vertical in this frame (a track's) lies at that side's
    // abscissa but for the rotation's last bits. A slab that thin holds no
    // area worth the work (width 1e-9 of the extent).
    {
      const double tol = 1e-9 * std::max({1.0, std::abs(xs.front()), std::abs(xs.back())});
      std::size_t kept = 0;
      for (double x : xs)
        if (kept == 0 || x - xs[kept - 1] > tol) xs[kept++] = x;
      xs.resize(kept);
    }

    rings_on.clear(), events.clear(), fresh.clear();
    std::size_t next_foot = 0, next_ring = 0;
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
      const double xa = xs[i], xb = xs[i + 1];
      if (!(xb - xa > 0.0)) continue;
      const double x = 0.5 * (xa + xb);
      while (next_foot < feet.size() && feet[next_foot].x0 < x) fresh.push_back(next_foot++);
      while (next_ring < ring_spans.size() && ring_spans[next_ring].x0 < x) rings_on.push_back(next_ring++);
      std::erase_if(rings_on, [&](std::size_t r) { return !(ring_spans[r].x1 > x); });
      // Where the searchable rings are at x (even-odd pairs): every ring
      // edge, those outside the band too (they decide the pairing).
      if (events.empty() && fresh.empty()) continue;
      cuts.clear();
      for (std::size_t r : rings_on) {
        const Edge& e = edges[ring_spans[r].index];
        if ((e.a.x < x) != (e.b.x < x)) cuts.push_back(e.a.y + (x - e.a.x) * (e.b.y - e.a.y) / (e.b.x - e.a.x));
      }
      if (cuts.size() < 2) continue;
      insertion_sort(cuts.begin(), cuts.end(), [](double a, double b) { return a < b; });
      // The footprints' ends at x, clipped to the band (an interval outside
      // it becomes a point: it encloses nothing), kept in the last slab's
      // order: it changes only where ends cross, so the sort that follows
      // has little to move. The footprints passed are dropped, the new
      // ones added.
      std::size_t kept = 0;
      for (const FootEvent& ev : events)
        if (ev.ref >= kBoxRef) {
          if (feet[ev.ref - kBoxRef].x1 > x) events[kept++] = ev;  // a box's ends stay put
        } else if (const End& e = ends[ev.ref]; e.x1 > x) {
          events[kept++] = {std::clamp(e.at(x), y_lo, y_hi), ev.ref, ev.delta};
        }
      events.resize(kept);
      for (std::size_t fi : fresh)
        if (feet[fi].x1 > x) {
          const Span& sp = feet[fi];
          if (sp.box) {
            const auto ref = static_cast<std::uint32_t>(kBoxRef + fi);
            events.push_back({std::clamp(sp.y0, y_lo, y_hi), ref, +1});
            events.push_back({std::clamp(sp.y1, y_lo, y_hi), ref, -1});
          } else {
            const std::uint32_t b = sp.quad, t = static_cast<std::uint32_t>(n_oblique + b);
            events.push_back({std::clamp(ends[b].at(x), y_lo, y_hi), b, +1});
            events.push_back({std::clamp(ends[t].at(x), y_lo, y_hi), t, -1});
          }
        }
      fresh.clear();
      if (events.empty()) continue;
      // By position only: events at the same y enclose nothing, in any
      // order.
      sort_mostly_sorted(events.begin(), events.end(), [](const FootEvent& a, const FootEvent& b) { return a.y < b.y; });
      double len1 = 0.0, len2 = 0.0;
      if (cuts.size() == 2) {
        // One searchable interval: the events clipped to it.
        int feet_here = 0;
        double y_prev = cuts[0];
        for (const FootEvent& ev : events) {
          const double y = std::clamp(ev.y, cuts[0], cuts[1]);
          if (feet_here >= 1) len1 += y - y_prev;
          if (feet_here >= 2) len2 += y - y_prev;
          feet_here += ev.delta, y_prev = y;
        }
        once += len1 * (xb - xa);
        twice += len2 * (xb - xa);
        continue;
      }
      // The footprint events merged with the area's cuts (already in
      // order; even ones enter the area, odd ones leave it).
      int feet_here = 0, inside = 0;
      std::size_t fe = 0, ce = 0;
      double y_prev = 0.0;
      bool started = false;
      while (fe < events.size() || ce < cuts.size()) {
        const bool take_cut = fe == events.size() || (ce < cuts.size() && cuts[ce] < events[fe].y);
        const double y = take_cut ? cuts[ce] : events[fe].y;
        if (started && inside > 0 && feet_here >= 1) {
          len1 += y - y_prev;
          if (feet_here >= 2) len2 += y - y_prev;
        }
        if (take_cut) inside += (ce++ % 2 == 0) ? 1 : -1;
        else feet_here += events[fe++].delta;
        y_prev = y, started = true;
      }
      once += len1 * (xb - xa);
      twice += len2 * (xb - xa);
    }
  }
  return {once, twice};
}

}  // namespace

namespace {

// The paths by pointer: one path is not copied into a list of one.
CoverageFigures figures_of(const SearchArea& area, std::span<const Waypoints* const> paths, double sw) {
  CoverageFigures f;
  f.area_m2 = area.searchable_area_m2;
  const bool any = std::any_of(paths.begin(), paths.end(), [](const Waypoints* p) { return !p->empty(); });
  if (!any || !(sw > 0.0) || !(f.area_m2 > 0.0)) return f;
  const double half = sw / 2.0;
  double once = 0.0, twice = 0.0;
  // Axis-aligned footprints clipped to a rectangle (every pattern over an
  // axis-aligned rectangle): a union of rectangles, far cheaper than the
  // general integration. Built straight from the paths, stopping at the
  // first oblique leg.
  bool done = false;
  if (area.searchable.size() == 1 && area.searchable.front().as_rectangle()) {
    const Rectangle& box = *area.searchable.front().as_rectangle();
    std::vector<Rect> rects;
    bool axis_parallel = true;
    auto add = [&](Vec2 a, Vec2 b) {
      const Rect r{std::max(std::min(a.x, b.x) - half, 0.0), std::max(std::min(a.y, b.y) - half, 0.0),
                   std::min(std::max(a.x, b.x) + half, box.length_m), std::min(std::max(a.y, b.y) + half, box.breadth_m)};
      if (r.x1 > r.x0 && r.y1 > r.y0) rects.push_back(r);
    };
    for (const Waypoints* each : paths) {
      const Waypoints& path = *each;
      if (path.empty()) continue;
      rects.reserve(rects.size() + path.size());
      bool moved = false;
      for (std::size_t i = 1; i < path.size() && axis_parallel; ++i) {
        const Vec2 a = xy(path[i - 1]), b = xy(path[i]);
        if (a == b) continue;
        moved = true;
        if (a.x != b.x && a.y != b.y) axis_parallel = false;
        else add(a, b);
      }
      if (!axis_parallel) break;
      if (!moved) add(xy(path[0]), xy(path[0]));
    }
    if (axis_parallel) {
      std::tie(once, twice) = union_and_overlap_area(rects);
      done = true;
    }
  }
  if (!done) {
    std::vector<const Ring*> rings;
    for (const Region& r : area.searchable) {
      rings.push_back(&r.outer());
      for (const Ring& h : r.holes()) rings.push_back(&h);
    }
    std::tie(once, twice) = slab_areas(PathFeet{paths, half}, rings);
  }
  f.covered_area_m2 = std::min(once, f.area_m2);
  f.coverage_ratio = std::clamp(once / f.area_m2, 0.0, 1.0);
  f.overlap_ratio = std::clamp(twice / f.area_m2, 0.0, 1.0);
  return f;
}

}  // namespace

CoverageFigures coverage_figures(const SearchArea& area, const Waypoints& path, double sw) {
  const Waypoints* one[1] = {&path};
  return figures_of(area, one, sw);
}

CoverageFigures coverage_figures(const SearchArea& area, const std::vector<Waypoints>& paths, double sw) {
  std::vector<const Waypoints*> list;
  list.reserve(paths.size());
  for (const Waypoints& p : paths) list.push_back(&p);
  return figures_of(area, list, sw);
}

double coverage_ratio(const Region& region, const Waypoints& path, double sw) {
  return coverage_figures(SearchArea::plain(region), path, sw).coverage_ratio;
}

}  // namespace sarbench
