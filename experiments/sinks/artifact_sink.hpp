#pragma once
// Per-trial artifact files: DIR/paths/<trial>.csv (--save-paths) and
// DIR/trees/<trial>.csv (--save-trees) and DIR/curves/<trial>.csv
// (--save-curves: POS against time), and DIR/progress/<trial>.csv for every
// optimising reach trial (best cost against planning time), written by the worker that ran the
// trial so the writer thread stays free.
#include "experiments/sinks/result_sink.hpp"
#include "result_format/results_layout.hpp"

namespace sarbench {

class ArtifactSink final : public ResultSink {
 public:
  ArtifactSink(ResultsLayout layout, bool paths, bool trees, bool curves = false)
      : layout_(std::move(layout)), paths_(paths), trees_(trees), curves_(curves) {}
  void begin() override;
  void write_artifacts(const ResultRow& row) override;

 private:
  ResultsLayout layout_;
  bool paths_, trees_, curves_;
};

}  // namespace sarbench
