#include "result_format/result_row.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <stdexcept>

#include "result_format/csv_text.hpp"

namespace sarbench {

void ResultRow::wrong_type(Column c, ColumnType want) {
  const ColumnInfo& info = column_info(c);
  throw std::logic_error("column " + std::string(info.name) + " is " + std::string(column_type_name(info.type)) +
                         ", set as " + std::string(column_type_name(want)));
}

void ResultRow::reset() {
  set_.fill(0);
  for (std::string& t : texts_) t.clear();
  path.clear();
  vehicle_paths.clear();
  tree_edges.clear();
  progress.clear();
  curve.clear();
  csv_line.clear();
}

const std::string& ResultRow::text(Column c) const {
  static const std::string empty;
  const std::size_t slot = text_slot(c);
  return slot < kTextColumnCount ? texts_[slot] : empty;
}

std::optional<std::int64_t> ResultRow::integer(Column c) const {
  if (!has(c) || detail::kColumnTypes[index(c)] != ColumnType::integer) return std::nullopt;
  return cells_[index(c)].integer;
}

std::uint64_t ResultRow::count(Column c) const {
  return has(c) && detail::kColumnTypes[index(c)] == ColumnType::count ? cells_[index(c)].count : 0;
}

std::optional<double> ResultRow::number(Column c) const {
  if (!has(c)) return std::nullopt;
  const Cell& cell = cells_[index(c)];
  switch (detail::kColumnTypes[index(c)]) {
    case ColumnType::real: return cell.real;
    case ColumnType::integer: return static_cast<double>(cell.integer);
    case ColumnType::count: return static_cast<double>(cell.count);
    case ColumnType::text: return std::nullopt;
  }
  return std::nullopt;
}

void ResultRow::append_csv(std::string& line) const {
  // Written through a pointer into room reserved once for the longest the
  // row can be (a number at most kMaxNumberChars, a text cell quoted with
  // every character doubled): no capacity check per character.
  std::size_t room = kColumnCount + 1;
  for (const std::uint64_t word : set_) room += kMaxNumberChars * static_cast<std::size_t>(std::popcount(word));
  for (const std::string& t : texts_) room += 2 * t.size() + 2;
  const std::size_t start = line.size();
  line.resize(start + room);
  char* const first = line.data() + start;
  char* at = first;
  // A row repeats some reals (one vehicle on one battery: flight_time_s,
  // makespan_s, sum_flight_time_s and total_time_s are one value): the
  // last few formatted are copied, not formatted again (the same bits, the
  // same text).
  struct Formatted {
    std::uint64_t bits;
    const char* text;  // in this line, already written
    std::size_t size;
  };
  Formatted recent[4];
  int used = 0, next = 0;
  // The set cells in column order, from the set bits. Field i follows
  // exactly i commas: the unset columns before it are just their commas.
  std::size_t commas = 0;
  for (std::size_t w = 0; w < kSetWords; ++w)
    for (std::uint64_t word = set_[w]; word != 0; word &= word - 1) {
      const std::size_t i = 64 * w + static_cast<std::size_t>(std::countr_zero(word));
      at = std::fill_n(at, i - commas, ',');
      commas = i;
      const Cell& cell = cells_[i];
      switch (detail::kColumnTypes[i]) {
        case ColumnType::text: at = write_csv_field(at, texts_[detail::kTextSlots[i]]); break;
        case ColumnType::integer: at = write_number(at, cell.integer); break;
        case ColumnType::count: at = write_number(at, cell.count); break;
        case ColumnType::real: {
          const std::uint64_t bits = std::bit_cast<std::uint64_t>(cell.real);
          int k = 0;
          while (k < used && recent[k].bits != bits) ++k;
          if (k < used) {
            at = std::copy(recent[k].text, recent[k].text + recent[k].size, at);
            break;
          }
          char* const from = at;
          at = write_number(at, cell.real);
          recent[used < 4 ? used++ : (next++ % 4)] = {bits, from, static_cast<std::size_t>(at - from)};
          break;
        }
      }
    }
  at = std::fill_n(at, kColumnCount - 1 - commas, ',');
  *at++ = '\n';
  line.resize(start + static_cast<std::size_t>(at - first));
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
