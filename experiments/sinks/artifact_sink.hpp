#pragma once
// Per-trial artifact files: DIR/paths/<trial>.csv (--save-paths) and
// DIR/trees/<trial>.csv (--save-trees), written by the worker that ran the
// trial so the writer thread stays free.
#include "experiments/sinks/result_sink.hpp"
#include "result_format/results_layout.hpp"

namespace sarbench {

class ArtifactSink final : public ResultSink {
 public:
  ArtifactSink(ResultsLayout layout, bool paths, bool trees) : layout_(std::move(layout)), paths_(paths), trees_(trees) {}
  void begin() override;
  void write_artifacts(const ResultRow& row) override;

 private:
  ResultsLayout layout_;
  bool paths_, trees_;
};

}  // namespace sarbench
