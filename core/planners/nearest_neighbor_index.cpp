#include "core/planners/nearest_neighbor_index.hpp"

#include <algorithm>
#include <limits>

namespace sarbench {

namespace {

inline bool better(double d2, std::uint32_t id, double best_d2, std::uint32_t best_id) {
  return d2 < best_d2 || (d2 == best_d2 && id < best_id);
}

}  // namespace

void NearestNeighborIndex::clear() {
  points_.clear();
  nodes_.clear();
  pool_.clear();
  bucket_size_.clear();
  overflow_.clear();
  root_ = 0;
}

std::uint32_t NearestNeighborIndex::new_leaf() {
  Node n;
  n.leaf = static_cast<std::uint32_t>(bucket_size_.size());
  bucket_size_.push_back(0);
  pool_.resize(pool_.size() + kBucket);
  nodes_.push_back(n);
  return static_cast<std::uint32_t>(nodes_.size() - 1);
}

std::vector<NearestNeighborIndex::Entry>* NearestNeighborIndex::overflow_of(std::uint32_t bucket) {
  for (Overflow& o : overflow_)
    if (o.bucket == bucket) return &o.entries;
  return nullptr;
}

void NearestNeighborIndex::add_to_bucket(std::uint32_t bucket, const Entry& e) {
  std::uint32_t& size = bucket_size_[bucket];
  if (size < kBucket) {
    pool_[bucket * kBucket + size++] = e;
    return;
  }
  ++size;
  if (auto* spill = overflow_of(bucket)) {
    spill->push_back(e);
  } else {
    overflow_.push_back({bucket, {e}});
  }
}

// Doubles the root cell along an axis where p lies outside, towards p, until
// p is inside: the old root becomes one half of the new root.
void NearestNeighborIndex::grow_root_to(const double* p) {
  for (int d = 0; d < 3; ++d) {
    while (p[d] < root_lo_[d] || p[d] > root_hi_[d]) {
      const double width = root_hi_[d] - root_lo_[d];
      const std::uint32_t empty = new_leaf();
      Node n;
      n.dim = static_cast<std::uint8_t>(d);
      if (p[d] < root_lo_[d]) {
        n.split = root_lo_[d];
        n.child[0] = empty;
        n.child[1] = root_;
        root_lo_[d] -= width;
      } else {
        n.split = root_hi_[d];
        n.child[0] = root_;
        n.child[1] = empty;
        root_hi_[d] += width;
      }
      nodes_.push_back(n);
      root_ = static_cast<std::uint32_t>(nodes_.size() - 1);
    }
  }
}

// Splits an overflowing leaf at the middle of its cell's longest side,
// repeating on a child that is still overfull. A cell too small to split
// (coincident points) keeps its spill list.
void NearestNeighborIndex::split_overfull(std::uint32_t node, double* lo, double* hi) {
  while (bucket_size_[nodes_[node].leaf] > kBucket) {
    int dim = 0;
    for (int d = 1; d < 3; ++d)
      if (hi[d] - lo[d] > hi[dim] - lo[dim]) dim = d;
    const double split = 0.5 * (lo[dim] + hi[dim]);
    if (!(split > lo[dim] && split < hi[dim])) return;  // no double left between the bounds

    const std::uint32_t bucket = nodes_[node].leaf;
    std::vector<Entry> entries(pool_.begin() + bucket * kBucket, pool_.begin() + (bucket + 1) * kBucket);
    for (auto it = overflow_.begin(); it != overflow_.end(); ++it) {
      if (it->bucket != bucket) continue;
      entries.insert(entries.end(), it->entries.begin(), it->entries.end());
      overflow_.erase(it);
      break;
    }
    // The node's own bucket becomes the left child's; the right one is new.
    bucket_size_[bucket] = 0;
    const std::uint32_t right = new_leaf();
    Node left_leaf;
    left_leaf.leaf = bucket;
    nodes_.push_back(left_leaf);
    const auto left = static_cast<std::uint32_t>(nodes_.size() - 1);
    for (const Entry& e : entries) add_to_bucket(nodes_[e.x[dim] < split ? left : right].leaf, e);

    Node& n = nodes_[node];
    n.leaf = kNoLeaf;
    n.dim = static_cast<std::uint8_t>(dim);
    n.split = split;
    n.child[0] = left;
    n.child[1] = right;
    if (bucket_size_[nodes_[left].leaf] > kBucket) {
      hi[dim] = split;
      node = left;
    } else {
      lo[dim] = split;
      node = right;
    }
  }
}

std::size_t NearestNeighborIndex::insert(Vec3 p) {
  const auto id = static_cast<std::uint32_t>(points_.size());
  points_.push_back(p);
  const Entry e{{p.x, p.y, p.z}, id};
  if (nodes_.empty()) {
    root_ = new_leaf();
    // A unit cell around the first point; it grows as needed.
    for (int d = 0; d < 3; ++d) {
      root_lo_[d] = e.x[d] - 0.5;
      root_hi_[d] = e.x[d] + 0.5;
    }
  }
  grow_root_to(e.x);
  double lo[3] = {root_lo_[0], root_lo_[1], root_lo_[2]};
  double hi[3] = {root_hi_[0], root_hi_[1], root_hi_[2]};
  std::uint32_t node = root_;
  while (nodes_[node].leaf == kNoLeaf) {
    const Node& n = nodes_[node];
    if (e.x[n.dim] < n.split) {
      hi[n.dim] = n.split;
      node = n.child[0];
    } else {
      lo[n.dim] = n.split;
      node = n.child[1];
    }
  }
  add_to_bucket(nodes_[node].leaf, e);
  split_overfull(node, lo, hi);
  return id;
}

namespace {

// Max-heap order: the worst of the k kept on top.
inline bool heap_less(const auto& a, const auto& b) { return better(a.d2, a.id, b.d2, b.id); }

}  // namespace

// What a search keeps: the nearest point so far.
struct NearestNeighborIndex::KeepNearest {
  Best best{std::numeric_limits<double>::infinity(), std::numeric_limits<std::uint32_t>::max()};
  double bound() const { return best.d2; }
  void offer(double d2, std::uint32_t id) {
    if (better(d2, id, best.d2, best.id)) best = {d2, id};
  }
};

// The k nearest so far, a max-heap (by distance, then id) of at most k; its
// bound is the k-th's distance (infinite until k are held).
struct NearestNeighborIndex::KeepK {
  std::size_t k;
  std::vector<Best>& heap;
  double bound() const { return heap.size() < k ? std::numeric_limits<double>::infinity() : heap.front().d2; }
  void offer(double d2, std::uint32_t id) {
    const auto less = [](const Best& a, const Best& b) { return heap_less(a, b); };
    if (heap.size() < k) {
      heap.push_back({d2, id});
      std::push_heap(heap.begin(), heap.end(), less);
      return;
    }
    if (!better(d2, id, heap.front().d2, heap.front().id)) return;
    std::pop_heap(heap.begin(), heap.end(), less);
    heap.back() = {d2, id};
    std::push_heap(heap.begin(), heap.end(), less);
  }
};

// rd: squared distance from q to the current cell, a lower bound built from
// per-axis offsets off[] (Arya & Mount). A cell is entered only when its
// bound does not exceed what `keep` holds (<=: an equally near point with a
// smaller id may lie there).
template <class Keep>
void NearestNeighborIndex::search(std::uint32_t node, double rd, double* off, const double* q, Keep& keep) const {
  for (;;) {
    const Node& n = nodes_[node];
    if (n.leaf != kNoLeaf) {
      const std::uint32_t size = bucket_size_[n.leaf];
      const Entry* e = pool_.data() + static_cast<std::size_t>(n.leaf) * kBucket;
      const std::uint32_t inline_size = std::min<std::uint32_t>(size, kBucket);
      for (std::uint32_t i = 0; i < inline_size; ++i) {
        const double dx = e[i].x[0] - q[0], dy = e[i].x[1] - q[1], dz = e[i].x[2] - q[2];
        const double d2 = dx * dx + dy * dy + dz * dz;
        if (d2 <= keep.bound()) keep.offer(d2, e[i].id);
      }
      if (size > kBucket) {
        for (const Overflow& o : overflow_) {
          if (o.bucket != n.leaf) continue;
          for (const Entry& x : o.entries) {
            const double dx = x.x[0] - q[0], dy = x.x[1] - q[1], dz = x.x[2] - q[2];
            keep.offer(dx * dx + dy * dy + dz * dz, x.id);
          }
        }
      }
      return;
    }
    const double diff = q[n.dim] - n.split;
    const std::uint32_t near = diff < 0.0 ? n.child[0] : n.child[1];
    const std::uint32_t far = diff < 0.0 ? n.child[1] : n.child[0];
    const double old = off[n.dim];
    const double far_rd = rd - old * old + diff * diff;
    if (far_rd <= keep.bound()) {
      search(near, rd, off, q, keep);
      if (far_rd <= keep.bound()) {
        off[n.dim] = diff;
        search(far, far_rd, off, q, keep);
        off[n.dim] = old;
      }
      return;
    }
    node = near;  // the far side is out of reach: no recursion needed
  }
}

template <class Keep>
void NearestNeighborIndex::search_from_root(Vec3 q, Keep& keep) const {
  const double qa[3] = {q.x, q.y, q.z};
  double off[3];
  double rd = 0.0;
  for (int d = 0; d < 3; ++d) {
    off[d] = std::max({root_lo_[d] - qa[d], 0.0, qa[d] - root_hi_[d]});
    rd += off[d] * off[d];
  }
  search(root_, rd, off, qa, keep);
}

std::size_t NearestNeighborIndex::nearest(Vec3 q) const {
  KeepNearest keep;
  search_from_root(q, keep);
  return keep.best.id;
}

void NearestNeighborIndex::k_nearest(Vec3 q, std::size_t k, std::vector<std::size_t>& out) const {
  out.clear();
  if (k == 0 || points_.empty()) return;
  heap_.clear();
  KeepK keep{k, heap_};
  search_from_root(q, keep);
  std::sort_heap(heap_.begin(), heap_.end(), [](const Best& a, const Best& b) { return heap_less(a, b); });
  for (const Best& b : heap_) out.push_back(b.id);
}

}  // namespace sarbench
