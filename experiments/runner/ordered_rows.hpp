#pragma once
// Rows finish out of order; the writer takes them in trial order. Workers
// may run at most `window` trials ahead of the writer, which bounds memory
// whatever the number of trials.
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
    ready_.notify_all();
    return true;
  }

  // Every row ready in order, waiting at most `timeout` for the first; the
  // writer takes them in one lock instead of one lock a row.
  std::size_t take_ready(std::vector<ResultRow>& out, std::chrono::milliseconds timeout, std::size_t max_rows) {
    std::unique_lock lock(mu_);
    if (!ready_.wait_for(lock, timeout, [&] { return slots_[next_ % slots_.size()].has_value() || aborted_; }))
      return 0;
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
  bool aborted_ = false;
};

}  // namespace sarbench
