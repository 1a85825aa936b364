#pragma once
// One row of results.csv: a typed cell per column of the table, empty until
// set. Trial kinds fill the columns they measure; the CSV writer and reader
// walk the table, so a new column needs no change here.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/planners/planner.hpp"
#include "result_format/columns.hpp"

namespace sarbench {

class ResultRow {
 public:
  // Each setter checks the column's declared type (std::logic_error).
  // Inline: a trial sets some twenty cells.
  // Copied into the cell's string: a recycled row keeps its capacity.
  void set_text(Column c, std::string_view value) {
    expect(c, ColumnType::text);
    mark(c);
    texts_[text_slot(c)].assign(value);
  }
  void set_integer(Column c, std::int64_t value) {
    expect(c, ColumnType::integer);
    mark(c);
    cells_[index(c)].integer = value;
  }
  void set_count(Column c, std::uint64_t value) {
    expect(c, ColumnType::count);
    mark(c);
    cells_[index(c)].count = value;
  }
  void set_real(Column c, double value) {
    expect(c, ColumnType::real);
    mark(c);
    cells_[index(c)].real = value;
  }
  void clear(Column c) { set_[index(c) / 64] &= ~bit(c); }
  // Every cell unset, the artifacts and the CSV line emptied; the strings
  // keep their capacity, so that a reused row allocates nothing for them.
  void reset();

  bool has(Column c) const { return (set_[index(c) / 64] & bit(c)) != 0; }
  // Empty string when unset.
  const std::string& text(Column c) const;
  std::optional<std::int64_t> integer(Column c) const;
  std::uint64_t count(Column c) const;  // 0 when unset
  // Any numeric column as a double; nullopt when unset.
  std::optional<double> number(Column c) const;

  // The row as a CSV line (with its newline), in table order.
  void append_csv(std::string& line) const;

  // Not written to the CSV: the flown path and the tree, for --save-paths
  // and --save-trees.
  std::vector<Vec3> path;
  // A fleet of two or more: each vehicle's path (then `path` is empty).
  std::vector<std::vector<Vec3>> vehicle_paths;
  std::vector<std::pair<Vec3, Vec3>> tree_edges;
  // --save-curves: POS against time, (time_s, distance_m, pos) a point.
  std::vector<std::array<double, 3>> curve;
  // An optimising reach trial's progress curve (always written, to
  // progress/<trial>.csv).
  std::vector<ProgressSample> progress;
  // The CSV line, formatted by the worker that ran the trial so that the
  // single writer thread only appends.
  std::string csv_line;

 private:
  static std::size_t index(Column c) { return static_cast<std::size_t>(c); }
  static void expect(Column c, ColumnType want) {
    if (detail::kColumnTypes[index(c)] != want) [[unlikely]]
      wrong_type(c, want);
  }
  [[noreturn]] static void wrong_type(Column c, ColumnType want);
  static std::uint64_t bit(Column c) { return std::uint64_t{1} << (index(c) % 64); }
  void mark(Column c) { set_[index(c) / 64] |= bit(c); }
  // Which cells are set, a bit each: a reset is a few stores, and the CSV
  // writer skips unset runs of columns without looking at their cells.
  static constexpr std::size_t kSetWords = (kColumnCount + 63) / 64;
  union Cell {
    double real;
    std::int64_t integer;
    std::uint64_t count;
    Cell() : real(0.0) {}
  };
  std::array<std::uint64_t, kSetWords> set_{};
  std::array<Cell, kColumnCount> cells_{};
  std::array<std::string, kTextColumnCount> texts_{};
};

// A row read back from CSV cells, matched to the table by header name;
// columns this build does not know are ignored. Throws std::runtime_error
// on a cell that does not parse as its column's type.
ResultRow row_from_cells(const std::vector<std::string>& header, const std::vector<std::string>& cells);

}  // namespace sarbench
