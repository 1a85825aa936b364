#pragma once
// The results.csv columns, declared once in columns.def: name, type, unit,
// role, the schema version that added it, its OMPL run property and a
// one-line meaning. Writers, readers and the analysis derive from this.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sarbench {

enum class ColumnType : std::uint8_t { text, integer, count, real };
enum class ColumnRole : std::uint8_t { identity, parameter, outcome, metric, timing };

enum class Column : std::uint16_t {
#define SARBENCH_COLUMN(name, type, unit, role, since, ompl, meaning) name,
#include "result_format/columns.def"
#undef SARBENCH_COLUMN
};

inline constexpr std::size_t kColumnCount = 0
#define SARBENCH_COLUMN(name, type, unit, role, since, ompl, meaning) +1
#include "result_format/columns.def"
#undef SARBENCH_COLUMN
    ;

// Text cells live apart from the numbers (a row moves between threads
// several times; nine strings move faster than thirty-six). A column's slot
// among the text columns, or kColumnCount for a numeric one.
inline constexpr std::size_t kTextColumnCount = 0
#define SARBENCH_COLUMN(name, type, unit, role, since, ompl, meaning) +(ColumnType::type == ColumnType::text ? 1 : 0)
#include "result_format/columns.def"
#undef SARBENCH_COLUMN
    ;
namespace detail {
// Each column's type by index, for the row's hot paths (no table lookup).
inline constexpr std::array<ColumnType, kColumnCount> kColumnTypes = {
#define SARBENCH_COLUMN(name, type, unit, role, since, ompl, meaning) ColumnType::type,
#include "result_format/columns.def"
#undef SARBENCH_COLUMN
};
inline constexpr std::array<std::size_t, kColumnCount> kTextSlots = [] {
  std::array<std::size_t, kColumnCount> slots{};
  std::size_t next = 0;
  for (std::size_t i = 0; i < kColumnCount; ++i)
    slots[i] = kColumnTypes[i] == ColumnType::text ? next++ : kColumnCount;
  return slots;
}();
}  // namespace detail
inline constexpr std::size_t text_slot(Column c) { return detail::kTextSlots[static_cast<std::size_t>(c)]; }

// The newest `since` in the table: written to manifests. Readers accept any
// version, older (fewer columns) or newer (more), and read columns by name.
inline constexpr int kCsvSchemaVersion = 8;

struct ColumnInfo {
  std::string_view name;
  ColumnType type;
  std::string_view unit;
  ColumnRole role;
  int since;
  std::string_view ompl;
  std::string_view meaning;
  Column id;
};

// Every column in CSV order.
std::span<const ColumnInfo> columns();
const ColumnInfo& column_info(Column c);
std::optional<Column> find_column(std::string_view name);
// Names of the columns with this role, in CSV order.
std::vector<std::string> column_names(ColumnRole role);
std::vector<std::string> column_names();

std::string_view column_type_name(ColumnType type);
std::string_view column_role_name(ColumnRole role);
// Counts and integers print without decimals.
inline bool is_whole_number_type(ColumnType t) { return t == ColumnType::integer || t == ColumnType::count; }

// The column table as Markdown (the README's "CSV columns" table).
std::string columns_markdown();

}  // namespace sarbench
