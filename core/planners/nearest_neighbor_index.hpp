#pragma once
// Exact nearest-neighbour search over a growing point set, for tree planners.
//
// A bucket kd-tree with midpoint splits (a "PR kd-tree"): each cell splits at
// the middle of its longest side when its bucket overflows. Cells depend on
// space, not on insertion order, so the tree stays shallow when points
// arrive in spatial order, as they do along a random walk; insertion is one
// descent, with no rebuilds. The root cell grows (doubling along one axis)
// to take in points outside it. Queries use Arya-Mount incremental distance
// bounds to skip cells out of reach.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/geometry/vec.hpp"

namespace sarbench {

class NearestNeighborIndex {
 public:
  // Adds a point; its id is the number of points added before it.
  std::size_t insert(Vec3 p);

  // Id of the point nearest to q (Euclidean); among equally near points the
  // smallest id. Precondition: size() > 0.
  std::size_t nearest(Vec3 q) const;

  // The ids of the min(k, size()) points nearest to q, nearest first (ties
  // by smaller id), into `out` (cleared first). Exact.
  void k_nearest(Vec3 q, std::size_t k, std::vector<std::size_t>& out) const;

  std::size_t size() const { return points_.size(); }
  Vec3 point(std::size_t id) const { return points_[id]; }
  void clear();

 private:
  static constexpr std::size_t kBucket = 8;
  static constexpr std::uint32_t kNoLeaf = 0xFFFFFFFFu;

  struct Entry {
    double x[3];
    std::uint32_t id;
  };
  // An inner node splits its cell at `split` along `dim` (left: < split);
  // a leaf node points at its bucket.
  struct Node {
    double split = 0.0;
    std::uint32_t child[2] = {0, 0};
    std::uint32_t leaf = kNoLeaf;
    std::uint8_t dim = 0;
  };
  struct Best {
    double d2;
    std::uint32_t id;
  };

  std::uint32_t new_leaf();
  void add_to_bucket(std::uint32_t bucket, const Entry& e);
  void grow_root_to(const double* p);
  void split_overfull(std::uint32_t node, double* lo, double* hi);
  // One traversal for both queries: `Keep` holds what is found so far
  // (bound(), offer(d2, id)).
  struct KeepNearest;
  struct KeepK;
  template <class Keep>
  void search(std::uint32_t node, double rd, double* off, const double* q, Keep& keep) const;
  template <class Keep>
  void search_from_root(Vec3 q, Keep& keep) const;

  // Bucket b holds bucket_size_[b] entries at pool_[b * kBucket ...]; a cell
  // too small to split (coincident points) spills into overflow_.
  struct Overflow {
    std::uint32_t bucket;
    std::vector<Entry> entries;
  };
  std::vector<Entry>* overflow_of(std::uint32_t bucket);

  std::vector<Vec3> points_;
  std::vector<Node> nodes_;
  std::vector<Entry> pool_;
  std::vector<std::uint32_t> bucket_size_;
  std::vector<Overflow> overflow_;
  mutable std::vector<Best> heap_;  // k_nearest's scratch
  std::uint32_t root_ = 0;
  double root_lo_[3] = {0, 0, 0};
  double root_hi_[3] = {0, 0, 0};
};

}  // namespace sarbench
