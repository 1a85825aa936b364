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

#include "experiments/runner/result_row.hpp"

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

  // The next row in order, waiting at most `timeout`; nullopt if none yet.
  std::optional<ResultRow> take_for(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mu_);
    auto& slot = slots_[next_ % slots_.size()];
    if (!ready_.wait_for(lock, timeout, [&] { return slot.has_value() || aborted_; }) || !slot) return std::nullopt;
    std::optional<ResultRow> row = std::move(slot);
    slot.reset();
    ++next_;
    space_.notify_all();
    return row;
  }

  // Wakes and releases every blocked worker.
  void abort() {
    std::lock_guard lock(mu_);
    aborted_ = true;
    space_.notify_all();
    ready_.notify_all();
  }

  std::uint64_t next_index() {
    std::lock_guard lock(mu_);
    return next_;
  }

 private:
  std::mutex mu_;
  std::condition_variable space_, ready_;
  std::vector<std::optional<ResultRow>> slots_;
  std::uint64_t next_;
  bool aborted_ = false;
};

}  // namespace sarbench
