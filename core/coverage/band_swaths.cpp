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

// The slabs, and the cuts between them where a cell of the area ends: a
// piece begins or ends there (a bay, a hole, another part; between runs of
// slabs at least `thick` across), or a side of the area runs along the
// tracks (a step of the boundary).
struct Slabs {
  std::vector<Slab> slabs;
  std::vector<double> cell_edges;
};

Slabs area_slabs(const std::vector<Region>& parts, const TrackFrame& f, double thick) {
  struct Edge {
    double lo, hi;
    FrameEdge e;
  };
  std::vector<Edge> edges;
  std::vector<double> cuts;
  Slabs out;
  auto add_ring = [&](const Ring& ring) {
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
      const Vec2 a = ring[i], b = ring[(i + 1) % n];
      const double av = dot(a, f.across), bv = dot(b, f.across);
      cuts.push_back(av);
      // Along the tracks, up to rounding (a turned frame's side).
      if (std::abs(av - bv) <= 1e-9 * std::abs(dot(a, f.along) - dot(b, f.along)))
        out.cell_edges.insert(out.cell_edges.end(), {av, bv});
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
  std::vector<Slab>& slabs = out.slabs;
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
  // Where the number of pieces changes, between runs of slabs with one
  // number each at least `thick` across (a wiggle of a digitised boundary
  // makes a run too thin to be a cell of its own).
  std::size_t run = 0;  // the first slab of the current run
  double prev_begin = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k <= slabs.size(); ++k) {
    if (k < slabs.size() && slabs[k].pieces.size() == slabs[run].pieces.size()) continue;
    const double begin = slabs[run].v0, end = slabs[k - 1].v1;
    if (run > 0 && end - begin >= thick && begin - prev_begin >= thick) out.cell_edges.push_back(begin);
    prev_begin = begin;
    run = k;
  }
  return out;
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
    std::vector<Swath> track;
    legs(v, [&](double start, double end) { track.push_back({f_.point(start, v), f_.point(end, v)}); });
    return track;
  }

  // What the track costs to fly: its swaths, and a turn of about a sweep
  // width onto each.
  double cost(double v) {
    double c = 0.0;
    legs(v, [&](double start, double end) { c += end - start + sw_; });
    return c;
  }

 private:
  // emit(start, end) of each swath along the track, in order.
  template <class Emit>
  void legs(double v, Emit&& emit) {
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
    double a = 0.0, b = 0.0;
    // A piece shorter than a sweep along the track still gets a leg along
    // it, a short one at its middle: the footprint of a bare waypoint
    // would be turned to whichever way the vehicle comes and goes.
    const double shortest = 1e-3 * sw_;
    auto flush = [&] {
      double start = a + sw_ / 2.0, end = b - sw_ / 2.0;
      if (end - start < shortest) start = (a + b - shortest) / 2.0, end = start + shortest;
      emit(start, end);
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
  }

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

// Where the tracks go across: the first half a sweep above the lowest
// point, the last half a sweep below the highest, none more than a sweep
// from the one before (so the bands cover the whole extent), chosen among
// positions half a sweep apart, and those that put a band's edge
// on a cell's edge (Slabs), to fly the least (BandTracks::cost
// summed, by dynamic programming over the candidates). Where a cell of the
// area ends between two lattice positions, its last band can then end at
// the cell's edge instead of reaching past it over a bay or a hole. Ties
// go to the longest steps from the first track: a rectangle keeps the
// evenly spaced lattice of track_positions.
std::vector<double> placed_positions(const Slabs& area, double sw, const TrackFrame& f) {
  const std::vector<Slab>& slabs = area.slabs;
  const double lo = slabs.front().v0, hi = slabs.back().v1, extent = hi - lo;
  if (extent <= sw || area.cell_edges.empty()) return track_positions(extent, sw);
  constexpr int kSteps = 2;  // candidates per sweep width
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
  for (double c : area.cell_edges)
    for (double t : {c - lo - sw / 2.0, c - lo + sw / 2.0})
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
  for (std::size_t i = 0; i < m; ++i) cost[i] = band.cost(lo + at[i]);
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
  // Worth a second plan only where it saves more than a turn and a
  // thousandth of the lattice's flight (its costs are estimates).
  // (The lattice's positions are candidates: its cost is theirs.)
  const std::vector<double> lattice = track_positions(extent, sw);
  double lattice_cost = 0.0;
  for (double t : lattice) {
    const auto it = std::lower_bound(at.begin(), at.end(), t - 1e-6 * sw);
    lattice_cost += it != at.end() && std::abs(*it - t) <= 1e-6 * sw ? cost[static_cast<std::size_t>(it - at.begin())]
                                                                    : BandTracks(slabs, sw, f, eps).cost(lo + t);
  }
  if (best[start] > lattice_cost - std::max(sw, 1e-3 * lattice_cost)) return lattice;
  std::vector<double> positions;
  for (std::size_t i = start; i < m; i = next[i]) positions.push_back(at[i]);
  return positions;
}

}  // namespace

namespace {

std::vector<std::vector<Swath>> tracks_at(const std::vector<Slab>& slabs, const std::vector<double>& positions,
                                          double sw, const TrackFrame& f, double touch) {
  std::vector<std::vector<Swath>> tracks;
  BandTracks band(slabs, sw, f, touch);
  for (double t : positions)
    if (std::vector<Swath> track = band.at(band.lo() + t); !track.empty()) tracks.push_back(std::move(track));
  return tracks;
}

}  // namespace

std::vector<std::vector<std::vector<Swath>>> band_swath_choices(const std::vector<Region>& parts, double sw,
                                                                 const TrackFrame& f) {
  const Slabs area = area_slabs(parts, f, sw / 8.0);
  if (area.slabs.empty()) return {{}};
  const double extent = area.slabs.back().v1 - area.slabs.front().v0;
  const std::vector<double> lattice = track_positions(extent, sw), placed = placed_positions(area, sw, f);
  std::vector<std::vector<std::vector<Swath>>> choices{tracks_at(area.slabs, lattice, sw, f, 0.0)};
  const bool same = placed.size() == lattice.size() &&
                    std::equal(placed.begin(), placed.end(), lattice.begin(),
                               [&](double a, double b) { return std::abs(a - b) <= 1e-9 * sw; });
  if (!same) choices.push_back(tracks_at(area.slabs, placed, sw, f, 1e-9 * std::max(1.0, extent)));
  return choices;
}

std::vector<std::vector<Swath>> band_swaths(const std::vector<Region>& parts, double sw, const TrackFrame& f,
                                            TrackPlacement placement) {
  std::vector<std::vector<std::vector<Swath>>> choices = band_swath_choices(parts, sw, f);
  return placement == TrackPlacement::lattice ? std::move(choices.front()) : std::move(choices.back());
}

}  // namespace sarbench
