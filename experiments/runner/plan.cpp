#include "experiments/runner/plan.hpp"

#include <algorithm>
#include <cstdio>
#include <ostream>

#include "experiments/runner/run_trial.hpp"
#include "experiments/sweep/trial_space.hpp"
#include "result_format/csv_text.hpp"

namespace sarbench {

namespace {

// A row with this trial's identity and, in every metric column its kind
// fills, a value of typical width (full precision doubles), for sizing the
// CSV without running the trial.
std::size_t estimated_row_bytes(const Trial& t) {
  ResultRow r;
  fill_identity(t, r);
  r.set_text(Column::status, "ok");
  r.set_real(Column::plan_time_ms, 0.012345);
  for (Column c : t.experiment->spec->metric_columns()) {
    switch (column_info(c).type) {
      case ColumnType::real: r.set_real(c, 123.45678901234567); break;
      case ColumnType::integer: r.set_integer(c, 1234); break;
      case ColumnType::count: r.set_count(c, 1234); break;
      case ColumnType::text: r.set_text(c, "text"); break;
    }
  }
  return csv_row_line(r).size();
}

std::string human_bytes(double b) {
  const char* units[] = {"B", "KB", "MB", "GB", "TB"};
  int u = 0;
  while (b >= 1000.0 && u < 4) b /= 1000.0, ++u;
  char buf[32];
  std::snprintf(buf, sizeof buf, u ? "%.1f %s" : "%.0f %s", b, units[u]);
  return buf;
}

}  // namespace

void print_plan(const Scenario& scenario, std::ostream& out) {
  const TrialSpace space(scenario);
  out << "scenario " << scenario.name << " (" << scenario.source_file << ", hash " << scenario.hash << ")\n";
  std::string current;
  for (const SweepAxis& a : space.axes()) {
    if (a.experiment != current) {
      current = a.experiment;
      out << "experiment " << current << "\n";
    }
    out << "  " << a.info.name << ": " << a.info.size << (a.info.size == 1 ? " value" : " values")
        << (a.info.enters_seed ? "" : " (not in the seed)") << "\n";
  }
  out << "trials: " << space.size() << "\n";
  // Average row size over up to 1000 trials spread evenly over the space.
  const std::uint64_t n = space.size();
  const std::uint64_t samples = std::min<std::uint64_t>(n, 1000);
  double bytes = 0.0;
  for (std::uint64_t k = 0; k < samples; ++k) bytes += static_cast<double>(estimated_row_bytes(space.trial(k * n / samples)));
  const double per_row = samples ? bytes / static_cast<double>(samples) : 0.0;
  out << "estimated results.csv size: " << human_bytes(static_cast<double>(csv_header_line().size()) + per_row * static_cast<double>(n))
      << " (about " << static_cast<long long>(per_row + 0.5) << " bytes a row)\n";
  if (n > kMaxTrialsWithoutForce)
    out << "note: more than " << kMaxTrialsWithoutForce << " trials; `sarbench run` needs --force\n";
}

}  // namespace sarbench
