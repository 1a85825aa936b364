#include "core/coverage/zone_contours.hpp"

#include <algorithm>
#include <cmath>

#include "core/coverage/route.hpp"
#include "core/coverage/swaths.hpp"
#include "core/region/region.hpp"

namespace sarbench {

namespace {

std::vector<std::vector<Vec2>> contour_runs(const SearchArea& area, double sw) {
  const std::vector<Region> seen = grown_outside(area.searchable, sw / 2.0, area.keep_out);
  // The pieces of every contour that still see the area, as polylines.
  std::vector<std::vector<Vec2>> pieces;
  for (const Ring& zone : area.keep_out) {
    const Ring contour = inflate_ring(zone, sw / 2.0);
    const std::size_t first_piece = pieces.size();
    std::vector<Vec2> run;
    for (std::size_t i = 0; i < contour.size(); ++i) {
      const Vec2 a = contour[i], b = contour[(i + 1) % contour.size()];
      for (const Swath& s : clip_segment(seen, a, b)) {
        if (!run.empty() && norm(run.back() - s.start) <= 1e-6) {
          run.push_back(s.end);
        } else {
          if (run.size() >= 2) pieces.push_back(run);
          run = {s.start, s.end};
        }
      }
    }
    if (run.size() < 2) continue;
    // The last run ends where the first began (the contour's first vertex):
    // one piece across that vertex.
    if (pieces.size() > first_piece && norm(run.back() - pieces[first_piece].front()) <= 1e-6) {
      run.insert(run.end(), pieces[first_piece].begin() + 1, pieces[first_piece].end());
      pieces[first_piece] = std::move(run);
    } else {
      pieces.push_back(std::move(run));
    }
  }
  return pieces;
}

// Nearest end first, from where the path ends.
std::vector<std::vector<Vec2>> nearest_first(std::vector<std::vector<Vec2>> pieces, std::optional<Vec2> from) {
  std::vector<std::vector<Vec2>> out;
  std::vector<bool> done(pieces.size(), false);
  for (std::size_t n = 0; n < pieces.size(); ++n) {
    const Vec2 here = out.empty() ? (from ? *from : pieces.front().front()) : out.back().back();
    std::size_t best = 0;
    bool reverse = false;
    double best_d = -1.0;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      if (done[k]) continue;
      for (bool rev : {false, true}) {
        const Vec2 end = rev ? pieces[k].back() : pieces[k].front();
        const double d = norm(end - here);
        if (best_d < 0.0 || d < best_d) best = k, reverse = rev, best_d = d;
      }
    }
    done[best] = true;
    std::vector<Vec2> piece = pieces[best];
    if (reverse) std::reverse(piece.begin(), piece.end());
    out.push_back(std::move(piece));
  }
  return out;
}

bool in_quad(const std::array<Vec2, 4>& q, Vec2 p) {
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec2 a = q[i], b = q[(i + 1) % 4];
    if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) < 0.0) return false;
  }
  return true;
}

// The sub-polyline of `line` between arc lengths s0 and s1.
std::vector<Vec2> stretch(const std::vector<Vec2>& line, double s0, double s1, double snap) {
  std::vector<Vec2> out;
  double at = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Vec2 a = line[i - 1], b = line[i];
    const double len = norm(b - a), next = at + len;
    if (next >= s0 && at <= s1 && len > 0.0) {
      const Vec2 p = a + (std::max(s0, at) - at) / len * (b - a);
      const Vec2 q = a + (std::min(s1, next) - at) / len * (b - a);
      if (out.empty() || norm(out.back() - p) > 1e-9) out.push_back(p);
      if (norm(out.back() - q) > 1e-9) out.push_back(q);
    }
    at = next;
  }
  // No stub of a segment at either end (a turn after a few centimetres):
  // an end within `snap` of the next vertex starts or stops there.
  if (out.size() >= 3 && norm(out[1] - out[0]) < snap) out.erase(out.begin());
  if (out.size() >= 3 && norm(out[out.size() - 1] - out[out.size() - 2]) < snap) out.pop_back();
  return out;
}

}  // namespace

std::vector<std::vector<Vec2>> zone_contour_pieces(const SearchArea& area, double sw, std::optional<Vec2> from) {
  if (area.keep_out.empty()) return {};
  return nearest_first(contour_runs(area, sw), from);
}

std::vector<std::vector<Vec2>> zone_contour_pieces(const SearchArea& area, double sw, std::optional<Vec2> from,
                                                   const std::vector<std::array<Vec2, 4>>& seen) {
  if (area.keep_out.empty()) return {};
  struct Quad {
    std::array<Vec2, 4> q;
    Box2 box;
  };
  std::vector<Quad> quads;
  quads.reserve(seen.size());
  for (const auto& q : seen) {
    Box2 b{q[0], q[0]};
    for (const Vec2& p : q)
      b.min.x = std::min(b.min.x, p.x), b.min.y = std::min(b.min.y, p.y), b.max.x = std::max(b.max.x, p.x),
      b.max.y = std::max(b.max.y, p.y);
    quads.push_back({q, b});
  }
  auto unseen = [&](Vec2 p) {
    if (!parts_contain(area.searchable, p, 0.0)) return false;
    for (const Quad& q : quads)
      if (p.x >= q.box.min.x && p.x <= q.box.max.x && p.y >= q.box.min.y && p.y <= q.box.max.y && in_quad(q.q, p))
        return false;
    return true;
  };
  auto inside_zone = [&](Vec2 p) {
    for (const Ring& z : area.keep_out)
      if (ring_contains(z, p)) return true;
    return false;
  };
  const double step = sw / 8.0;
  // Unseen searchable ground beside the zones: probed along each zone's
  // ring and along each contour, every eighth of a sweep, at depths across
  // the strip between them (and as far again beyond the contour).
  std::vector<Vec2> unseen_points;
  auto probe_line = [&](const std::vector<Vec2>& line, bool closed, double zone_off, std::initializer_list<double> depths) {
    const std::size_t m = closed ? line.size() : line.size() - 1;
    for (std::size_t i = 0; i < m; ++i) {
      const Vec2 a = line[i], b = line[(i + 1) % line.size()];
      const double len = norm(b - a);
      if (len <= 0.0) continue;
      const Vec2 d = (1.0 / len) * (b - a);
      // Toward the zone: the side whose point `zone_off` sweeps off lies in
      // a zone; the depths are taken toward it.
      Vec2 n{-d.y, d.x};
      if (!inside_zone(0.5 * (a + b) + zone_off * sw * n)) n = -1.0 * n;
      const int k = std::max(1, static_cast<int>(std::ceil(len / step)));
      for (int j = 0; j <= k; ++j) {
        const Vec2 c = a + (len * j / k) * d;
        for (double depth : depths)
          if (const Vec2 p = c + depth * sw * n; unseen(p)) unseen_points.push_back(p);
      }
    }
  };
  const std::vector<std::vector<Vec2>> runs = contour_runs(area, sw);
  for (const Ring& z : area.keep_out) probe_line(z, true, 0.01, {-0.01, -0.125, -0.25, -0.375, -0.5});
  for (const std::vector<Vec2>& run : runs) probe_line(run, false, 0.52, {0.49, 0.375, 0.25, 0.125, 0.0, -0.125, -0.25, -0.375, -0.49});
  std::vector<std::vector<Vec2>> pieces;
  if (unseen_points.empty()) return pieces;
  for (const std::vector<Vec2>& run : runs) {
    // Arc lengths along the run within half a sweep of unseen ground.
    std::vector<double> needed;
    double at = 0.0;
    for (std::size_t i = 1; i < run.size(); ++i) {
      const Vec2 a = run[i - 1], b = run[i];
      const double len = norm(b - a);
      if (len <= 0.0) continue;
      const int k = std::max(1, static_cast<int>(std::ceil(len / step)));
      for (int j = 0; j <= k; ++j) {
        const Vec2 c = a + (len * j / k) / len * (b - a);
        for (const Vec2& p : unseen_points)
          if (norm(p - c) <= 0.5 * sw) {
            needed.push_back(at + len * j / k);
            break;
          }
      }
      at += len;
    }
    // Stretches round the needed points, half a sweep past each (the
    // footprint's reach along the contour) and merged where they meet.
    const double pad = sw / 2.0 + step;
    for (std::size_t i = 0; i < needed.size();) {
      double s0 = std::max(0.0, needed[i] - pad), s1 = needed[i] + pad;
      std::size_t j = i + 1;
      while (j < needed.size() && needed[j] - pad <= s1) s1 = needed[j++] + pad;
      std::vector<Vec2> piece = stretch(run, s0 - step, std::min(s1 + step, at), step);
      if (piece.size() >= 2) pieces.push_back(std::move(piece));
      i = j;
    }
  }
  return nearest_first(std::move(pieces), from);
}

void append_zone_contours(Waypoints& path, const SearchArea& area, double sw, double altitude) {
  const std::optional<Vec2> from = path.empty() ? std::nullopt : std::optional<Vec2>(xy(path.back()));
  for (const std::vector<Vec2>& piece : zone_contour_pieces(area, sw, from))
    for (const Vec2& p : piece) append_waypoint(path, {p.x, p.y, altitude});
}

}  // namespace sarbench
