#include "experiments/runner/plan.hpp"

#include <algorithm>
#include <cstdio>
#include <ostream>

#include "experiments/runner/result_row.hpp"
#include "experiments/runner/run_trial.hpp"
#include "experiments/sinks/csv_writer.hpp"
#include "experiments/sweep/trial_space.hpp"

namespace sarbench {

namespace {

// A row with this trial's identity and metric cells of typical width (full
// precision doubles), for sizing the CSV without running the trial.
std::size_t estimated_row_bytes(const Trial& t) {
  ResultRow r;
  fill_identity(t, r);
  r.status = "ok";
  const double typical = 123.45678901234567;
  r.path_length_m = r.mission_time_s = r.flight_time_s = typical;
  r.plan_time_ms = 0.012345;
  r.waypoints = r.turns = 123;
  if (t.kind == "reach") {
    r.iterations = r.tree_nodes = r.collision_checks = 1234;
    r.walk_length_m = r.min_clearance_m = typical;
  } else {
    r.rtl_time_s = typical;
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
    out << "  " << a.name << ": " << a.size << (a.size == 1 ? " value" : " values") << "\n";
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
