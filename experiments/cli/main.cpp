// The sarbench command line. Exit codes: 0 success, 1 runtime or output
// failure, 2 bad input (usage, scenario, refusing to overwrite).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "analysis/cli/analysis_commands.hpp"
#include "core/coverage/pattern.hpp"
#include "core/kinematics/vehicle_profile.hpp"
#include "experiments/runner/runner.hpp"
#include "experiments/scenario/input_error.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/sinks/manifest.hpp"
#include "experiments/sweep/trial_space.hpp"

namespace {

int cmd_validate(const std::vector<std::string>& files) {
  int rc = 0;
  for (const std::string& f : files) {
    try {
      const sarbench::Scenario s = sarbench::load_scenario(f);
      const sarbench::TrialSpace space(s);
      if (space.size() > sarbench::kMaxTrialsWithoutForce)
        throw sarbench::InputError(f, "/experiments",
                                   "the scenario expands to " + std::to_string(space.size()) +
                                       " trials, more than the limit of " +
                                       std::to_string(sarbench::kMaxTrialsWithoutForce) + " (run it with --force)");
      std::cout << f << ": ok (" << s.experiments.size() << " experiment(s), " << space.size() << " trial(s))\n";
    } catch (const sarbench::InputError& e) {
      std::cerr << "sarbench: error: " << e.what() << "\n";
      rc = 2;
    }
  }
  return rc;
}

int cmd_profiles() {
  for (const std::string& name : sarbench::profile_names()) {
    const sarbench::VehicleProfile p = *sarbench::find_profile(name);
    std::cout << name << (name == sarbench::kDefaultProfile ? " (default)" : "")
              << "  corner_model=" << sarbench::corner_model_name(p.corner_model) << "\n";
    for (const sarbench::ProfileParameter& param : sarbench::profile_parameters())
      std::cout << "  " << param.name << " = " << p.*(param.field) << " " << param.unit << "    [" << param.source
                << "]\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);

  CLI::App app{"sarbench: experiments and benchmarks for UAV search-and-rescue path planning"};
  app.set_version_flag("--version", sarbench::sarbench_version() + " (" + sarbench::git_commit() + ")");
  app.require_subcommand(1);

  sarbench::RunOptions run_opts;
  std::string scenario_path;
  CLI::App* run = app.add_subcommand("run", "Run a scenario and write DIR/results.csv and DIR/manifest.json");
  run->add_option("scenario", scenario_path, "Scenario file (JSON)")->required();
  run->add_option("--out", run_opts.out_dir, "Output directory (default: results/<scenario name>)");
  run->add_option("--jobs,-j", run_opts.jobs, "Worker threads (default: all cores)")->check(CLI::Range(1u, 4096u));
  run->add_flag("--save-paths", run_opts.save_paths, "Write DIR/paths/<trial>.csv for every trial");
  run->add_flag("--save-trees", run_opts.save_trees, "Write DIR/trees/<trial>.csv (tree edges) for reach trials");
  run->add_flag("--force", run_opts.force, "Overwrite existing results; allow huge sweeps");

  std::vector<std::string> validate_files;
  CLI::App* validate = app.add_subcommand("validate", "Check scenario files without running them");
  validate->add_option("files", validate_files, "Scenario files")->required();

  CLI::App* profiles = app.add_subcommand("profiles", "List vehicle profiles and their parameters");

  sarbench::AnalysisCommands analysis(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "sarbench: error: " << e.what() << " (see sarbench --help)\n";
    return 2;
  }

  try {
    if (*validate) return cmd_validate(validate_files);
    if (*profiles) return cmd_profiles();
    if (analysis.selected()) return analysis.run();
    if (*run) {
      run_opts.command_line = command_line;
      const sarbench::Scenario s = sarbench::load_scenario(scenario_path);
      const sarbench::RunStats stats = sarbench::run_scenario(s, run_opts, std::cout);
      std::cerr << "sarbench: " << stats.trials << " trial(s): " << stats.ok << " ok, " << stats.failed << " failed, "
                << stats.timeout << " timeout, " << stats.errors << " error; results in " << stats.results_csv << "\n";
      return 0;
    }
  } catch (const sarbench::InputError& e) {
    std::cerr << "sarbench: error: " << e.what() << "\n";
    return 2;
  } catch (const sarbench::OutputError& e) {
    std::cerr << "sarbench: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "sarbench: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
