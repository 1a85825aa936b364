#pragma once
// A drop-in for OMPL's default nearest-neighbour structure (GNAT) in a 3-D
// real vector space that answers nearestK by an exact scan over
// a flat array of coordinates. Included by core/planners/ompl_solve.cpp only.
//
// Why: with `optimize`, RRT* asks for the k nearest of every new state with
// OMPL 1.5's k = rewire_factor * 2^(d+1) * e * (1 + 1/d) * ln n (about
// 64 ln n, some 500 states of a 4000-state tree): GNAT spends ~270k
// instructions a query at that k, a scan of contiguous coordinates a
// fraction of that.
//
// Same answers as GNAT: both are exact, squared distances are summed as
// RealVectorStateSpace::distance sums them (in the same order, so their
// square roots are its distances), results come sorted by distance. The GNAT is still built and
// kept: it answers nearest (one neighbour: its tree walk beats a scan),
// holds the membership (add, remove, list in GNAT's order, which orders
// getPlannerData) and, being constructed, draws its RNG seed from
// OMPL's seed generator as before, so every later RNG gets the seed it got
// without this class. Only distance ties (coincident states) may order
// differently.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

namespace sarbench::backend {

// T is a planner's motion pointer with a `state` member (RRT*'s Motion*).
template <typename T>
class ScanNeighbors final : public ompl::NearestNeighborsGNATNoThreadSafety<T> {
  using Base = ompl::NearestNeighborsGNATNoThreadSafety<T>;

 public:
  void clear() override {
    Base::clear();
    items_.clear();
    xyz_.clear();
  }

  void add(const T& data) override {
    Base::add(data);
    push(data);
  }

  void add(const std::vector<T>& data) override {
    Base::add(data);
    for (const T& d : data) push(d);
  }

  bool remove(const T& data) override {
    if (!Base::remove(data)) return false;
    const auto it = std::find(items_.begin(), items_.end(), data);
    if (it != items_.end()) {
      const auto i = static_cast<std::size_t>(it - items_.begin());
      items_.erase(it);
      xyz_.erase(xyz_.begin() + static_cast<std::ptrdiff_t>(3 * i), xyz_.begin() + static_cast<std::ptrdiff_t>(3 * i + 3));
    }
    return true;
  }

  // Selected and ordered by squared distance: the order of the distances
  // (the square root is monotonic) up to ties.
  void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override {
    nbh.clear();
    if (k == 0 || items_.empty()) return;
    const double* q = values(data);
    scratch_.resize(items_.size());
    for (std::size_t i = 0; i < items_.size(); ++i) scratch_[i] = {squared_distance(q, i), static_cast<std::uint32_t>(i)};
    const std::size_t n = std::min(k, scratch_.size());
    const auto end = scratch_.begin() + static_cast<std::ptrdiff_t>(n);
    if (n < scratch_.size()) std::nth_element(scratch_.begin(), end, scratch_.end());
    std::sort(scratch_.begin(), end);
    nbh.reserve(n);
    for (std::size_t i = 0; i < n; ++i) nbh.push_back(items_[scratch_[i].second]);
  }

 private:
  static const double* values(const T& data) {
    return data->state->template as<ompl::base::RealVectorStateSpace::StateType>()->values;
  }

  void push(const T& data) {
    items_.push_back(data);
    const double* v = values(data);
    xyz_.insert(xyz_.end(), v, v + 3);
  }

  // RealVectorStateSpace::distance's sum, for three dimensions, before its
  // square root.
  double squared_distance(const double* q, std::size_t i) const {
    const double* p = &xyz_[3 * i];
    double dist = 0.0;
    for (int j = 0; j < 3; ++j) {
      const double diff = q[j] - p[j];
      dist += diff * diff;
    }
    return dist;
  }

  std::vector<T> items_;
  std::vector<double> xyz_;
  mutable std::vector<std::pair<double, std::uint32_t>> scratch_;
};

}  // namespace sarbench::backend
