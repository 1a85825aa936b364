#pragma once
// Work-stealing distribution of trial chunks over worker threads. Chunk c
// covers trials [c*size, (c+1)*size). Worker w owns chunks w, w+J, w+2J, ...
// (J workers), so all workers start near the front of the trial order;
// a worker that runs out steals the next pending chunk of the worker with
// the most work left. Stealing from the front (not the back) keeps every
// thread close to the writer, which emits rows in trial order.
#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

namespace sarbench {

class WorkQueue {
 public:
  WorkQueue(std::uint64_t first, std::uint64_t end, unsigned workers, std::uint64_t chunk)
      : first_(first), end_(end), chunk_(chunk), owners_(workers) {
    const std::uint64_t chunks = end > first ? (end - first + chunk - 1) / chunk : 0;
    for (unsigned w = 0; w < workers; ++w) {
      // Chunks w + k*J for k in [0, count).
      owners_[w].next = 0;
      owners_[w].count = chunks > w ? (chunks - w + workers - 1) / workers : 0;
    }
  }

  struct Range {
    std::uint64_t begin, end;
  };

  // Next chunk for worker `w`, its own or stolen; nullopt when all are taken.
  std::optional<Range> next(unsigned w) {
    if (auto r = pop(w)) return r;
    // Steal from whoever has the most left.
    for (;;) {
      unsigned victim = w;
      std::uint64_t most = 0;
      for (unsigned v = 0; v < owners_.size(); ++v) {
        std::lock_guard lock(owners_[v].mu);
        const std::uint64_t left = owners_[v].count - owners_[v].next;
        if (left > most) {
          most = left;
          victim = v;
        }
      }
      if (most == 0) return std::nullopt;
      if (auto r = pop(victim)) return r;
    }
  }

 private:
  struct Owner {
    std::mutex mu;
    std::uint64_t next = 0, count = 0;
  };

  std::optional<Range> pop(unsigned owner) {
    Owner& o = owners_[owner];
    std::uint64_t k;
    {
      std::lock_guard lock(o.mu);
      if (o.next >= o.count) return std::nullopt;
      k = o.next++;
    }
    const std::uint64_t chunk = owner + k * owners_.size();
    const std::uint64_t b = first_ + chunk * chunk_;
    return Range{b, std::min(end_, b + chunk_)};
  }

  std::uint64_t first_, end_, chunk_;
  std::vector<Owner> owners_;
};

}  // namespace sarbench
