#pragma once
// Plans that several trials fly: trials that differ only in their seed, or
// in inputs the plan does not read (the speed and the vehicle profile for a
// coverage pattern's waypoints), share one. A plan is a pure function of its
// key's inputs, so sharing changes no result, only how often it is made.
//
// The last `capacity` keys are kept. A thread that needs a plan another is
// still making makes its own rather than wait: waiting would serialise the
// workers on every group's first plan, and both copies are equal anyway.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <utility>

namespace sarbench {

template <class Plan>
class SharedPlans {
 public:
  explicit SharedPlans(std::size_t capacity = 16) { set_capacity(capacity); }
  // Before the first get().
  void set_capacity(std::size_t capacity) { capacity_ = capacity < 1 ? 1 : capacity; }

  // The plan for `key`, made by `make()` unless it is made already.
  // (No std::promise: its set_value costs a futex call a plan, as much as a
  // fast plan itself; the entries live under the one mutex instead.)
  template <class Make>
  std::shared_ptr<const Plan> get(std::uint64_t key, Make&& make) const {
    std::uint64_t ticket = 0;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (const auto it = entries_.find(key); it != entries_.end()) {
        if (it->second.plan) return it->second.plan;
        if (it->second.error) std::rethrow_exception(it->second.error);  // as for the first trial
        ticket = 0;  // still being made elsewhere: made here too, not stored
      } else {
        ticket = ++tickets_;
        entries_.emplace(key, Entry{ticket, nullptr, nullptr});
        order_.push_back(key);
        if (order_.size() > capacity_) {
          entries_.erase(order_.front());
          order_.pop_front();
        }
      }
    }
    if (ticket == 0) return make();
    auto store = [&](std::shared_ptr<const Plan> plan, std::exception_ptr error) {
      std::lock_guard<std::mutex> lock(mu_);
      const auto it = entries_.find(key);
      if (it != entries_.end() && it->second.ticket == ticket) it->second.plan = std::move(plan), it->second.error = error;
    };
    std::shared_ptr<const Plan> plan;
    try {
      plan = make();
    } catch (...) {
      store(nullptr, std::current_exception());
      throw;
    }
    store(plan, nullptr);
    return plan;
  }

 private:
  struct Entry {
    std::uint64_t ticket;                // which get() makes it
    std::shared_ptr<const Plan> plan;    // null until made
    std::exception_ptr error;            // set if making it threw
  };
  std::size_t capacity_ = 16;
  mutable std::mutex mu_;
  mutable std::uint64_t tickets_ = 0;
  mutable std::unordered_map<std::uint64_t, Entry> entries_;
  mutable std::deque<std::uint64_t> order_;  // oldest first
};

}  // namespace sarbench
