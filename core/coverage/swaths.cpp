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

// Along-coordinates where the line across == v crosses the ring's edges.
// Half-open edge spans count a vertex once.
void crossings(const Ring& ring, const TrackFrame& f, double v, std::vector<double>& out) {
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
    const Vec2 a = ring[i], b = ring[(i + 1) % n];
    const double av = dot(a, f.across), bv = dot(b, f.across);
    if (av == bv || v < std::min(av, bv) || v >= std::max(av, bv)) continue;
    const double au = dot(a, f.along), bu = dot(b, f.along);
    out.push_back(au + (v - av) * (bu - au) / (bv - av));
  }
}

}  // namespace

std::vector<std::vector<Swath>> region_swaths(const Region& region, double sw, const TrackFrame& f) {
  return region_swaths(std::vector<Region>{region}, sw, f);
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
  if (straight_box && f.along.x >= 0.0 && f.along.y >= 0.0 && f.across.x >= 0.0 && f.across.y >= 0.0) {
    // An axis-aligned rectangle swept along a side (the thesis case): every
    // track crosses the whole rectangle, [0, extent] along it. The same
    // swaths as the general loop below, without its crossing search.
    const Rectangle& rect = *parts.front().as_rectangle();
    const double extent = f.along.x > 0.0 ? rect.length_m : rect.breadth_m;
    const double leg_start = sw / 2.0;
    const double leg_end = extent - sw / 2.0 > leg_start ? extent - sw / 2.0 : extent / 2.0;
    const double first = leg_end > leg_start ? leg_start : leg_end;
    const std::vector<double> positions = track_positions(hi - lo, sw);
    tracks.reserve(positions.size());
    for (double t : positions) tracks.push_back({Swath{f.point(first, lo + t), f.point(leg_end, lo + t)}});
    return tracks;
  }
  auto all_crossings = [&](double v, std::vector<double>& out) {
    for (const Region& part : parts) {
      crossings(part.outer(), f, v, out);
      for (const Ring& h : part.holes()) crossings(h, f, v, out);
    }
  };
  for (double t : track_positions(hi - lo, sw)) {
    const double v = lo + t;
    u.clear();
    all_crossings(v, u);
    std::sort(u.begin(), u.end());
    // Where the boundary reaches within the track's band (the footprint's
    // width), beyond its centre line: crossings of the band's edges and the
    // vertices inside it. A leg is extended to cover them, never past the
    // neighbouring crossing of its centre line.
    extra.clear();
    // An axis-aligned rectangle swept along its sides has no boundary to
    // reach beyond the centre line's crossings: skip the search.
    if (!straight_box) {
    all_crossings(v - sw / 2.0, extra);
    all_crossings(v + sw / 2.0, extra);
    for (const Region& part : parts) {
      auto vertices = [&](const Ring& ring) {
        for (const Vec2& p : ring)
          if (std::abs(dot(p, f.across) - v) < sw / 2.0) extra.push_back(dot(p, f.along));
      };
      vertices(part.outer());
      for (const Ring& h : part.holes()) vertices(h);
    }
    }
    std::vector<Swath> track;
    for (std::size_t k = 0; k + 1 < u.size(); k += 2) {
      double a = u[k], b = u[k + 1];
      const double before = k > 0 ? u[k - 1] : -1e300, after = k + 2 < u.size() ? u[k + 2] : 1e300;
      for (double x : extra) {
        if (x < a && x > before) a = x;
        if (x > b && x < after) b = x;
      }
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
  std::vector<std::vector<Swath>> cells;
  std::vector<std::size_t> open;  // cells continued by the previous track, one per swath
  for (const std::vector<Swath>& track : tracks) {
    std::vector<std::size_t> next;
    const bool same_count = track.size() == open.size();
    for (std::size_t k = 0; k < track.size(); ++k) {
      const Swath& s = track[k];
      bool continued = false;
      if (same_count) {
        const Swath& prev = cells[open[k]].back();
        const double a0 = dot(s.start, f.along), a1 = dot(s.end, f.along);
        const double b0 = dot(prev.start, f.along), b1 = dot(prev.end, f.along);
        continued = a0 <= b1 && b0 <= a1;  // the legs overlap along the track
      }
      if (continued) {
        cells[open[k]].push_back(s);
        next.push_back(open[k]);
      } else {
        cells.push_back({s});
        next.push_back(cells.size() - 1);
      }
    }
    open = std::move(next);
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
