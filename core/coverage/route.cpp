#include "core/coverage/route.hpp"

#include <algorithm>

namespace sarbench {

void append_waypoint(Waypoints& out, Vec3 p, double eps) {
  if (!out.empty() && distance(out.back(), p) <= eps) return;
  out.push_back(p);
}

Waypoints boustrophedon_route(const std::vector<std::vector<Swath>>& tracks, double altitude) {
  Waypoints out;
  out.reserve(tracks.size() * 2);
  bool forward = true;
  for (const std::vector<Swath>& track : tracks) {
    for (std::size_t k = 0; k < track.size(); ++k) {
      const Swath& s = track[forward ? k : track.size() - 1 - k];
      const Vec2 a = forward ? s.start : s.end, b = forward ? s.end : s.start;
      append_waypoint(out, {a.x, a.y, altitude});
      append_waypoint(out, {b.x, b.y, altitude});
    }
    forward = !forward;
  }
  return out;
}

Waypoints cell_route(const std::vector<std::vector<Swath>>& cells, double altitude) {
  Waypoints out;
  std::vector<bool> done(cells.size(), false);
  Vec2 here{};
  for (std::size_t visited = 0; visited < cells.size(); ++visited) {
    // Entries: (cell, from its last swath?, starting at the swath's end?).
    std::size_t best = cells.size();
    bool reverse_cells = false, from_end = false;
    double best_d = 0.0;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (done[c]) continue;
      if (visited == 0) {  // the first cell is flown from its first swath's start
        best = c;
        break;
      }
      for (bool last : {false, true})
        for (bool end : {false, true}) {
          const Swath& s = last ? cells[c].back() : cells[c].front();
          const double d = norm((end ? s.end : s.start) - here);
          if (best == cells.size() || d < best_d) {
            best = c, reverse_cells = last, from_end = end, best_d = d;
          }
        }
    }
    done[best] = true;
    std::vector<Swath> cell = cells[best];
    if (reverse_cells) std::reverse(cell.begin(), cell.end());
    bool forward = !from_end;
    for (const Swath& s : cell) {
      const Vec2 a = forward ? s.start : s.end, b = forward ? s.end : s.start;
      append_waypoint(out, {a.x, a.y, altitude});
      append_waypoint(out, {b.x, b.y, altitude});
      forward = !forward;
    }
    here = xy(out.back());
  }
  return out;
}

}  // namespace sarbench
