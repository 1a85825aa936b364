#pragma once
// Rows finish out of order; the writer takes them in trial order. Workers
// may run at most `window` trials ahead of the writer, which bounds memory
// whatever the number of trials.
//
// Rows travel in boxes (RowBox): a row is about 1 kB of cells and strings,
// and moving it in and out of a slot under the lock held the other workers
// up (the writer moved thousands at a time). The writer hands emptied boxes
// back (recycle) and workers refill them in place, so a row's strings and
// CSV line keep their capacity from trial to trial.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "result_format/result_row.hpp"

namespace sarbench {

using RowBox = std::unique_ptr<ResultRow>;

class OrderedRows {
 public:
  OrderedRows(std::uint64_t first, std::uint64_t window) : slots_(window), next_(first) {}

  // A box for a row: one the writer has handed back, else a new one.
  RowBox box() {
    {
      std::lock_guard lock(mu_);
      if (!spare_.empty()) {
        RowBox b = std::move(spare_.back());
        spare_.pop_back();
        return b;
      }
    }
    return std::make_unique<ResultRow>();
  }

  // Several rows (in ascending order) under one lock, each waiting for room
  // as put does; `spares` is then refilled with up to `want` emptied boxes.
  // A worker batches its rows so that workers and writer do not meet on
  // the lock at every row. False after abort.
  bool put_all(std::vector<std::pair<std::uint64_t, RowBox>>& rows, std::vector<RowBox>& spares, std::size_t want) {
    std::unique_lock lock(mu_);
    bool wake = false;
    for (auto& [index, row] : rows) {
      if (!(index < next_ + slots_.size())) {
        if (wake) ready_.notify_one(), wake = false;  // the writer may need what is in already
        const std::uint64_t i = index;
        space_.wait(lock, [&] { return i < next_ + slots_.size() || aborted_; });
      }
      if (aborted_) return false;
      slots_[index % slots_.size()] = std::move(row);
      wake = wake || index == wanted_;
    }
    rows.clear();
    while (spares.size() < want && !spare_.empty()) {
      spares.push_back(std::move(spare_.back()));
      spare_.pop_back();
    }
    if (wake) ready_.notify_one();
    return true;
  }

  // Blocks while `index` is too far ahead of the writer; false after abort.
  bool put(std::uint64_t index, RowBox row) {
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
  std::size_t take_ready(std::vector<RowBox>& out, std::chrono::milliseconds timeout, std::size_t max_rows,
                         std::size_t batch = 256, std::chrono::milliseconds linger = std::chrono::milliseconds(2)) {
    std::unique_lock lock(mu_);
    auto filled = [&](std::uint64_t i) { return slots_[i % slots_.size()] != nullptr; };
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
      out.push_back(std::move(slot));
      ++next_;
    }
    if (n) space_.notify_all();
    return n;
  }

  // The writer is done with these rows: their boxes go back to the
  // workers (as many as there are slots; `rows` is left empty).
  void recycle(std::vector<RowBox>& rows) {
    {
      std::lock_guard lock(mu_);
      for (RowBox& b : rows)
        if (spare_.size() < slots_.size()) spare_.push_back(std::move(b));
    }
    rows.clear();  // any beyond that are freed here, outside the lock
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
  std::vector<RowBox> slots_;  // null: not there yet
  std::vector<RowBox> spare_;  // emptied boxes for the workers
  std::uint64_t next_;
  static constexpr std::uint64_t kNobody = ~std::uint64_t{0};
  std::uint64_t wanted_ = kNobody;  // the slot whose row wakes the writer
  bool aborted_ = false;
};

}  // namespace sarbench
