#include "experiments/runner/summary_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <ostream>

#include "core/random/rng.hpp"
#include "result_format/shortest_double.hpp"

namespace sarbench {

namespace {

// A key cell: text as it is, a number as its 8 bytes (compared per row,
// so not formatted there), unset as empty.
std::string key_cell(const ResultRow& row, Column c) {
  if (column_info(c).type == ColumnType::text) return row.text(c);
  const std::optional<double> v = row.number(c);
  if (!v) return "";
  std::string bytes(sizeof(double), '\0');
  std::memcpy(bytes.data(), &*v, sizeof(double));
  return bytes;
}

// Whether the row's cell is `cell` (as key_cell makes it), without making it.
bool same_cell(const ResultRow& row, Column c, const std::string& cell) {
  if (column_info(c).type == ColumnType::text) return row.text(c) == cell;
  const std::optional<double> v = row.number(c);
  if (!v) return cell.empty();
  return cell.size() == sizeof(double) && std::memcmp(cell.data(), &*v, sizeof(double)) == 0;
}

// A hash of the row's key cells: each cell's own hash (a number's by its
// 8 bytes, so equal keys as key_cell makes them hash alike), combined in
// column order.
std::uint64_t key_hash(const ResultRow& row, const std::vector<Column>& key) {
  std::uint64_t h = 0x9E3779B97F4A7C15ULL;
  const auto mix = [&h](std::uint64_t v) {
    h ^= v + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
  };
  for (Column c : key) {
    if (column_info(c).type == ColumnType::text) {
      mix(std::hash<std::string>{}(row.text(c)));
    } else if (const std::optional<double> v = row.number(c)) {
      std::uint64_t bits;
      std::memcpy(&bits, &*v, sizeof bits);
      std::uint64_t state = bits;
      mix(splitmix64(state));
    } else {
      mix(0x5bd1e995ULL);
    }
  }
  return h;
}

// The key cell as printed: a number as its shortest decimal.
std::string shown_cell(const std::string& cell, Column c) {
  if (column_info(c).type == ColumnType::text || cell.size() != sizeof(double)) return cell;
  double v;
  std::memcpy(&v, cell.data(), sizeof(double));
  char buf[40];
  return std::string(buf, write_shortest(buf, v));
}

}  // namespace

void SummaryTable::Metric::add(double v, bool keep) {
  sum += v;
  ++n;
  whole = whole && std::floor(v) == v;
  if (!keep) return;
  ++seen;
  if (kept.size() < kKeep) {
    kept.push_back(v);
    return;
  }
  // Reservoir sampling with a fixed generator: deterministic for a given row order.
  std::uint64_t state = seen;
  const std::uint64_t j = splitmix64(state) % seen;
  if (j < kKeep) kept[j] = v;
}

SummaryTable::SummaryTable(const Scenario& scenario) {
  for (const ExperimentSpec& e : scenario.experiments) {
    const std::string kind(e.kind->name());
    if (by_kind_.count(kind)) continue;
    by_kind_[kind] = sections_.size();
    Section s{kind, e.spec->summary(), {}, {}, {}};
    s.key = s.style.group_by;
    for (const ColumnInfo& c : columns())
      if (c.role == ColumnRole::parameter && c.id != Column::kind &&
          std::find(s.key.begin(), s.key.end(), c.id) == s.key.end())
        s.key.push_back(c.id);
    sections_.push_back(std::move(s));
  }
}

void SummaryTable::add(const ResultRow& row) {
  const std::string& kind = row.text(Column::kind);
  if (!last_section_ || last_section_->kind != kind) {
    const auto it = by_kind_.find(kind);
    if (it == by_kind_.end()) return;  // a row of another scenario (never from the runner)
    last_section_ = &sections_[it->second];
  }
  Section& s = *last_section_;
  const auto matches = [&](const Group& g) {
    for (std::size_t i = 0; i < s.key.size(); ++i)
      if (!same_cell(row, s.key[i], g.key[i])) return false;
    return true;
  };
  const auto [first, fresh] = s.first_with_hash.try_emplace(key_hash(row, s.key), s.groups.size());
  Group* group = nullptr;
  if (!fresh) {
    std::size_t i = first->second;
    for (;;) {
      if (matches(s.groups[i])) {
        group = &s.groups[i];
        break;
      }
      if (s.groups[i].next_same_hash == SIZE_MAX) {
        s.groups[i].next_same_hash = s.groups.size();
        break;
      }
      i = s.groups[i].next_same_hash;
    }
  }
  if (group == nullptr) {
    group = &s.groups.emplace_back();
    group->key.reserve(s.key.size());
    for (Column c : s.key) group->key.push_back(key_cell(row, c));
    group->metrics.resize(s.style.metrics.size());
  }
  Group& g = *group;
  ++g.trials;
  if (row.text(Column::status) != "ok") return;
  ++g.ok;
  const bool keep = s.style.aggregate == SummaryStyle::Aggregate::median_iqr;
  for (std::size_t m = 0; m < s.style.metrics.size(); ++m)
    if (const auto v = row.number(s.style.metrics[m].column)) g.metrics[m].add(*v, keep);
}

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(pos);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// Counts print as integers: a mean of whole numbers that is itself whole
// prints without decimals.
std::string mean_text(double mean, bool whole, int decimals) {
  if (whole && std::floor(mean) == mean) return fixed(mean, 0);
  return fixed(mean, decimals);
}

}  // namespace

void SummaryTable::print_section(const Section& s, std::ostream& out) const {
  const bool median = s.style.aggregate == SummaryStyle::Aggregate::median_iqr;
  // The style's columns, and the other parameters that vary between groups.
  std::vector<std::size_t> shown;
  for (std::size_t i = 0; i < s.key.size(); ++i) {
    bool varies = i < s.style.group_by.size();
    for (auto it = s.groups.begin(); !varies && it != s.groups.end(); ++it)
      varies = it->key[i] != s.groups.front().key[i];
    if (varies) shown.push_back(i);
  }
  std::vector<std::string> header;
  for (std::size_t i : shown) header.emplace_back(column_info(s.key[i]).name);
  header.push_back("trials");
  header.push_back(median ? "success" : "ok");
  for (const auto& m : s.style.metrics)
    header.push_back(std::string(column_info(m.column).name) + (median ? " median [IQR]" : ""));
  const std::size_t key_columns = shown.size();

  std::vector<const Group*> groups;
  for (const Group& g : s.groups) {
    if (groups.size() == kMaxLines) break;
    groups.push_back(&g);
  }
  std::vector<std::vector<std::string>> lines;
  const std::size_t more = s.groups.size() - groups.size();
  for (const Group* g : groups) {
    std::vector<std::string> line;
    for (std::size_t i : shown) line.push_back(g->key[i].empty() ? "-" : shown_cell(g->key[i], s.key[i]));
    line.push_back(std::to_string(g->trials));
    if (median)
      line.push_back(fixed(g->trials ? 100.0 * static_cast<double>(g->ok) / static_cast<double>(g->trials) : 0.0, 0) + " %");
    else
      line.push_back(std::to_string(g->ok));
    for (std::size_t m = 0; m < s.style.metrics.size(); ++m) {
      const Metric& x = g->metrics[m];
      const int d = s.style.metrics[m].decimals;
      if (x.n == 0) {
        line.push_back("-");
      } else if (median) {
        const int dd = x.whole ? 0 : d;
        line.push_back(fixed(quantile(x.kept, 0.5), dd) + " [" + fixed(quantile(x.kept, 0.25), dd) + ", " +
                       fixed(quantile(x.kept, 0.75), dd) + "]");
      } else {
        line.push_back(mean_text(x.sum / static_cast<double>(x.n), x.whole, d));
      }
    }
    lines.push_back(std::move(line));
  }
  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    width[c] = header[c].size();
    for (const auto& l : lines) width[c] = std::max(width[c], l[c].size());
  }
  auto emit = [&](const std::vector<std::string>& cells) {
    std::string text;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c) text += "  ";
      const std::string pad(width[c] - cells[c].size(), ' ');
      // Names left-aligned; numbers right-aligned (median cells left).
      const bool left = c < key_columns || (median && c >= key_columns + 2);
      text += left ? cells[c] + (c + 1 < cells.size() ? pad : "") : pad + cells[c];
    }
    out << text << "\n";
  };
  emit(header);
  for (const auto& l : lines) emit(l);
  if (more) out << "(and " << more << " more groups; `sarbench report` on the results lists every group)\n";
  if (median)
    out << "(medians and interquartile ranges over the successful trials)\n";
  else if (std::any_of(groups.begin(), groups.end(), [](const Group* g) { return g->trials > 1; }))
    out << "(metrics are means over the ok trials of each group)\n";
}

void SummaryTable::print(std::ostream& out) const {
  std::vector<const Section*> present;
  for (const Section& s : sections_)
    if (!s.groups.empty()) present.push_back(&s);
  for (std::size_t i = 0; i < present.size(); ++i) {
    if (i) out << "\n";
    print_section(*present[i], out);
  }
}

}  // namespace sarbench
