#include "core/terrain/contour_lines.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace sarbench {

CellWindow whole_grid(const TerrainGrid& grid) { return {0, 0, grid.rows(), grid.cols()}; }

CellWindow cells_within(const TerrainGrid& grid, Vec2 lo, Vec2 hi, std::size_t margin) {
  const GridPlacement& p = grid.placement();
  double c_lo = INFINITY, c_hi = -INFINITY, r_lo = INFINITY, r_hi = -INFINITY;
  for (const Vec2 q : {lo, hi, Vec2{lo.x, hi.y}, Vec2{hi.x, lo.y}}) {
    const double c = p.c0 + p.cx * q.x + p.cy * q.y, r = p.r0 + p.rx * q.x + p.ry * q.y;
    c_lo = std::min(c_lo, c), c_hi = std::max(c_hi, c), r_lo = std::min(r_lo, r), r_hi = std::max(r_hi, r);
  }
  const double m = static_cast<double>(margin);
  auto clamp_to = [](double v, std::size_t n) {
    return static_cast<std::size_t>(std::clamp(v, 0.0, static_cast<double>(n)));
  };
  CellWindow w;
  w.col0 = clamp_to(std::floor(c_lo - m), grid.cols());
  w.cols = std::max(w.col0, clamp_to(std::ceil(c_hi + m) + 1.0, grid.cols())) - w.col0;
  w.row0 = clamp_to(std::floor(r_lo - m), grid.rows());
  w.rows = std::max(w.row0, clamp_to(std::ceil(r_hi + m) + 1.0, grid.rows())) - w.row0;
  return w;
}

std::vector<std::vector<Vec2>> contour_lines(const TerrainGrid& grid, double level, const CellWindow& w) {
  const std::size_t cols = grid.cols();
  // A crossing is named by the side it lies on: 2 (r cols + c) for the
  // side from centre (r, c) to (r, c + 1), + 1 for the one to (r + 1, c).
  auto side = [&](std::size_t r, std::size_t c, bool down) { return 2 * (r * cols + c) + (down ? 1 : 0); };
  auto point_on = [&](std::size_t id) {
    const std::size_t cell = id / 2, r = cell / cols, c = cell % cols;
    const bool down = id % 2 == 1;
    const double a = grid.at(r, c), b = down ? grid.at(r + 1, c) : grid.at(r, c + 1);
    const double t = (level - a) / (b - a);
    return down ? grid.placement().local(static_cast<double>(c), static_cast<double>(r) + t)
                : grid.placement().local(static_cast<double>(c) + t, static_cast<double>(r));
  };
  std::vector<std::array<std::size_t, 2>> pieces;
  for (std::size_t r = w.row0; r + 1 < w.row1(); ++r)
    for (std::size_t c = w.col0; c + 1 < w.col1(); ++c) {
      // Corners counter-clockwise in index space: (r, c), (r, c+1), (r+1, c+1), (r+1, c).
      const double z[4] = {grid.at(r, c), grid.at(r, c + 1), grid.at(r + 1, c + 1), grid.at(r + 1, c)};
      if (std::isnan(z[0]) || std::isnan(z[1]) || std::isnan(z[2]) || std::isnan(z[3])) continue;
      const int mask = (z[0] >= level ? 1 : 0) | (z[1] >= level ? 2 : 0) | (z[2] >= level ? 4 : 0) | (z[3] >= level ? 8 : 0);
      if (mask == 0 || mask == 15) continue;
      // Sides: 0 top (0-1), 1 right (1-2), 2 bottom (3-2), 3 left (0-3).
      const std::size_t s[4] = {side(r, c, false), side(r, c + 1, true), side(r + 1, c, false), side(r, c, true)};
      auto add = [&](int a, int b) { pieces.push_back({s[a], s[b]}); };
      const bool centre_above = (z[0] + z[1] + z[2] + z[3]) / 4.0 >= level;
      switch (mask) {
        case 1: case 14: add(3, 0); break;
        case 2: case 13: add(0, 1); break;
        case 4: case 11: add(1, 2); break;
        case 8: case 7: add(2, 3); break;
        case 3: case 12: add(3, 1); break;
        case 6: case 9: add(0, 2); break;
        case 5:  // corners 0 and 2 above: joined through the centre when it is
          if (centre_above) add(3, 2), add(0, 1); else add(3, 0), add(1, 2);
          break;
        case 10:
          if (centre_above) add(0, 3), add(1, 2); else add(0, 1), add(2, 3);
          break;
        default: break;
      }
    }
  // Join the pieces through their shared crossings (each lies on at most two).
  std::unordered_map<std::size_t, std::array<std::size_t, 2>> at;
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  for (std::size_t i = 0; i < pieces.size(); ++i)
    for (const std::size_t id : pieces[i]) {
      auto [it, fresh] = at.try_emplace(id, std::array<std::size_t, 2>{none, none});
      it->second[it->second[0] == none ? 0 : 1] = i;
    }
  std::vector<bool> used(pieces.size(), false);
  auto other_piece = [&](std::size_t id, std::size_t from) {
    const auto& p = at.at(id);
    return p[0] == from ? p[1] : p[0];
  };
  std::vector<std::vector<Vec2>> lines;
  auto walk = [&](std::size_t start, std::size_t first_id) {
    std::vector<std::size_t> ids = {first_id};
    std::size_t piece = start, id = first_id;
    while (piece != none && !used[piece]) {
      used[piece] = true;
      id = pieces[piece][0] == id ? pieces[piece][1] : pieces[piece][0];
      ids.push_back(id);
      piece = other_piece(id, piece);
    }
    std::vector<Vec2> line;
    line.reserve(ids.size());
    for (const std::size_t i : ids) line.push_back(point_on(i));
    lines.push_back(std::move(line));
  };
  // Open lines from their ends first, then the closed rings.
  for (std::size_t i = 0; i < pieces.size(); ++i)
    for (const std::size_t id : pieces[i])
      if (!used[i] && other_piece(id, i) == none) walk(i, id);
  for (std::size_t i = 0; i < pieces.size(); ++i)
    if (!used[i]) walk(i, pieces[i][0]);
  return lines;
}

double contour_interval(double lo, double hi, int target) {
  const double range = hi - lo;
  if (!(range > 0.0)) return 1.0;
  const double raw = range / std::max(1, target);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

}  // namespace sarbench
