#include "experiments/runner/run_trial.hpp"

#include <exception>
#include <new>

namespace sarbench {

void fill_identity(const Trial& t, ResultRow& row) {
  row.set_text(Column::experiment, t.experiment->name);
  row.set_count(Column::trial, t.index);
  row.set_count(Column::seed, t.seed);
  row.set_text(Column::kind, std::string(t.experiment->kind->name()));
  row.set_text(Column::algorithm, t.algorithm);
  row.set_count(Column::seed_index, t.seed_index);
  row.set_text(Column::profile, t.profile.name);
  row.set_text(Column::params, t.params);
  t.experiment->spec->fill_identity(t, row);
}

ResultRow run_trial(const Trial& trial, const RunFlags& flags) {
  ResultRow row;
  fill_identity(trial, row);
  try {
    trial.experiment->spec->run(trial, flags, row);
  } catch (const std::bad_alloc&) {
    // Under a worker's memory_limit_mb (or a real shortage): status memory.
    ResultRow failed;
    fill_identity(trial, failed);
    failed.set_text(Column::status, "memory");
    failed.set_text(Column::error, "allocation failed (memory_limit_mb)");
    failed.set_real(Column::plan_time_ms, 0.0);
    return failed;
  } catch (const std::exception& e) {
    ResultRow failed;
    fill_identity(trial, failed);
    failed.set_text(Column::status, "error");
    failed.set_text(Column::error, e.what());
    failed.set_real(Column::plan_time_ms, 0.0);
    return failed;
  }
  return row;
}

}  // namespace sarbench
