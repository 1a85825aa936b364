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

// The swaths of one track at `v` across: every connected piece of the
// area within its band, from that piece's first point along to its last.
// `first` is the lowest slab the band may meet, advanced as v grows.
class BandTracks {
 public:
  // `touch`: a slab the band meets by no more than this is not under it
  // (for a band whose edge was put on a vertex).
  BandTracks(const std::vector<Slab>& slabs, double sw, const TrackFrame& f, double touch = 0.0)
      : slabs_(slabs), sw_(sw), f_(f), touch_(touch) {}

  double lo() const { return slabs_.front().v0; }
  double hi() const { return slabs_.back().v1; }

  // The track's swaths in order along it; tracks must be asked for in
  // increasing v.
  std::vector<Swath> at(double v) {
    const double b0 = std::max(lo(), v - sw_ / 2.0) + touch_, b1 = std::min(hi(), v + sw_ / 2.0) - touch_;
    while (first_ < slabs_.size() && slabs_[first_].v1 <= b0) ++first_;
    under_.clear();
    root_.clear();
    std::size_t prev_begin = 0, prev_end = 0;  // the pieces of the slab before
    for (std::size_t k = first_; k < slabs_.size() && slabs_[k].v0 < b1; ++k) {
      const Slab& s = slabs_[k];
      // The slab's share of the band; its sides are straight there, so
      // their extremes lie at the share's ends.
      const double s0 = std::max(s.v0, b0), s1 = std::min(s.v1, b1);
      const std::size_t begin = under_.size();
      for (std::size_t j = 0; j < s.pieces.size(); ++j) {
        const Slab::Piece& p = s.pieces[j];
        under_.push_back({j, std::min(p.left.at(s0), p.left.at(s1)), std::max(p.right.at(s0), p.right.at(s1))});
        root_.push_back(under_.size() - 1);
      }
      // Pieces of this slab and the one before that overlap at the cut
      // between them are one piece of the band.
      if (k > first_) {
        for (std::size_t i = prev_begin, j = begin; i < prev_end && j < under_.size();) {
          const Slab::Piece& p = slabs_[k - 1].pieces[under_[i].piece];
          const Slab::Piece& q = s.pieces[under_[j].piece];
          const double p0 = p.left.at(s.v0), p1 = p.right.at(s.v0);
          const double q0 = q.left.at(s.v0), q1 = q.right.at(s.v0);
          if (p0 < q1 && q0 < p1) root_[find(i)] = find(j);
          if (p1 < q1) ++i;
          else ++j;
        }
      }
      prev_begin = begin;
      prev_end = under_.size();
    }
    // Each component's span along; spans that overlap make one swath.
    spans_.assign(under_.size(), {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()});
    for (std::size_t i = 0; i < under_.size(); ++i) {
      auto& sp = spans_[find(i)];
      sp.first = std::min(sp.first, under_[i].a);
      sp.second = std::max(sp.second, under_[i].b);
    }
    std::erase_if(spans_, [](const auto& sp) { return sp.first > sp.second; });
    std::sort(spans_.begin(), spans_.end());
    std::vector<Swath> track;
    double a = 0.0, b = 0.0;
    // A piece shorter than a sweep along the track still gets a leg along
    // it, a short one at its middle: the footprint of a bare waypoint
    // would be turned to whichever way the vehicle comes and goes.
    const double shortest = 1e-3 * sw_;
    auto flush = [&] {
      double start = a + sw_ / 2.0, end = b - sw_ / 2.0;
      if (end - start < shortest) start = (a + b - shortest) / 2.0, end = start + shortest;
      track.push_back({f_.point(start, v), f_.point(end, v)});
    };
    for (std::size_t i = 0; i < spans_.size(); ++i) {
      if (i > 0 && spans_[i].first <= b) {
        b = std::max(b, spans_[i].second);
        continue;
      }
      if (i > 0) flush();
      a = spans_[i].first, b = spans_[i].second;
    }
    if (!spans_.empty()) flush();
    return track;
  }

 private:
  struct Under {
    std::size_t piece;
    double a, b;
  };
  std::size_t find(std::size_t i) {
    while (root_[i] != i) i = root_[i] = root_[root_[i]];
    return i;
  }

  const std::vector<Slab>& slabs_;
  double sw_;
  TrackFrame f_;
  double touch_;
  std::size_t first_ = 0;
  std::vector<Under> under_;
  std::vector<std::size_t> root_;  // union-find over the pieces under the band
  std::vector<std::pair<double, double>> spans_;
};

// What a track costs to fly: its swaths, and a turn of about a sweep width
// onto each.
double track_cost(const std::vector<Swath>& track, double sw) {
  double c = 0.0;
  for (const Swath& s : track) c += norm(s.end - s.start) + sw;
  return c;
}

// Where the tracks go across: the first half a sweep above the lowest
// point, the last half a sweep below the highest, none more than a sweep
// from the one before (so the bands cover the whole extent), chosen among
// positions a sixteenth of a sweep apart, and those that put a band's
// edge on a vertex, to fly the least (track_cost
// summed, by dynamic programming over the candidates). Where a cell of the
// area ends between two lattice positions, its last band can then end at
// the cell's edge instead of reaching past it over a bay or a hole. Ties
// go to the longest steps from the first track: a rectangle keeps the
// evenly spaced lattice of track_positions.
std::vector<double> placed_positions(const std::vector<Slab>& slabs, double sw, const TrackFrame& f) {
  const double lo = slabs.front().v0, hi = slabs.back().v1, extent = hi - lo;
  if (extent <= sw) return track_positions(extent, sw);
  constexpr int kSteps = 16;  // candidates per sweep width
  const double h = sw / kSteps, eps = 1e-9 * std::max(1.0, extent);
  const double first = sw / 2.0, last = extent - sw / 2.0;
  std::vector<double> at;  // candidate offsets from lo
  for (std::size_t i = 0;; ++i) {
    const double t = first + static_cast<double>(i) * h;
    if (t >= last - eps) break;
    at.push_back(t);
  }
  at.push_back(last);
  // And where a band's edge lies on a vertex (a step of the boundary, a
  // hole's side): there the band ends as its cell does. Such a track may
  // also be the first or the last, its band reaching past the area's edge.
  for (const Slab& s : slabs)
    for (double t : {s.v0 - lo - sw / 2.0, s.v0 - lo + sw / 2.0})
      if (t > eps && t < extent - eps) at.push_back(t);
  std::sort(at.begin(), at.end());
  at.erase(std::unique(at.begin(), at.end(), [&](double a, double b) { return b - a <= eps; }), at.end());
  const std::size_t m = at.size();
  BandTracks band(slabs, sw, f, eps);
  // best[i]: the least cost of the tracks from candidate i on, i included,
  // its band reaching the far edge; next[i]: the track after i (m: none;
  // among equals the farthest, so that a rectangle keeps the lattice).
  const double reach = sw + eps, tie = 1e-6 * sw;
  std::vector<double> cost(m), best(m);
  std::vector<std::size_t> next(m, m);
  for (std::size_t i = 0; i < m; ++i) cost[i] = track_cost(band.at(lo + at[i]), sw);
  for (std::size_t i = m; i-- > 0;) {
    best[i] = cost[i];
    if (at[i] >= last - eps) continue;
    std::size_t pick = m;
    for (std::size_t j = i + 1; j < m && at[j] - at[i] <= reach; ++j)
      if (pick == m || best[j] < best[pick] + tie) pick = j;
    next[i] = pick;
    best[i] += best[pick];
  }
  // The first track: its band reaching the near edge.
  std::size_t start = 0;
  for (std::size_t i = 1; i < m && at[i] <= first + eps; ++i)
    if (best[i] < best[start] + tie) start = i;
  std::vector<double> positions;
  for (std::size_t i = start; i < m; i = next[i]) positions.push_back(at[i]);
  return positions;
}

}  // namespace

std::vector<std::vector<Swath>> band_swaths(const std::vector<Region>& parts, double sw, const TrackFrame& f,
                                            TrackPlacement placement) {
  const std::vector<Slab> slabs = area_slabs(parts, f);
  std::vector<std::vector<Swath>> tracks;
  if (slabs.empty()) return tracks;
  const double extent = slabs.back().v1 - slabs.front().v0;
  const bool lattice = placement == TrackPlacement::lattice;
  BandTracks band(slabs, sw, f, lattice ? 0.0 : 1e-9 * std::max(1.0, extent));
  for (double t : lattice ? track_positions(extent, sw) : placed_positions(slabs, sw, f))
    if (std::vector<Swath> track = band.at(band.lo() + t); !track.empty()) tracks.push_back(std::move(track));
  return tracks;
}

}  // namespace sarbench
