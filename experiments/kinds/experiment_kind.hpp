#pragma once
// The interface behind each experiment kind (coverage, reach, ...). A kind
// parses and validates its part of the scenario into a KindSpec; the spec
// declares its sweep axes once, decodes a point of the sweep into a typed
// recipe (nothing is parsed at run time), derives the trial's seed, runs
// the trial and says how the run summary shows it. Expansion, decoding,
// `plan` and the summary iterate what the spec declares; nothing outside
// the kind registry compares kind names.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/kinematics/vehicle_profile.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "experiments/scenario/scenario.hpp"
#include "result_format/columns.hpp"
#include "result_format/result_row.hpp"

namespace sarbench {

// A trial's typed inputs, made by its kind at expansion time.
struct TrialRecipe {
  virtual ~TrialRecipe() = default;
};

// One point of the sweep.
struct Trial {
  std::uint64_t index = 0;  // position in the scenario's trial order
  const ExperimentSpec* experiment = nullptr;
  std::uint64_t seed_index = 0;
  std::uint64_t seed = 0;     // from the scenario seed and the trial's identity
  std::string algorithm;      // pattern or planner name
  std::string params;         // "name=value;..." of swept and given parameters
  VehicleProfile profile;     // preset with overrides applied
  std::shared_ptr<const TrialRecipe> recipe;

  void add_param(const std::string& name, double value);
  void add_label(const std::string& label);  // "a=b;c=d" pieces
};

// One sweep axis as `plan` shows it.
struct SweepAxisInfo {
  std::string name;
  std::uint64_t size = 1;
  bool enters_seed = true;  // changing the value changes the trial seed
};

struct RunFlags {
  bool keep_path = false;  // --save-paths
  bool keep_tree = false;  // --save-trees
  bool keep_curve = false;  // --save-curves (coverage trials with a target)
};

// Whether a trial runs in a worker process (experiments/runner/
// process_pool.hpp) and the guards put on it there.
struct TrialIsolation {
  bool process = false;          // false: a thread of the runner runs it
  double time_limit_s = 0.0;     // > 0: killed after this plus a grace period (status timeout)
  double memory_limit_mb = 0.0;  // > 0: address space the trial may add (status memory)
};

// How the run summary groups and aggregates this kind's rows.
struct SummaryStyle {
  enum class Aggregate { mean, median_iqr };
  std::vector<Column> group_by;
  struct Metric {
    Column column;
    int decimals;
  };
  std::vector<Metric> metrics;
  Aggregate aggregate = Aggregate::mean;
};

class KindSpec {
 public:
  virtual ~KindSpec() = default;
  virtual const ExperimentKind& kind() const = 0;
  // Sweep axes, outermost first; the seeds axis follows them.
  virtual std::vector<SweepAxisInfo> axes() const = 0;
  // Fills the trial (algorithm, params, profile, seed, recipe) from one
  // digit per axis and the seed index.
  virtual void decode(const std::vector<std::uint64_t>& digits, Trial& trial) const = 0;
  // The kind's identity and parameter columns (region, sizes, ...).
  virtual void fill_identity(const Trial& trial, ResultRow& row) const = 0;
  // Runs the trial into `row` (identity already filled). May throw: the
  // runner records an `error` row.
  virtual void run(const Trial& trial, const RunFlags& flags, ResultRow& row) const = 0;
  // The metric columns a row of this kind fills (plan's size estimate).
  virtual std::vector<Column> metric_columns() const = 0;
  virtual SummaryStyle summary() const = 0;
  // Kinds whose trials use process-wide state, or that want crash and hang
  // isolation, ask for a worker process here.
  virtual TrialIsolation isolation(const Trial&) const { return {}; }
};

struct GeoContext;

// What a kind's parser may need from the rest of the scenario.
struct KindContext {
  std::uint64_t scenario_seed = 0;
  std::string experiment;  // name
  const VehicleSpec* vehicle = nullptr;
  GeoContext* geo = nullptr;  // the scenario file, its geodetic origin (experiments/areas)
  std::vector<std::string>* warnings = nullptr;  // one line each, printed by the CLI (Scenario::warnings)
};

class ExperimentKind {
 public:
  virtual ~ExperimentKind() = default;
  virtual std::string_view name() const = 0;
  // Keys the experiment object may hold beyond the common ones (name,
  // kind, seeds, vehicle, reference).
  virtual std::vector<std::string> keys() const = 0;
  // Validates the experiment; throws InputError through the reader.
  virtual std::shared_ptr<const KindSpec> parse(const JsonReader& experiment, const KindContext& context) const = 0;
};

// The registered kinds: one per file kinds/<name>_kind.cpp, which defines
// `const ExperimentKind& <name>_kind()` (the list is generated from the
// file names by experiments/CMakeLists.txt, sorted by name).
const std::vector<const ExperimentKind*>& experiment_kinds();
const ExperimentKind* find_experiment_kind(std::string_view name);
std::vector<std::string> experiment_kind_names();

// Kinds other kinds build on (the generated list declares every kind).
const ExperimentKind& coverage_kind();
const ExperimentKind& reach_kind();
const ExperimentKind& mission_kind();

}  // namespace sarbench
