#include "experiments/runner/run_trial.hpp"

#include <exception>
#include <new>

namespace sarbench {

void fill_identity(const Trial& t, ResultRow& row) {
  row.set_text(Column::experiment, t.experiment->name);
  row.set_count(Column::trial, t.index);
  row.set_count(Column::seed, t.seed);
  row.set_text(Column::kind, t.experiment->kind->name());
  row.set_text(Column::algorithm, t.algorithm);
  row.set_count(Column::seed_index, t.seed_index);
  row.set_text(Column::profile, t.profile.name);
  row.set_text(Column::params, t.params);
  t.experiment->spec->fill_identity(t, row);
}

void run_trial(const Trial& trial, const RunFlags& flags, ResultRow& row) {
  row.reset();
  fill_identity(trial, row);
  auto failed = [&](std::string_view status, std::string_view error) {
    row.reset();
    fill_identity(trial, row);
    row.set_text(Column::status, status);
    row.set_text(Column::error, error);
    row.set_real(Column::plan_time_ms, 0.0);
  };
  try {
    trial.experiment->spec->run(trial, flags, row);
  } catch (const std::bad_alloc&) {
    // Under a worker's memory_limit_mb (or a real shortage): status memory.
    failed("memory", "allocation failed (memory_limit_mb)");
  } catch (const std::exception& e) {
    failed("error", e.what());
  }
}

ResultRow run_trial(const Trial& trial, const RunFlags& flags) {
  ResultRow row;
  run_trial(trial, flags, row);
  return row;
}

}  // namespace sarbench
