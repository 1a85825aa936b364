#pragma once
// results.csv: rows stream to results.csv.partial in whole lines (a crash
// leaves at most one torn line, which resume cuts off); the file becomes
// results.csv only when the run completes. Used by `run`, `run --resume`
// (append) and `merge`.
#include <memory>
#include <string>

#include "experiments/sinks/line_file.hpp"
#include "experiments/sinks/result_sink.hpp"
#include "result_format/results_layout.hpp"

namespace sarbench {

class CsvSink final : public ResultSink {
 public:
  // append: continue an existing partial file (resume); otherwise start a
  // new one with `header` (default: this build's CSV header).
  CsvSink(ResultsLayout layout, bool append, std::string header = "");
  void begin() override;
  void write(const ResultRow& row) override { write_line(row.csv_line); }
  void write_line(const std::string& line);  // one CSV record with its newline
  void flush() override;
  void finish(RunEnd end, const std::string& error) override;

 private:
  ResultsLayout layout_;
  bool append_;
  std::string header_;
  std::unique_ptr<LineFile> file_;
};

}  // namespace sarbench
