#include "core/coverage/swaths.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/region/search_area.hpp"

namespace sarbench {

std::vector<double> track_positions(double extent, double sweep_width) {
  std::vector<double> tracks;
  const double first = sweep_width / 2.0;
  const double last = extent - sweep_width / 2.0;
  if (last <= first + 1e-9) {
    tracks.push_back(extent / 2.0);
    return tracks;
  }
  // Relative tolerance so that 100 / 10 gives exactly ten tracks despite rounding.
  const double eps = 1e-9 * std::max(1.0, extent);
  if (const double n = (last - first) / sweep_width; n > 0.0 && n < 1e6) tracks.reserve(static_cast<std::size_t>(n) + 2);
  for (double p = first; p < last - eps; p += sweep_width) tracks.push_back(p);
  tracks.push_back(last);
  return tracks;
}

TrackFrame TrackFrame::at_angle(double degrees) {
  double a = std::fmod(degrees, 360.0);
  if (a < 0) a += 360.0;
  Vec2 d;
  if (a == 0.0) d = {1.0, 0.0};
  else if (a == 90.0) d = {0.0, 1.0};
  else if (a == 180.0) d = {-1.0, 0.0};
  else if (a == 270.0) d = {0.0, -1.0};
  else d = {std::cos(a * std::numbers::pi / 180.0), std::sin(a * std::numbers::pi / 180.0)};
  return {d, {-d.y, d.x}};
}

namespace {

// The boundary edges projected into the track frame, for a sweep across
// the tracks: edges sorted by their lower across-coordinate become active
// as the query line passes it and expire past the upper one, so each line
// tests only the few edges that span it, not all of them (a 1000-vertex
// area has a thousand edges and a line crosses a handful).
// The boundary projected into the track frame once: edges sorted by their
// lower across-coordinate, vertices by across.
struct FrameEdges {
  struct Edge {
    double lo, hi, av, bv, au, bu;
  };
  std::vector<Edge> edges;
  std::vector<std::pair<double, double>> vertices;  // (across, along), sorted

  FrameEdges(const std::vector<Region>& parts, const TrackFrame& f) {
    auto add_ring = [&](const Ring& ring) {
      for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
        const Vec2 a = ring[i], b = ring[(i + 1) % n];
        const double av = dot(a, f.across), bv = dot(b, f.across);
        if (av == bv) continue;  // parallel to the tracks: never crossed
        edges.push_back({std::min(av, bv), std::max(av, bv), av, bv, dot(a, f.along), dot(b, f.along)});
      }
      for (const Vec2& p : ring) vertices.push_back({dot(p, f.across), dot(p, f.along)});
    };
    for (const Region& part : parts) {
      add_ring(part.outer());
      for (const Ring& h : part.holes()) add_ring(h);
    }
    std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.lo < b.lo; });
    std::sort(vertices.begin(), vertices.end());
  }

  // Along-coordinates of the vertices strictly within (lo, hi) across.
  void vertices_between(double lo, double hi, std::vector<double>& out) const {
    auto it = std::upper_bound(vertices.begin(), vertices.end(), std::pair{lo, 1e300});
    for (; it != vertices.end() && it->first < hi; ++it) out.push_back(it->second);
  }
};

// A sweep of lines across the tracks over those edges: an edge becomes
// active as the line passes its lower end and expires past the upper one,
// so each line tests only the few edges that span it, not all of them (a
// 1000-vertex area has a thousand edges and a line crosses a handful).
class EdgeSweep {
 public:
  explicit EdgeSweep(const FrameEdges& edges) : edges_(edges.edges) {}

  // Along-coordinates where the line across == v crosses the boundary.
  // Lines must come in nondecreasing v. Half-open spans [lo, hi) count a
  // vertex once.
  void crossings(double v, std::vector<double>& out) {
    while (next_ < edges_.size() && edges_[next_].lo <= v) active_.push_back(next_++);
    std::size_t kept = 0;
    for (std::size_t k = 0; k < active_.size(); ++k) {
      const FrameEdges::Edge& e = edges_[active_[k]];
      if (e.hi <= v) continue;  // expired for this and every later line
      active_[kept++] = active_[k];
      if (v < e.lo) continue;
      out.push_back(e.au + (v - e.av) * (e.bu - e.au) / (e.bv - e.av));
    }
    active_.resize(kept);
  }

 private:
  const std::vector<FrameEdges::Edge>& edges_;
  std::vector<std::size_t> active_;
  std::size_t next_ = 0;
};

}  // namespace

std::vector<std::vector<Swath>> region_swaths(const Region& region, double sw, const TrackFrame& f) {
  return region_swaths(std::vector<Region>{region}, sw, f);
}

std::optional<BoxTracks> box_tracks(const std::vector<Region>& parts, double sw, const TrackFrame& f) {
  if (!(parts.size() == 1 && parts.front().as_rectangle() && (f.along.x == 0.0 || f.along.y == 0.0) &&
        (f.across.x == 0.0 || f.across.y == 0.0) && f.along.x >= 0.0 && f.along.y >= 0.0 && f.across.x >= 0.0 &&
        f.across.y >= 0.0))
    return std::nullopt;
  const Rectangle& rect = *parts.front().as_rectangle();
  BoxTracks b;
  const double extent = f.along.x > 0.0 ? rect.length_m : rect.breadth_m;
  const double leg_start = sw / 2.0;
  b.leg_end = extent - sw / 2.0 > leg_start ? extent - sw / 2.0 : extent / 2.0;
  b.first = b.leg_end > leg_start ? leg_start : b.leg_end;
  // The rectangle spans [0, side] across (its corner A at the origin).
  b.lo = 0.0;
  b.positions = track_positions(f.across.x > 0.0 ? rect.length_m : rect.breadth_m, sw);
  return b;
}

std::vector<std::vector<Swath>> region_swaths(const std::vector<Region>& parts, double sw, const TrackFrame& f) {
  double lo = dot(parts.front().outer().front(), f.across), hi = lo;
  for (const Region& part : parts)
    for (const Vec2& p : part.outer()) {
      lo = std::min(lo, dot(p, f.across));
      hi = std::max(hi, dot(p, f.across));
    }
  std::vector<std::vector<Swath>> tracks;
  std::vector<double> u, extra;
  const bool straight_box = parts.size() == 1 && parts.front().as_rectangle() &&
                            ((f.along.x == 0.0 || f.along.y == 0.0) && (f.across.x == 0.0 || f.across.y == 0.0));
  if (const auto box = box_tracks(parts, sw, f)) {
    // Every track crosses the whole rectangle: the same swaths as the
    // general loop below, without its crossing search.
    tracks.reserve(box->positions.size());
    for (double t : box->positions)
      tracks.push_back({Swath{f.point(box->first, box->lo + t), f.point(box->leg_end, box->lo + t)}});
    return tracks;
  }
  // Three sweeps: the track centre lines and the two edges of each track's
  // band, every one in increasing order across.
  const FrameEdges boundary(parts, f);
  EdgeSweep centre(boundary), below(boundary), above(boundary);
  for (double t : track_positions(hi - lo, sw)) {
    const double v = lo + t;
    u.clear();
    centre.crossings(v, u);
    std::sort(u.begin(), u.end());
    // Where the boundary reaches within the track's band (the footprint's
    // width), beyond its centre line: crossings of the band's edges and the
    // vertices inside it. A leg is extended to cover them, never past the
    // neighbouring crossing of its centre line.
    extra.clear();
    // An axis-aligned rectangle swept along its sides has no boundary to
    // reach beyond the centre line's crossings: skip the search.
    if (!straight_box) {
      below.crossings(v - sw / 2.0, extra);
      above.crossings(v + sw / 2.0, extra);
      boundary.vertices_between(v - sw / 2.0, v + sw / 2.0, extra);
    }
    std::sort(extra.begin(), extra.end());
    std::vector<Swath> track;
    for (std::size_t k = 0; k + 1 < u.size(); k += 2) {
      double a = u[k], b = u[k + 1];
      const double before = k > 0 ? u[k - 1] : -1e300, after = k + 2 < u.size() ? u[k + 2] : 1e300;
      // The furthest reach before the neighbouring crossings: the first
      // extra point past `before` and the last one short of `after`.
      if (auto it = std::upper_bound(extra.begin(), extra.end(), before); it != extra.end() && *it < a) a = *it;
      if (auto it = std::lower_bound(extra.begin(), extra.end(), after); it != extra.begin() && *(it - 1) > b)
        b = *(it - 1);
      const double leg_start = a + sw / 2.0;
      const double leg_end = b - sw / 2.0 > leg_start ? b - sw / 2.0 : (a + b) / 2.0;
      const double first = leg_end > leg_start ? leg_start : leg_end;
      track.push_back({f.point(first, v), f.point(leg_end, v)});
    }
    if (!track.empty()) tracks.push_back(std::move(track));
  }
  return tracks;
}

std::vector<std::vector<Swath>> boustrophedon_cells(const std::vector<std::vector<Swath>>& tracks,
                                                    const TrackFrame& f) {
  // A swath continues the cell of a swath of the previous track when each
  // overlaps the other and nothing else along the legs (no split or merge
  // between the two tracks: the decomposition's critical points are where
  // that fails). Both tracks are in order along, so the overlaps are found
  // by a merge.
  std::vector<std::vector<Swath>> cells;
  std::vector<std::size_t> open;  // the cell of each swath of the previous track
  const std::vector<Swath>* prev = nullptr;
  std::vector<int> prev_hits, hits;
  std::vector<std::size_t> partner;
  for (const std::vector<Swath>& track : tracks) {
    hits.assign(track.size(), 0);
    partner.assign(track.size(), 0);
    if (prev) {
      prev_hits.assign(prev->size(), 0);
      std::size_t i = 0, j = 0;
      while (i < prev->size() && j < track.size()) {
        const double p0 = dot((*prev)[i].start, f.along), p1 = dot((*prev)[i].end, f.along);
        const double s0 = dot(track[j].start, f.along), s1 = dot(track[j].end, f.along);
        if (p0 <= s1 && s0 <= p1) ++prev_hits[i], ++hits[j], partner[j] = i;
        if (p1 < s1) ++i;
        else ++j;
      }
    }
    std::vector<std::size_t> next(track.size());
    for (std::size_t k = 0; k < track.size(); ++k) {
      if (prev && hits[k] == 1 && prev_hits[partner[k]] == 1) {
        cells[open[partner[k]]].push_back(track[k]);
        next[k] = open[partner[k]];
      } else {
        cells.push_back({track[k]});
        next[k] = cells.size() - 1;
      }
    }
    open = std::move(next);
    prev = &track;
  }
  return cells;
}

std::vector<Swath> clip_segment(const std::vector<Region>& parts, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  std::vector<double> ts = {0.0, 1.0};
  auto ring_cuts = [&](const Ring& ring) {
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
      const Vec2 p = ring[i], q = ring[(i + 1) % n], e = q - p;
      const double den = d.x * e.y - d.y * e.x;
      if (den == 0.0) continue;
      const Vec2 w = p - a;
      const double t = (w.x * e.y - w.y * e.x) / den, s = (w.x * d.y - w.y * d.x) / den;
      if (t > 0.0 && t < 1.0 && s >= 0.0 && s <= 1.0) ts.push_back(t);
    }
  };
  for (const Region& r : parts) {
    ring_cuts(r.outer());
    for (const Ring& h : r.holes()) ring_cuts(h);
  }
  std::sort(ts.begin(), ts.end());
  std::vector<Swath> out;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    if (ts[i + 1] - ts[i] <= 1e-12) continue;
    const double mid = (ts[i] + ts[i + 1]) / 2.0;
    if (!parts_contain(parts, a + mid * d, 0.0)) continue;
    const Vec2 s = a + ts[i] * d, e = a + ts[i + 1] * d;
    if (!out.empty() && norm(out.back().end - s) <= 1e-9) out.back().end = e;
    else out.push_back({s, e});
  }
  return out;
}

}  // namespace sarbench
