// The sarbench command line. Exit codes: 0 success, 1 runtime or output
// failure, 2 bad input (usage, scenario, refusing to overwrite).
#include <CLI/CLI.hpp>
#include <cmath>
#include <csignal>
#include <fstream>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/analysis_commands.hpp"
#include "result_format/columns.hpp"
#include "app/registry_listing.hpp"
#include "analysis/plot/plots.hpp"
#include "core/energy/fixed_wing_power.hpp"
#include "core/energy/power_model.hpp"
#include "core/energy/vtol_power.hpp"
#include "core/energy/speed_curve.hpp"
#include "core/kinematics/fixed_wing_limits.hpp"
#include "core/kinematics/vtol_transitions.hpp"
#include "core/kinematics/vehicle_profile.hpp"
#include "experiments/runner/merge.hpp"
#include "experiments/runner/plan.hpp"
#include "experiments/plugins/plugin_loader.hpp"
#include "app/debug_faults.hpp"
#include "experiments/runner/process_pool.hpp"
#include "experiments/runner/runner.hpp"
#include "experiments/scenario/input_error.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/sinks/manifest.hpp"
#include "experiments/sweep/trial_space.hpp"
#include "result_format/results_layout.hpp"

namespace {

void print_warnings(const sarbench::Scenario& s) {
  for (const std::string& w : s.warnings) std::cerr << "sarbench: warning: " << w << "\n";
}

int cmd_validate(const std::vector<std::string>& files) {
  int rc = 0;
  for (const std::string& f : files) {
    try {
      const sarbench::Scenario s = sarbench::load_scenario(f);
      print_warnings(s);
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

// The energy model of each profile: hover power, endurance, and the
// optimum-speed curve (energy per metre against speed, one minimum).
// A fixed-wing profile's drag polar over its airspeed range.
void print_fixed_wing_energy(const std::string& name, const sarbench::VehicleProfile& p) {
  const sarbench::FixedWingPower m(p);
  const bool vtol = p.type == sarbench::VehicleType::vtol;
  std::printf("%s (%s, drag polar)\n", name.c_str(), vtol ? "vtol: rotor hover, transitions" : "fixed_wing");
  if (vtol) {
    const sarbench::PowerModel rotors(p);
    const sarbench::ForwardTransition f = sarbench::forward_transition(p);
    const sarbench::BackTransition b = sarbench::back_transition(p, p.airspeed_trim_m_s);
    std::printf("  hover: %.1f W electrical (momentum theory ideal %.1f W / figure of merit %.2f / efficiency %.3f)\n",
                rotors.hover_w(), rotors.ideal_hover_w(), p.figure_of_merit, p.motor_esc_efficiency);
    std::printf("  forward transition: %.1f s, %.1f m, %.0f J; back transition from trim: %.1f s, %.1f m, %.0f J\n",
                f.time_s, f.distance_m, sarbench::forward_transition_energy_j(rotors, p), b.time_s(), b.distance_m(),
                sarbench::back_transition_energy_j(rotors, p, p.airspeed_trim_m_s, {1.0, 0.0}));
  }
  double best_v = p.airspeed_min_m_s, best_jpm = 1e300, least_v = best_v, least_w = 1e300;
  for (double v = p.airspeed_min_m_s; v <= p.airspeed_max_m_s + 1e-9; v += 0.01) {
    const double w = m.level_w(v);
    if (w / v < best_jpm) best_jpm = w / v, best_v = v;
    if (w < least_w) least_w = w, least_v = v;
  }
  const double trim = m.level_w(p.airspeed_trim_m_s);
  const double tan_bank = std::tan(sarbench::deg_to_rad(p.max_bank_deg));
  std::printf("  level flight at trim %.1f m/s: %.1f W; in a %.0f degree banked turn %.1f W", p.airspeed_trim_m_s, trim,
              p.max_bank_deg, m.power_w(p.airspeed_trim_m_s, 0.0, tan_bank));
  if (vtol) std::printf("\n");  // it climbs and descends as a multirotor
  else
    std::printf("; climbing at %.1f m/s %.1f W\n", std::min(p.fw_climb_rate_m_s, 0.5 * p.airspeed_trim_m_s),
                m.power_w(p.airspeed_trim_m_s, std::min(p.fw_climb_rate_m_s, 0.5 * p.airspeed_trim_m_s)));
  std::printf("  battery %.1f Wh: %.1f min at trim, %.1f min at the best-endurance speed %.1f m/s (%.1f W), to empty; "
              "%.1f Wh usable above the %.0f %% reserve\n",
              p.battery_wh, p.battery_wh * 60.0 / trim, p.battery_wh * 60.0 / least_w, least_v, least_w,
              m.usable_j() / 3600.0, p.reserve_pct);
  std::printf("  best-range speed %.2f m/s in [%.0f, %.0f]: %.2f J/m (%.1f km per battery to empty)\n", best_v,
              p.airspeed_min_m_s, p.airspeed_max_m_s, best_jpm, p.battery_wh * 3.6 / best_jpm);
}

int cmd_profiles_energy(const std::string& svg_file) {
  for (const std::string& name : sarbench::profile_names()) {
    const sarbench::VehicleProfile p = *sarbench::find_profile(name);
    if (sarbench::cruises_as_plane(p)) {
      print_fixed_wing_energy(name, p);
      continue;
    }
    const sarbench::PowerModel m(p);
    const double max_speed = 20.0;
    const sarbench::SpeedPoint best = sarbench::best_range_speed(m, max_speed);
    std::printf("%s%s\n", name.c_str(), name == sarbench::kDefaultProfile ? " (default)" : "");
    std::printf("  hover: %.1f W electrical (momentum theory ideal %.1f W / figure of merit %.2f / efficiency %.3f)\n",
                m.hover_w(), m.ideal_hover_w(), p.figure_of_merit, p.motor_esc_efficiency);
    const sarbench::SpeedPoint longest = sarbench::best_endurance_speed(m, max_speed);
    std::printf("  battery %.1f Wh: %.1f min hovering, %.1f min at the best-endurance speed %.1f m/s (%.1f W), to empty; "
                "%.1f Wh usable above the %.0f %% reserve\n",
                p.battery_wh, p.battery_wh * 60.0 / m.hover_w(), p.battery_wh * 60.0 / longest.power_w,
                longest.speed_m_s, longest.power_w, m.usable_j() / 3600.0, p.reserve_pct);
    std::printf("  best-range speed %.2f m/s: %.1f W, %.2f J/m (%.1f km per battery to empty)%s\n", best.speed_m_s,
                best.power_w, best.j_per_m, p.battery_wh * 3.6 / best.j_per_m,
                best.speed_m_s > p.max_speed_xy_m_s ? "; above max_speed_xy_m_s" : "");
    std::printf("  %8s %9s %8s %12s\n", "speed", "power", "J/m", "measured J/m");
    for (const sarbench::SpeedPoint& s : sarbench::energy_per_metre(m, max_speed, 1.0))
      std::printf("  %6.1f m/s %7.1f W %8.2f %12.2f%s\n", s.speed_m_s, s.power_w, s.j_per_m,
                  sarbench::di_franco_iris_power_w(s.speed_m_s) / s.speed_m_s,
                  std::fabs(s.speed_m_s - std::round(best.speed_m_s)) < 0.5 ? "  <- minimum" : "");
  }
  std::printf("measured J/m: Di Franco & Buttazzo's Iris polynomial over speed, for comparison\n");
  if (!svg_file.empty()) {
    try {
      sarbench::write_file_atomically(
          svg_file, sarbench::plot_energy_curve_svg(*sarbench::find_profile(sarbench::kDefaultProfile), 20.0, {800, 500}));
    } catch (const sarbench::OutputError& e) {
      std::cerr << "sarbench: error: " << e.what() << "\n";
      return 1;
    }
  }
  return 0;
}

int cmd_profiles() {
  for (const std::string& name : sarbench::profile_names()) {
    const sarbench::VehicleProfile p = *sarbench::find_profile(name);
    std::cout << name << (name == sarbench::kDefaultProfile ? " (default)" : "");
    if (sarbench::cruises_as_plane(p))
      std::cout << "  vehicle_type=" << sarbench::vehicle_type_name(p.type) << "  turn radius at trim airspeed "
                << sarbench::turn_radius_m(p, p.airspeed_trim_m_s) << " m\n";
    else
      std::cout << "  corner_model=" << sarbench::corner_model_name(p.corner_model) << "\n";
    for (const sarbench::ProfileParameter& param : sarbench::profile_parameters())
      if (sarbench::parameter_applies(param, p.type))
        std::cout << "  " << param.name << " = " << p.*(param.field) << " " << param.unit << "    ["
                  << sarbench::parameter_source(param, p.type) << "]\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Under a file-size limit, writes must fail with EFBIG (reported, rows
  // kept) instead of the default SIGXFSZ killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  sarbench::register_debug_faults_if_enabled();
  // Hidden: a worker process of `run` (experiments/runner/process_pool.hpp).
  if (argc > 1 && std::string(argv[1]) == "__worker") return sarbench::worker_main({argv + 2, argv + argc});
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);

  CLI::App app{"sarbench: experiments and benchmarks for UAV search-and-rescue path planning"};
  app.set_version_flag("--version", sarbench::sarbench_version() + " (" + sarbench::git_commit() + ")");
  app.require_subcommand(1);
  app.add_flag_callback(
      "--data-dir",
      [] {
        const std::string dir = sarbench::data_dir();
        if (dir.empty()) throw CLI::RuntimeError("sarbench: error: no data directory (share/sarbench) found", 1);
        std::cout << dir << "\n";
        throw CLI::Success();
      },
      "Print the directory of the installed scenarios and schema (<prefix>/share/sarbench) and exit");
  std::vector<std::string> plugin_paths;
  auto add_plugin_option = [&](CLI::App* cmd) {
    cmd->add_option("--plugin", plugin_paths, "Load a plugin (shared library) that registers planners, patterns or generators; repeatable");
  };

  sarbench::RunOptions run_opts;
  std::string scenario_path;
  sarbench::ScenarioOverrides overrides;
  std::int64_t seeds = 0;
  std::string shard_text;
  auto add_overrides = [&](CLI::App* cmd) {
    cmd->add_option("--set", overrides.sets, "Override a scenario value: PATH=JSON, PATH a JSON pointer (/a/0/b) or a.0.b; repeatable");
    cmd->add_option("--seeds", seeds, "Override the number of seeds of every experiment")->check(CLI::PositiveNumber);
  };
  CLI::App* run = app.add_subcommand("run", "Run a scenario and write DIR/results.csv and DIR/manifest.json");
  run->add_option("scenario", scenario_path, "Scenario file (JSON)")->required();
  add_overrides(run);
  run->add_option("--shard", shard_text, "Run only the K-th of N slices of the trials (K/N, 1 <= K <= N)");
  run->add_flag("--resume", run_opts.resume, "Continue an interrupted run in DIR, skipping finished trials");
  run->add_flag("--quiet,-q", run_opts.quiet, "No progress on stderr");
  run->add_option("--out", run_opts.out_dir, "Output directory (default: results/<scenario name>)");
  run->add_option("--jobs,-j", run_opts.jobs, "Worker threads (default: all cores)")->check(CLI::Range(1u, 4096u));
  run->add_flag("--save-paths", run_opts.save_paths, "Write DIR/paths/<trial>.csv for every trial (a fleet: <trial>-v<k>.csv per vehicle)");
  run->add_flag("--save-trees", run_opts.save_trees, "Write DIR/trees/<trial>.csv (tree edges) for reach trials");
  run->add_flag("--save-curves", run_opts.save_curves,
                "Write DIR/curves/<trial>.csv (time_s,distance_m,pos) for coverage trials with a target");
  run->add_flag("--force", run_opts.force, "Overwrite existing results; allow huge sweeps");
  run->add_flag("--isolate", run_opts.isolate,
                "Run every trial in a worker process: a crash or hang is recorded in its row (status crash/timeout) "
                "and the run goes on");
  bool dry_run = false;
  run->add_flag("--dry-run", dry_run, "Same as `sarbench plan SCENARIO`: print the sweep axes, trial count and output size; run nothing");
  add_plugin_option(run);

  CLI::App* plan = app.add_subcommand("plan", "Print the sweep axes, trial count and output size; run nothing");
  plan->add_option("scenario", scenario_path, "Scenario file (JSON)")->required();
  add_overrides(plan);
  add_plugin_option(plan);

  sarbench::MergeOptions merge_opts;
  CLI::App* merge = app.add_subcommand("merge", "Merge the shard directories of one run into DIR/results.csv");
  merge->add_option("dirs", merge_opts.shard_dirs, "Shard results directories")->required();
  merge->add_option("--out", merge_opts.out_dir, "Output directory")->required();
  merge->add_flag("--force", merge_opts.force, "Overwrite an existing output directory");

  std::vector<std::string> validate_files;
  CLI::App* validate = app.add_subcommand("validate", "Check scenario files without running them");
  validate->add_option("files", validate_files, "Scenario files")->required();
  add_plugin_option(validate);

  CLI::App* profiles = app.add_subcommand("profiles", "List vehicle profiles and their parameters");
  bool profiles_energy = false;
  std::string profiles_svg;
  profiles->add_flag("--energy", profiles_energy,
                     "Print each profile's power model: hover power, endurance, energy per metre against speed "
                     "(a fixed-wing's drag polar: level, turn and climb power, endurance, best range)");
  profiles->add_option("--svg", profiles_svg, "With --energy: also plot the default profile's curve into FILE (SVG)");
  CLI::App* columns = app.add_subcommand("columns", "Print the results.csv column table (Markdown)");
  CLI::App* planners = app.add_subcommand("planners", "List the planners (built in and from plugins) and their parameters");
  CLI::App* patterns = app.add_subcommand("patterns", "List the coverage patterns and their parameters");
  CLI::App* generators = app.add_subcommand("generators", "List the world generators and their parameters");
  CLI::App* objectives =
      app.add_subcommand("objectives", "List the objectives a \"best\" sweep direction minimises (best_angle_objective)");
  for (CLI::App* cmd : {planners, patterns, generators, objectives}) add_plugin_option(cmd);

  sarbench::AnalysisCommands analysis(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::Success& e) {  // --data-dir
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {  // --data-dir without a data directory
    std::cerr << e.what() << "\n";
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    std::cerr << "sarbench: error: " << e.what() << " (see sarbench --help)\n";
    return 2;
  }

  try {
    if (seeds > 0) overrides.seeds = seeds;
    // Before any scenario is read, so that it may name what they register.
    for (const std::string& p : plugin_paths) sarbench::load_plugin(p);
    if (*planners || *patterns || *generators || *objectives) {
      if (*planners) sarbench::list_planners(std::cout);
      if (*patterns) sarbench::list_patterns(std::cout);
      if (*generators) sarbench::list_generators(std::cout);
      if (*objectives) sarbench::list_objectives(std::cout);
      sarbench::list_plugins(std::cout);
      return 0;
    }
    if (*validate) return cmd_validate(validate_files);
    if (*plan || (*run && dry_run)) {
      const sarbench::Scenario s = sarbench::load_scenario(scenario_path, overrides);
      print_warnings(s);
      sarbench::print_plan(s, std::cout);
      return 0;
    }
    if (*merge) {
      merge_opts.command_line = command_line;
      const sarbench::RunStats stats = sarbench::merge_shards(merge_opts);
      std::cerr << "sarbench: merged " << merge_opts.shard_dirs.size() << " shard(s), " << stats.trials << " rows into "
                << stats.results_csv << "\n";
      return 0;
    }
    if (*profiles) return profiles_energy ? cmd_profiles_energy(profiles_svg) : cmd_profiles();
    if (*columns) {
      std::cout << sarbench::columns_markdown();
      return 0;
    }
    if (analysis.selected()) return analysis.run();
    if (*run) {
      run_opts.command_line = command_line;
      std::error_code ec;
      const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
      // SARBENCH_WORKERS=0: no worker processes (a diagnostic; OMPL trials then take turns in threads).
      const char* workers_env = std::getenv("SARBENCH_WORKERS");
      if (!ec && !(workers_env && std::string(workers_env) == "0")) {
        run_opts.worker_command = {exe.string(), "__worker", "--scenario", scenario_path};
        for (const std::string& s : overrides.sets) run_opts.worker_command.insert(run_opts.worker_command.end(), {"--set", s});
        if (overrides.seeds) run_opts.worker_command.insert(run_opts.worker_command.end(), {"--seeds", std::to_string(*overrides.seeds)});
        for (const std::string& p : plugin_paths)
          run_opts.worker_command.insert(run_opts.worker_command.end(), {"--plugin", std::filesystem::absolute(p).string()});
      }
      if (!shard_text.empty()) run_opts.shard = sarbench::parse_shard(shard_text);
      const sarbench::Scenario s = sarbench::load_scenario(scenario_path, overrides);
      print_warnings(s);
      const sarbench::RunStats stats = sarbench::run_scenario(s, run_opts, std::cout);
      if (stats.already_complete) {
        std::cerr << "sarbench: the run in " << std::filesystem::path(stats.results_csv).parent_path().string()
                  << " is already complete; nothing to do\n";
        return 0;
      }
      std::cerr << "sarbench: " << stats.trials << " trial(s): " << stats.ok << " ok, " << stats.failed << " failed, "
                << stats.timeout << " timeout, " << stats.errors << " error";
      if (stats.crash || stats.memory) std::cerr << ", " << stats.crash << " crash, " << stats.memory << " memory";
      if (stats.terrain)
        std::cerr << ", " << stats.terrain << " terrain (lower than min_clearance_m above the ground: where, in `error`)";
      std::cerr << "; results in " << stats.results_csv;
      // Warnings scroll away above a long run: the summary counts them.
      if (!s.warnings.empty()) std::cerr << "; " << s.warnings.size() << " warning(s) when reading the scenario, above";
      std::cerr << "\n";
      if (stats.trials > 0 && stats.ok == 0) {
        // Nothing measured: a script or scheduler must not take this for success.
        std::cerr << "sarbench: error: no trial ended ok (all " << stats.trials
                  << " failed or errored); see the status and error columns of " << stats.results_csv << "\n";
        return 1;
      }
      return 0;
    }
  } catch (const sarbench::InputError& e) {
    std::cerr << "sarbench: error: " << e.what() << "\n";
    return 2;
  } catch (const sarbench::Interrupted& e) {
    std::cerr << "sarbench: " << e.what() << "\n";
    return 130;
  } catch (const sarbench::OutputError& e) {
    std::cerr << "sarbench: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "sarbench: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
