#include "core/planners/search_tree.hpp"

#include <algorithm>

namespace sarbench {

SearchTree::SearchTree(Vec3 root) {
  index_.insert(root);
  parents_.push_back(0);
}

std::size_t SearchTree::add(Vec3 p, std::size_t parent) {
  parents_.push_back(parent);
  return index_.insert(p);
}

std::vector<Vec3> SearchTree::path_to(std::size_t node) const {
  std::vector<Vec3> path;
  for (;;) {
    path.push_back(point(node));
    if (node == 0) break;
    node = parents_[node];
  }
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<std::pair<Vec3, Vec3>> SearchTree::edges() const {
  std::vector<std::pair<Vec3, Vec3>> out;
  out.reserve(size() > 0 ? size() - 1 : 0);
  for (std::size_t i = 1; i < size(); ++i) out.emplace_back(point(parents_[i]), point(i));
  return out;
}

}  // namespace sarbench
