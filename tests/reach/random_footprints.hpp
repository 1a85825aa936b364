#pragma once
// Random rectilinear building footprints for the property tests: a
// connected set of cells of an uneven grid (random column widths and row
// depths), traced into its outer ring and the rings of any enclosed
// courtyards. L, U, T, stairs and courtyards all come out of it.
#include <algorithm>
#include <map>
#include <utility>
#include <vector>

#include "core/random/rng.hpp"
#include "core/region/region.hpp"

namespace sarbench::test {

// Cells of an n x n grid over [x0, x0 + size] x [y0, y0 + size]: grown from
// one cell by random 4-neighbours up to `cells`, redrawn while two cells
// meet at a corner only (the outline would touch itself there).
inline std::vector<Ring> random_rectilinear_footprint(Rng& rng, Vec2 origin, double size, int n, int cells) {
  std::vector<double> xs(static_cast<std::size_t>(n) + 1), ys(static_cast<std::size_t>(n) + 1);
  auto cuts = [&](std::vector<double>& v, double o) {
    std::vector<double> w(static_cast<std::size_t>(n));
    double sum = 0.0;
    for (double& x : w) sum += (x = rng.uniform(0.3, 1.0));
    v[0] = o;
    for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i) + 1] = v[static_cast<std::size_t>(i)] + size * w[static_cast<std::size_t>(i)] / sum;
  };
  cuts(xs, origin.x);
  cuts(ys, origin.y);
  for (;;) {
    std::vector<std::vector<bool>> on(static_cast<std::size_t>(n), std::vector<bool>(static_cast<std::size_t>(n), false));
    auto at = [&](int i, int j) { return i >= 0 && j >= 0 && i < n && j < n && on[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]; };
    std::vector<std::pair<int, int>> grown = {{static_cast<int>(rng.below(static_cast<std::uint64_t>(n))),
                                               static_cast<int>(rng.below(static_cast<std::uint64_t>(n)))}};
    on[static_cast<std::size_t>(grown[0].first)][static_cast<std::size_t>(grown[0].second)] = true;
    for (int tries = 0; static_cast<int>(grown.size()) < cells && tries < 1000; ++tries) {
      const auto [i, j] = grown[rng.below(grown.size())];
      const int d = static_cast<int>(rng.below(4));
      const int ni = i + (d == 0) - (d == 1), nj = j + (d == 2) - (d == 3);
      if (ni < 0 || nj < 0 || ni >= n || nj >= n || at(ni, nj)) continue;
      on[static_cast<std::size_t>(ni)][static_cast<std::size_t>(nj)] = true;
      grown.push_back({ni, nj});
    }
    bool pinched = false;
    for (int i = -1; i < n; ++i)
      for (int j = -1; j < n; ++j)
        if ((at(i, j) && at(i + 1, j + 1) && !at(i + 1, j) && !at(i, j + 1)) ||
            (!at(i, j) && !at(i + 1, j + 1) && at(i + 1, j) && at(i, j + 1)))
          pinched = true;
    if (pinched) continue;
    // Boundary edges, each cell's counter-clockwise where its neighbour is
    // empty, keyed by their start on the grid's vertex lattice.
    std::map<std::pair<int, int>, std::pair<int, int>> next;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (!at(i, j)) continue;
        if (!at(i, j - 1)) next[{i, j}] = {i + 1, j};
        if (!at(i + 1, j)) next[{i + 1, j}] = {i + 1, j + 1};
        if (!at(i, j + 1)) next[{i + 1, j + 1}] = {i, j + 1};
        if (!at(i - 1, j)) next[{i, j + 1}] = {i, j};
      }
    std::vector<Ring> rings;
    while (!next.empty()) {
      std::vector<std::pair<int, int>> loop;
      std::pair<int, int> v = next.begin()->first;
      while (next.count(v)) {
        loop.push_back(v);
        const auto w = next[v];
        next.erase(v);
        v = w;
      }
      Ring ring;
      const std::size_t m = loop.size();
      for (std::size_t k = 0; k < m; ++k) {
        const auto a = loop[(k + m - 1) % m], b = loop[k], c = loop[(k + 1) % m];
        const bool straight = (a.first == b.first && b.first == c.first) || (a.second == b.second && b.second == c.second);
        if (!straight) ring.push_back({xs[static_cast<std::size_t>(b.first)], ys[static_cast<std::size_t>(b.second)]});
      }
      rings.push_back(std::move(ring));
    }
    // The outer ring (counter-clockwise) first, courtyards after it.
    std::stable_sort(rings.begin(), rings.end(), [](const Ring& a, const Ring& b) { return signed_area(a) > signed_area(b); });
    return rings;
  }
}

}  // namespace sarbench::test
