#include "experiments/sinks/csv_sink.hpp"

#include <filesystem>

#include "result_format/csv_text.hpp"
#include "result_format/output_error.hpp"

namespace sarbench {

CsvSink::CsvSink(ResultsLayout layout, bool append, std::string header)
    : layout_(std::move(layout)), append_(append), header_(header.empty() ? csv_header_line() : std::move(header)) {}

void CsvSink::begin() {
  file_ = std::make_unique<LineFile>(layout_.partial_csv().string(), /*truncate=*/!append_);
  if (!append_) {
    file_->append(header_);
    file_->flush();
  }
}

void CsvSink::write_line(const std::string& line) {
  file_->append(line);
  if (file_->buffered() > (1u << 16)) file_->flush();
}

void CsvSink::flush() { file_->flush(); }

void CsvSink::finish(RunEnd end, const std::string&) {
  if (!file_ || end == RunEnd::failed) return;  // the failure may be this file's; keep what is there
  file_->close();
  if (end != RunEnd::complete) return;
  std::error_code ec;
  std::filesystem::rename(layout_.partial_csv(), layout_.results_csv(), ec);
  if (ec) throw OutputError("cannot rename " + layout_.partial_csv().string() + ": " + ec.message());
}

}  // namespace sarbench
