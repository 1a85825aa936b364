#pragma once
// Rows finish out of order; the writer takes them in trial order. Workers
// may run at most `window` trials ahead of the writer, which bounds memory
// whatever the number of trials.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

#include "result_format/result_row.hpp"

namespace sarbench {

class OrderedRows {
 public:
  OrderedRows(std::uint64_t first, std::uint64_t window) : slots_(window), next_(first) {}

  // Blocks while `index` is too far ahead of the writer; false after abort.
  bool put(std::uint64_t index, ResultRow row) {
    std::unique_lock lock(mu_);
    space_.wait(lock, [&] { return index < next_ + slots_.size() || aborted_; });
    if (aborted_) return false;
    slots_[index % slots_.size()] = std::move(row);
    // Only the row the writer waits for wakes it: a wake-up a row would
    // cost fast trials more than running them (a futex call a row).
    if (index == wanted_) ready_.notify_one();
    return true;
  }

  // Every row ready in order, waiting at most `timeout` for the first and
  // then at most `linger` for a batch of `batch` rows to complete; the
  // writer takes them in one lock instead of one lock a row.
  std::size_t take_ready(std::vector<ResultRow>& out, std::chrono::milliseconds timeout, std::size_t max_rows,
                         std::size_t batch = 256, std::chrono::milliseconds linger = std::chrono::milliseconds(2)) {
    std::unique_lock lock(mu_);
    auto filled = [&](std::uint64_t i) { return slots_[i % slots_.size()].has_value(); };
    wanted_ = next_;
    const bool head = ready_.wait_for(lock, timeout, [&] { return filled(next_) || aborted_; });
    if (head && !aborted_ && batch > 1) {
      wanted_ = next_ + std::min<std::uint64_t>(batch, slots_.size()) - 1;
      ready_.wait_for(lock, linger, [&] { return filled(wanted_) || aborted_; });
    }
    wanted_ = kNobody;
    if (!head) return 0;
    std::size_t n = 0;
    for (; n < max_rows; ++n) {
      auto& slot = slots_[next_ % slots_.size()];
      if (!slot) break;
      out.push_back(std::move(*slot));
      slot.reset();
      ++next_;
    }
    if (n) space_.notify_all();
    return n;
  }

  // Wakes and releases every blocked worker.
  void abort() {
    std::lock_guard lock(mu_);
    aborted_ = true;
    space_.notify_all();
    ready_.notify_all();
  }

 private:
  std::mutex mu_;
  std::condition_variable space_, ready_;
  std::vector<std::optional<ResultRow>> slots_;
  std::uint64_t next_;
  static constexpr std::uint64_t kNobody = ~std::uint64_t{0};
  std::uint64_t wanted_ = kNobody;  // the slot whose row wakes the writer
  bool aborted_ = false;
};

}  // namespace sarbench
