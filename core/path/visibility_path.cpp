#include "core/path/visibility_path.hpp"

#include <algorithm>
#include <limits>
#include <queue>

namespace sarbench {

std::optional<std::vector<Vec2>> visibility_path(const std::vector<Vec2>& nodes,
                                                 const std::function<bool(Vec2, Vec2)>& sees) {
  const std::size_t n = nodes.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> prev(n, n);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[0] = 0.0;
  queue.push({0.0, 0});
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    if (u == 1) break;
    for (std::size_t v = 1; v < n; ++v) {
      if (v == u) continue;
      const double nd = d + norm(nodes[v] - nodes[u]);
      if (nd >= dist[v] || !sees(nodes[u], nodes[v])) continue;
      dist[v] = nd;
      prev[v] = u;
      queue.push({nd, v});
    }
  }
  if (n < 2 || prev[1] == n) return std::nullopt;
  std::vector<Vec2> corners;
  for (std::size_t v = prev[1]; v != 0; v = prev[v]) corners.push_back(nodes[v]);
  std::reverse(corners.begin(), corners.end());
  return corners;
}

}  // namespace sarbench
