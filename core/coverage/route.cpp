#include "core/coverage/route.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

namespace sarbench {

std::vector<Swath> boustrophedon_order(const std::vector<std::vector<Swath>>& tracks) {
  std::vector<Swath> out;
  out.reserve(tracks.size());
  bool forward = true;
  for (const std::vector<Swath>& track : tracks) {
    for (std::size_t k = 0; k < track.size(); ++k) {
      const Swath& s = track[forward ? k : track.size() - 1 - k];
      out.push_back(forward ? s : Swath{s.end, s.start});
    }
    forward = !forward;
  }
  return out;
}

namespace {

// The entries of unvisited cells (first or last swath, either end) in a
// uniform grid, for the nearest one to a point: rings of grid squares
// around it, outwards, until no nearer entry can lie beyond. Ties go to
// the lowest (cell, last swath, end), the order a scan over all would give.
class EntryGrid {
 public:
  struct Entry {
    Vec2 at;
    std::size_t cell;
    bool last, end;
  };

  explicit EntryGrid(const std::vector<std::vector<Swath>>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c)
      for (bool last : {false, true})
        for (bool end : {false, true}) {
          const Swath& s = last ? cells[c].back() : cells[c].front();
          entries_.push_back({end ? s.end : s.start, c, last, end});
        }
    box_ = Box2{entries_.front().at, entries_.front().at};
    for (const Entry& e : entries_) {
      box_.min = {std::min(box_.min.x, e.at.x), std::min(box_.min.y, e.at.y)};
      box_.max = {std::max(box_.max.x, e.at.x), std::max(box_.max.y, e.at.y)};
    }
    // About two cells a grid square.
    side_ = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(cells.size()) / 2.0)));
    cw_ = std::max(box_.width(), 1e-9) / side_, ch_ = std::max(box_.height(), 1e-9) / side_;
    squares_.resize(static_cast<std::size_t>(side_) * side_);
    for (std::size_t i = 0; i < entries_.size(); ++i) squares_[square_of(entries_[i].at)].push_back(i);
    done_.assign(cells.size(), false);
  }

  // A visited cell's entries leave their squares, so that later searches
  // do not step over them.
  void visit(std::size_t cell) {
    done_[cell] = true;
    for (std::size_t i = 4 * cell; i < 4 * cell + 4; ++i) {
      auto& sq = squares_[square_of(entries_[i].at)];
      sq.erase(std::find(sq.begin(), sq.end(), i));
    }
  }

  std::optional<Entry> nearest(Vec2 p) const {
    const int px = clamp_index((p.x - box_.min.x) / cw_), py = clamp_index((p.y - box_.min.y) / ch_);
    std::optional<Entry> best;
    double best_d = 0.0;
    for (int r = 0; r < side_; ++r) {
      // Everything beyond ring r is at least this far from p.
      if (best && r > 0) {
        const double reach = (r - 1) * std::min(cw_, ch_) + edge_gap(p, px, py);
        if (reach * reach > best_d) break;
      }
      for (int gy = py - r; gy <= py + r; ++gy)
        for (int gx = px - r; gx <= px + r; ++gx) {
          if (std::max(std::abs(gx - px), std::abs(gy - py)) != r) continue;  // the ring only
          if (gx < 0 || gy < 0 || gx >= side_ || gy >= side_) continue;
          for (std::size_t i : squares_[static_cast<std::size_t>(gy) * side_ + gx]) {
            const Entry& e = entries_[i];
            const Vec2 g = e.at - p;
            const double d = dot(g, g);  // squared: the same order, without a hypot
            if (!best || d < best_d || (d == best_d && key(e) < key(*best))) best = e, best_d = d;
          }
        }
    }
    return best;
  }

 private:
  static std::tuple<std::size_t, bool, bool> key(const Entry& e) { return {e.cell, e.last, e.end}; }
  int clamp_index(double v) const { return std::clamp(static_cast<int>(std::floor(v)), 0, side_ - 1); }
  std::size_t square_of(Vec2 p) const {
    return static_cast<std::size_t>(clamp_index((p.y - box_.min.y) / ch_)) * side_ +
           clamp_index((p.x - box_.min.x) / cw_);
  }
  // Distance from p to the border of its own grid square (0 when outside
  // the grid): how far ring 1 is at least.
  double edge_gap(Vec2 p, int px, int py) const {
    const double x0 = box_.min.x + px * cw_, y0 = box_.min.y + py * ch_;
    const double g = std::min({p.x - x0, x0 + cw_ - p.x, p.y - y0, y0 + ch_ - p.y});
    return std::max(g, 0.0);
  }

  std::vector<Entry> entries_;
  Box2 box_;
  int side_ = 1;
  double cw_ = 1.0, ch_ = 1.0;
  std::vector<std::vector<std::size_t>> squares_;
  std::vector<bool> done_;
};

}  // namespace

std::vector<Swath> cell_order(const std::vector<std::vector<Swath>>& cells) {
  std::vector<Swath> out;
  if (cells.empty()) return out;
  EntryGrid grid(cells);
  auto fly = [&](std::size_t c, bool reverse_cells, bool from_end) {
    grid.visit(c);
    std::vector<Swath> cell = cells[c];
    if (reverse_cells) std::reverse(cell.begin(), cell.end());
    bool forward = !from_end;
    for (const Swath& s : cell) {
      out.push_back(forward ? s : Swath{s.end, s.start});
      forward = !forward;
    }
  };
  fly(0, false, false);  // the first cell from its first swath's start
  for (std::size_t visited = 1; visited < cells.size(); ++visited) {
    const auto e = grid.nearest(out.back().end);
    fly(e->cell, e->last, e->end);
  }
  return out;
}

}  // namespace sarbench
