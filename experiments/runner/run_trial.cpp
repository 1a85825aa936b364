#include "experiments/runner/run_trial.hpp"

#include <chrono>
#include <exception>

#include "core/coverage/pattern.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/path/path_metrics.hpp"

namespace sarbench {

namespace {

void fill_identity(const Trial& t, ResultRow& row) {
  row.experiment = t.experiment->name;
  row.trial = t.index;
  row.seed = t.seed;
  row.kind = t.kind;
  row.algorithm = t.algorithm;
  row.seed_index = t.seed_index;
  row.profile = t.profile.name;
  row.params = t.params;
}

ResultRow run_coverage(const Trial& t, bool keep_path) {
  ResultRow row;
  fill_identity(t, row);
  row.region = t.region->name;
  row.home = t.region->home.label();
  row.length_m = t.rectangle.length_m;
  row.breadth_m = t.rectangle.breadth_m;
  row.sweep_width_m = t.sweep_width_m;
  row.altitude_m = t.altitude_m;
  row.speed_m_s = t.speed_m_s;
  const auto start = std::chrono::steady_clock::now();
  std::vector<Vec3> path = generate_pattern(t.pattern, t.rectangle, t.sweep_width_m, t.altitude_m);
  const MissionTiming timing = time_mission(t.home, path, t.speed_m_s, t.profile);
  row.plan_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  row.status = "ok";
  row.waypoints = static_cast<std::int64_t>(path.size());
  row.path_length_m = path_length(path);
  row.turns = count_turns(path);
  row.mission_time_s = timing.mission_time_s;
  row.rtl_time_s = timing.rtl_time_s;
  row.flight_time_s = timing.flight_time_s;
  if (keep_path) row.path = std::move(path);
  return row;
}

}  // namespace

ResultRow run_trial(const Trial& trial, bool keep_path) {
  try {
    return run_coverage(trial, keep_path);
  } catch (const std::exception& e) {
    ResultRow row;
    fill_identity(trial, row);
    if (trial.region) row.region = trial.region->name;
    row.status = "error";
    row.error = e.what();
    return row;
  }
}

}  // namespace sarbench
