#pragma once
// The files of a results directory, named in one place:
//   results.csv            the rows (results.csv.partial while running)
//   manifest.json          provenance: version, scenario, command, status
//   paths/<trial>.csv      --save-paths: the flown waypoints
//   paths/<trial>-v<k>.csv --save-paths, a fleet of two or more: vehicle k's (from 1)
//   trees/<trial>.csv      --save-trees: reach trees, one edge a line
//   curves/<trial>.csv     --save-curves: POS against time (time_s,distance_m,pos)
//   progress/<trial>.csv   optimising reach trials: best cost against planning time
#include <cstdint>
#include <filesystem>
#include <string>

namespace sarbench {

struct ResultsLayout {
  std::filesystem::path dir;

  std::filesystem::path results_csv() const { return dir / "results.csv"; }
  std::filesystem::path partial_csv() const { return dir / "results.csv.partial"; }
  std::filesystem::path manifest() const { return dir / "manifest.json"; }
  std::filesystem::path paths_dir() const { return dir / "paths"; }
  std::filesystem::path vehicle_path_file(std::uint64_t trial, std::size_t vehicle) const {
    return paths_dir() / (std::to_string(trial) + "-v" + std::to_string(vehicle) + ".csv");
  }
  std::filesystem::path trees_dir() const { return dir / "trees"; }
  std::filesystem::path path_file(std::uint64_t trial) const { return paths_dir() / (std::to_string(trial) + ".csv"); }
  std::filesystem::path tree_file(std::uint64_t trial) const { return trees_dir() / (std::to_string(trial) + ".csv"); }
  std::filesystem::path curves_dir() const { return dir / "curves"; }
  std::filesystem::path curve_file(std::uint64_t trial) const { return curves_dir() / (std::to_string(trial) + ".csv"); }
  std::filesystem::path progress_dir() const { return dir / "progress"; }
  std::filesystem::path progress_file(std::uint64_t trial) const {
    return progress_dir() / (std::to_string(trial) + ".csv");
  }
};

// Writes `text` to path.tmp, syncs it and renames it over `path`: readers
// see the old file or the new one, never half of one. Every output file of
// sarbench (manifest, mission files, SVG plots, reports, OMPL logs) goes
// through here: a failed write (a full disk, `path` a directory) leaves
// neither the temporary nor a new file and throws OutputError with the
// errno text.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace sarbench
