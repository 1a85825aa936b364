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
#include <limits>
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
    x_.clear();
    y_.clear();
    z_.clear();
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
    if (it != items_.end()) erase(static_cast<std::size_t>(it - items_.begin()));
    return true;
  }

  // Selected and ordered by squared distance: the order of the distances
  // (the square root is monotonic) up to ties. A threshold from every
  // eighth state narrows the selection to the states within it when at
  // least k are (then the k nearest all are); else every state competes.
  void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override {
    nbh.clear();
    const std::size_t n = items_.size();
    if (k == 0 || n == 0) return;
    const double* q = values(data);
    d2_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = q[0] - x_[i], dy = q[1] - y_[i], dz = q[2] - z_[i];
      d2_[i] = ((0.0 + dx * dx) + dy * dy) + dz * dz;
    }
    const std::size_t take = std::min(k, n);
    double threshold = std::numeric_limits<double>::infinity();
    if (take < n && n >= 64) {
      sample_.clear();
      for (std::size_t i = 0; i < n; i += 8) sample_.push_back(d2_[i]);
      const std::size_t rank = std::min(sample_.size() - 1, take / 8 + take / 16 + 1);
      std::nth_element(sample_.begin(), sample_.begin() + static_cast<std::ptrdiff_t>(rank), sample_.end());
      threshold = sample_[rank];
    }
    select(threshold);
    if (candidates_.size() < take) select(std::numeric_limits<double>::infinity());
    const auto end = candidates_.begin() + static_cast<std::ptrdiff_t>(take);
    if (take < candidates_.size()) std::nth_element(candidates_.begin(), end, candidates_.end());
    std::sort(candidates_.begin(), end);
    nbh.reserve(take);
    for (std::size_t i = 0; i < take; ++i) nbh.push_back(items_[candidates_[i].second]);
  }

 private:
  static const double* values(const T& data) {
    return data->state->template as<ompl::base::RealVectorStateSpace::StateType>()->values;
  }

  void push(const T& data) {
    items_.push_back(data);
    const double* v = values(data);
    x_.push_back(v[0]);
    y_.push_back(v[1]);
    z_.push_back(v[2]);
  }

  void erase(std::size_t i) {
    const auto at = [i](auto& v) { v.erase(v.begin() + static_cast<std::ptrdiff_t>(i)); };
    at(items_);
    at(x_);
    at(y_);
    at(z_);
  }

  void select(double threshold) const {
    candidates_.clear();
    for (std::size_t i = 0; i < d2_.size(); ++i)
      if (d2_[i] <= threshold) candidates_.emplace_back(d2_[i], static_cast<std::uint32_t>(i));
  }

  // Coordinates by item, one array per axis; the scratch of nearestK.
  std::vector<T> items_;
  std::vector<double> x_, y_, z_;
  mutable std::vector<double> d2_, sample_;
  mutable std::vector<std::pair<double, std::uint32_t>> candidates_;
};

}  // namespace sarbench::backend
