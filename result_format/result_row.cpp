#include "result_format/result_row.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <stdexcept>

#include "result_format/csv_text.hpp"

namespace sarbench {

namespace {
void expect_type(Column c, ColumnType want) {
  const ColumnInfo& info = column_info(c);
  if (info.type != want)
    throw std::logic_error("column " + std::string(info.name) + " is " + std::string(column_type_name(info.type)) +
                           ", set as " + std::string(column_type_name(want)));
}
}  // namespace

void ResultRow::set_text(Column c, std::string value) {
  expect_type(c, ColumnType::text);
  cells_[index(c)].set = true;
  texts_[text_slot(c)] = std::move(value);
}

const std::string& ResultRow::text(Column c) const {
  static const std::string empty;
  const std::size_t slot = text_slot(c);
  return slot < kTextColumnCount ? texts_[slot] : empty;
}

void ResultRow::set_integer(Column c, std::int64_t value) {
  expect_type(c, ColumnType::integer);
  cells_[index(c)].set = true;
  cells_[index(c)].integer = value;
}

void ResultRow::set_count(Column c, std::uint64_t value) {
  expect_type(c, ColumnType::count);
  cells_[index(c)].set = true;
  cells_[index(c)].count = value;
}

void ResultRow::set_real(Column c, double value) {
  expect_type(c, ColumnType::real);
  cells_[index(c)].set = true;
  cells_[index(c)].real = value;
}

std::optional<std::int64_t> ResultRow::integer(Column c) const {
  const Cell& cell = cells_[index(c)];
  if (!cell.set || column_info(c).type != ColumnType::integer) return std::nullopt;
  return cell.integer;
}

std::uint64_t ResultRow::count(Column c) const {
  const Cell& cell = cells_[index(c)];
  return cell.set && column_info(c).type == ColumnType::count ? cell.count : 0;
}

std::optional<double> ResultRow::number(Column c) const {
  const Cell& cell = cells_[index(c)];
  if (!cell.set) return std::nullopt;
  switch (column_info(c).type) {
    case ColumnType::real: return cell.real;
    case ColumnType::integer: return static_cast<double>(cell.integer);
    case ColumnType::count: return static_cast<double>(cell.count);
    case ColumnType::text: return std::nullopt;
  }
  return std::nullopt;
}

void ResultRow::append_csv(std::string& line) const {
  // A row repeats some reals (one vehicle on one battery: flight_time_s,
  // makespan_s, sum_flight_time_s and total_time_s are one value): the
  // last few formatted are copied, not formatted again (the same bits, the
  // same text).
  struct Formatted {
    std::uint64_t bits;
    std::size_t size;
    char text[32];
  };
  Formatted recent[4];
  int used = 0, next = 0;
  for (const ColumnInfo& info : columns()) {
    const std::size_t i = index(info.id);
    if (i > 0) line += ',';
    const Cell& cell = cells_[i];
    if (!cell.set) continue;
    switch (info.type) {
      case ColumnType::text: append_csv_field(line, texts_[text_slot(static_cast<Column>(i))]); break;
      case ColumnType::integer: append_number(line, cell.integer); break;
      case ColumnType::count: append_number(line, cell.count); break;
      case ColumnType::real: {
        const std::uint64_t bits = std::bit_cast<std::uint64_t>(cell.real);
        int k = 0;
        while (k < used && recent[k].bits != bits) ++k;
        if (k < used) {
          line.append(recent[k].text, recent[k].size);
          break;
        }
        const std::size_t at = line.size();
        append_number(line, cell.real);
        Formatted& f = recent[used < 4 ? used++ : (next++ % 4)];
        f.bits = bits;
        f.size = std::min(sizeof f.text, line.size() - at);
        line.copy(f.text, f.size, at);
        break;
      }
    }
  }
  line += '\n';
}

namespace {
template <class T>
T parse_cell(const std::string& s, const ColumnInfo& info) {
  T v{};
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size())
    throw std::runtime_error("column " + std::string(info.name) + ": \"" + s + "\" is not " +
                             std::string(column_type_name(info.type)));
  return v;
}
}  // namespace

ResultRow row_from_cells(const std::vector<std::string>& header, const std::vector<std::string>& cells) {
  ResultRow row;
  for (std::size_t k = 0; k < header.size() && k < cells.size(); ++k) {
    const auto c = find_column(header[k]);
    if (!c) continue;
    const std::string& s = cells[k];
    const ColumnInfo& info = column_info(*c);
    if (s.empty() && info.type != ColumnType::text) continue;
    switch (info.type) {
      case ColumnType::text: row.set_text(*c, s); break;
      case ColumnType::integer: row.set_integer(*c, parse_cell<std::int64_t>(s, info)); break;
      case ColumnType::count: row.set_count(*c, parse_cell<std::uint64_t>(s, info)); break;
      case ColumnType::real:
        if (s == "nan" || s == "inf" || s == "-inf") row.set_real(*c, parse_special(s));
        else row.set_real(*c, parse_cell<double>(s, info));
        break;
    }
  }
  return row;
}

}  // namespace sarbench
