#include "result_format/columns.hpp"

#include <array>

namespace sarbench {

namespace {

constexpr std::array<ColumnInfo, kColumnCount> kColumns = {{
#define SARBENCH_COLUMN(name, type, unit, role, since, ompl, meaning) \
  {#name, ColumnType::type, unit, ColumnRole::role, since, ompl, meaning, Column::name},
#include "result_format/columns.def"
#undef SARBENCH_COLUMN
}};

constexpr bool since_within_version() {
  for (const ColumnInfo& c : kColumns)
    if (c.since < 1 || c.since > kCsvSchemaVersion) return false;
  return true;
}
static_assert(since_within_version(), "a column's `since` must not exceed kCsvSchemaVersion");

}  // namespace

std::span<const ColumnInfo> columns() { return kColumns; }

const ColumnInfo& column_info(Column c) { return kColumns[static_cast<std::size_t>(c)]; }

std::optional<Column> find_column(std::string_view name) {
  for (const ColumnInfo& c : kColumns)
    if (c.name == name) return c.id;
  return std::nullopt;
}

std::vector<std::string> column_names(ColumnRole role) {
  std::vector<std::string> out;
  for (const ColumnInfo& c : kColumns)
    if (c.role == role) out.emplace_back(c.name);
  return out;
}

std::vector<std::string> column_names() {
  std::vector<std::string> out;
  for (const ColumnInfo& c : kColumns) out.emplace_back(c.name);
  return out;
}

std::string_view column_type_name(ColumnType type) {
  switch (type) {
    case ColumnType::text: return "text";
    case ColumnType::integer: return "integer";
    case ColumnType::count: return "count";
    case ColumnType::real: return "real";
  }
  return "";
}

std::string_view column_role_name(ColumnRole role) {
  switch (role) {
    case ColumnRole::identity: return "identity";
    case ColumnRole::parameter: return "parameter";
    case ColumnRole::outcome: return "outcome";
    case ColumnRole::metric: return "metric";
    case ColumnRole::timing: return "timing";
  }
  return "";
}

std::string columns_markdown() {
  std::string out = "| column | type | unit | role | since | meaning |\n|---|---|---|---|---|---|\n";
  for (const ColumnInfo& c : kColumns) {
    out += "| `";
    out += c.name;
    out += "` | ";
    out += column_type_name(c.type);
    out += " | ";
    out += c.unit.empty() ? std::string_view("") : c.unit;
    out += " | ";
    out += column_role_name(c.role);
    out += " | ";
    out += std::to_string(c.since);
    out += " | ";
    out += c.meaning;
    out += " |\n";
  }
  return out;
}

}  // namespace sarbench
