#include "core/coverage/band_swaths.hpp"

#include <algorithm>
#include <limits>

namespace sarbench {

namespace {

// A boundary edge in frame coordinates (u along, v across), not parallel
// to the tracks.
struct FrameEdge {
  double au, av, bu, bv;
  // Where the line across == v crosses the edge.
  double at(double v) const { return au + (v - av) * (bu - au) / (bv - av); }
};

// The area between two consecutive vertices across: the lines through it
// meet the same edges, so it falls into pieces each bounded by one edge on
// either side.
struct Slab {
  double v0, v1;
  struct Piece {
    FrameEdge left, right;
  };
  std::vector<Piece> pieces;  // in order along
};

std::vector<Slab> area_slabs(const std::vector<Region>& parts, const TrackFrame& f) {
  struct Edge {
    double lo, hi;
    FrameEdge e;
  };
  std::vector<Edge> edges;
  std::vector<double> cuts;
  auto add_ring = [&](const Ring& ring) {
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
      const Vec2 a = ring[i], b = ring[(i + 1) % n];
      const double av = dot(a, f.across), bv = dot(b, f.across);
      cuts.push_back(av);
      if (av == bv) continue;  // parallel to the tracks: bounds no slab's side
      edges.push_back({std::min(av, bv), std::max(av, bv), {dot(a, f.along), av, dot(b, f.along), bv}});
    }
  };
  for (const Region& part : parts) {
    add_ring(part.outer());
    for (const Ring& h : part.holes()) add_ring(h);
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.lo < b.lo; });
  std::vector<Slab> slabs;
  std::vector<std::size_t> active;
  std::vector<std::pair<double, std::size_t>> cross;
  std::size_t next = 0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double v0 = cuts[k], v1 = cuts[k + 1], vm = 0.5 * (v0 + v1);
    // Every edge spans whole slabs (its ends are cuts): those spanning the
    // middle of this one are its sides.
    while (next < edges.size() && edges[next].lo < vm) active.push_back(next++);
    std::erase_if(active, [&](std::size_t i) { return edges[i].hi <= vm; });
    cross.clear();
    for (std::size_t i : active) cross.push_back({edges[i].e.at(vm), i});
    std::sort(cross.begin(), cross.end());
    Slab s{v0, v1, {}};
    for (std::size_t j = 0; j + 1 < cross.size(); j += 2)
      s.pieces.push_back({edges[cross[j].second].e, edges[cross[j + 1].second].e});
    slabs.push_back(std::move(s));
  }
  return slabs;
}

}  // namespace

std::vector<std::vector<Swath>> band_swaths(const std::vector<Region>& parts, double sw, const TrackFrame& f) {
  const std::vector<Slab> slabs = area_slabs(parts, f);
  std::vector<std::vector<Swath>> tracks;
  if (slabs.empty()) return tracks;
  const double lo = slabs.front().v0, hi = slabs.back().v1;
  // The pieces under one band: (slab, piece), their span along and the
  // component each belongs to (union-find over pieces of neighbouring
  // slabs that meet at the cut between them).
  struct Under {
    std::size_t slab, piece;
    double a, b;
  };
  std::vector<Under> under;
  std::vector<std::size_t> root;
  auto find = [&](std::size_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  std::size_t first = 0;  // the lowest slab the current band may meet
  for (double t : track_positions(hi - lo, sw)) {
    const double v = lo + t;
    const double b0 = std::max(lo, v - sw / 2.0), b1 = std::min(hi, v + sw / 2.0);
    while (first < slabs.size() && slabs[first].v1 <= b0) ++first;
    under.clear();
    root.clear();
    std::size_t prev_begin = 0, prev_end = 0;  // the pieces of the slab before
    for (std::size_t k = first; k < slabs.size() && slabs[k].v0 < b1; ++k) {
      const Slab& s = slabs[k];
      // The slab's share of the band; its sides are straight there, so
      // their extremes lie at the share's ends.
      const double s0 = std::max(s.v0, b0), s1 = std::min(s.v1, b1);
      const std::size_t begin = under.size();
      for (std::size_t j = 0; j < s.pieces.size(); ++j) {
        const Slab::Piece& p = s.pieces[j];
        under.push_back({k, j, std::min(p.left.at(s0), p.left.at(s1)), std::max(p.right.at(s0), p.right.at(s1))});
        root.push_back(under.size() - 1);
      }
      // Pieces of this slab and the one before that overlap at the cut
      // between them are one piece of the band.
      if (k > first) {
        for (std::size_t i = prev_begin, j = begin; i < prev_end && j < under.size();) {
          const Slab::Piece& p = slabs[k - 1].pieces[under[i].piece];
          const Slab::Piece& q = s.pieces[under[j].piece];
          const double p0 = p.left.at(s.v0), p1 = p.right.at(s.v0);
          const double q0 = q.left.at(s.v0), q1 = q.right.at(s.v0);
          if (p0 < q1 && q0 < p1) root[find(i)] = find(j);
          if (p1 < q1) ++i;
          else ++j;
        }
      }
      prev_begin = begin;
      prev_end = under.size();
    }
    // Each component's span along; spans that overlap make one swath.
    std::vector<std::pair<double, double>> spans(under.size(),
                                                 {std::numeric_limits<double>::infinity(),
                                                  -std::numeric_limits<double>::infinity()});
    for (std::size_t i = 0; i < under.size(); ++i) {
      auto& sp = spans[find(i)];
      sp.first = std::min(sp.first, under[i].a);
      sp.second = std::max(sp.second, under[i].b);
    }
    std::erase_if(spans, [](const auto& sp) { return sp.first > sp.second; });
    std::sort(spans.begin(), spans.end());
    std::vector<Swath> track;
    double a = 0.0, b = 0.0;
    // A piece shorter than a sweep along the track still gets a leg along
    // it, a short one at its middle: the footprint of a bare waypoint
    // would be turned to whichever way the vehicle comes and goes.
    const double shortest = 1e-3 * sw;
    auto flush = [&] {
      double start = a + sw / 2.0, end = b - sw / 2.0;
      if (end - start < shortest) start = (a + b - shortest) / 2.0, end = start + shortest;
      track.push_back({f.point(start, v), f.point(end, v)});
    };
    for (std::size_t i = 0; i < spans.size(); ++i) {
      if (i > 0 && spans[i].first <= b) {
        b = std::max(b, spans[i].second);
        continue;
      }
      if (i > 0) flush();
      a = spans[i].first, b = spans[i].second;
    }
    if (!spans.empty()) flush();
    if (!track.empty()) tracks.push_back(std::move(track));
  }
  return tracks;
}

}  // namespace sarbench
