#pragma once
// A block of an elevation grid's cells: rows [row0, row0 + rows), columns
// [col0, col0 + cols).
#include <cstddef>

namespace sarbench {

struct CellWindow {
  std::size_t row0 = 0, col0 = 0, rows = 0, cols = 0;
  std::size_t row1() const { return row0 + rows; }  // one past the last row
  std::size_t col1() const { return col0 + cols; }
  bool empty() const { return rows == 0 || cols == 0; }
};

}  // namespace sarbench
