#include "experiments/sinks/artifact_sink.hpp"

#include <fstream>

#include "result_format/artifact_csv.hpp"
#include "result_format/output_error.hpp"

namespace sarbench {

namespace fs = std::filesystem;

namespace {
void save(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw OutputError("cannot write " + p.string());
}
}  // namespace

void ArtifactSink::begin() {
  for (const auto& [wanted, dir] : {std::pair{paths_, layout_.paths_dir()}, std::pair{trees_, layout_.trees_dir()},
                                 std::pair{curves_, layout_.curves_dir()}}) {
    if (!wanted) continue;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw OutputError("cannot create " + dir.string() + ": " + ec.message());
  }
}

void ArtifactSink::write_artifacts(const ResultRow& row) {
  const std::uint64_t trial = row.count(Column::trial);
  if (paths_ && !row.path.empty()) save(layout_.path_file(trial), path_csv(row.path));
  if (paths_)
    for (std::size_t k = 0; k < row.vehicle_paths.size(); ++k)
      save(layout_.vehicle_path_file(trial, k + 1), path_csv(row.vehicle_paths[k]));
  if (trees_ && !row.tree_edges.empty()) save(layout_.tree_file(trial), tree_csv(row.tree_edges));
  if (curves_ && !row.curve.empty()) save(layout_.curve_file(trial), curve_csv(row.curve));
  if (!row.progress.empty()) {
    // Made on first use (by any worker thread or process): only runs with
    // optimising trials have one.
    std::error_code ec;
    fs::create_directories(layout_.progress_dir(), ec);
    if (ec) throw OutputError("cannot create " + layout_.progress_dir().string() + ": " + ec.message());
    save(layout_.progress_file(trial), progress_csv(row.progress));
  }
}

}  // namespace sarbench
