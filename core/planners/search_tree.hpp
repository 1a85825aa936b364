#pragma once
// A rooted tree of points with exact nearest-node lookup, shared by our tree
// planners.
#include <cstddef>
#include <utility>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/planners/nearest_neighbor_index.hpp"

namespace sarbench {

class SearchTree {
 public:
  explicit SearchTree(Vec3 root);

  // Adds a node under parent and returns its index (the root is 0).
  std::size_t add(Vec3 p, std::size_t parent);
  std::size_t nearest(Vec3 q) const { return index_.nearest(q); }
  void k_nearest(Vec3 q, std::size_t k, std::vector<std::size_t>& out) const { index_.k_nearest(q, k, out); }
  // Rewiring (RRT*): node hangs under a new parent. Not the root.
  void set_parent(std::size_t node, std::size_t parent) { parents_[node] = parent; }

  Vec3 point(std::size_t node) const { return index_.point(node); }
  std::size_t parent(std::size_t node) const { return parents_[node]; }
  std::size_t size() const { return parents_.size(); }

  // Points from the root to node, inclusive.
  std::vector<Vec3> path_to(std::size_t node) const;
  // (parent, child) for every node but the root, in insertion order.
  std::vector<std::pair<Vec3, Vec3>> edges() const;

 private:
  NearestNeighborIndex index_;
  std::vector<std::size_t> parents_;
};

}  // namespace sarbench
