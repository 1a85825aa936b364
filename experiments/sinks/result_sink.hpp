#pragma once
// Where a run's results go. The runner calls every sink: begin, then per
// trial write_artifacts (on the worker that ran it) and write (on the
// writer thread, in trial order), flush at least every half second, and
// finish once with how the run ended; sinks finish in reverse order of
// begin. The CSV file, the per-trial artifact files and the manifest are
// sinks; a new output format is one new sink.
#include <string>

#include "result_format/result_row.hpp"

namespace sarbench {

enum class RunEnd { complete, interrupted, failed };

class ResultSink {
 public:
  virtual ~ResultSink() = default;
  virtual void begin() {}
  // Called concurrently from worker threads: must be thread-safe.
  virtual void write_artifacts(const ResultRow& row) { (void)row; }
  virtual void write(const ResultRow& row) { (void)row; }
  virtual void flush() {}
  virtual void finish(RunEnd end, const std::string& error) {
    (void)end;
    (void)error;
  }
};

}  // namespace sarbench
