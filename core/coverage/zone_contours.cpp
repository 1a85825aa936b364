#include "core/coverage/zone_contours.hpp"

#include <algorithm>

#include "core/coverage/route.hpp"
#include "core/coverage/swaths.hpp"

namespace sarbench {

std::vector<std::vector<Vec2>> zone_contour_pieces(const SearchArea& area, double sw, std::optional<Vec2> from) {
  if (area.keep_out.empty()) return {};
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
  // Nearest end first, from where the path ends.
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

void append_zone_contours(Waypoints& path, const SearchArea& area, double sw, double altitude) {
  const std::optional<Vec2> from = path.empty() ? std::nullopt : std::optional<Vec2>(xy(path.back()));
  for (const std::vector<Vec2>& piece : zone_contour_pieces(area, sw, from))
    for (const Vec2& p : piece) append_waypoint(path, {p.x, p.y, altitude});
}

}  // namespace sarbench
