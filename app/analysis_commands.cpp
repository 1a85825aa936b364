#include "app/analysis_commands.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "analysis/analysis_error.hpp"
#include "analysis/columns.hpp"
#include "analysis/compare/compare.hpp"
#include "analysis/export/ompl_benchmark_log.hpp"
#include "core/mission/mission_files.hpp"
#include "analysis/mission/mission_gis.hpp"
#include "app/figure_format.hpp"
#include "analysis/plot/plots.hpp"
#include "analysis/plot/trial_artifacts.hpp"
#include "analysis/report/report.hpp"
#include "analysis/report/report_html.hpp"
#include "analysis/report/vega_bundle.hpp"
#include "app/trial_scenes.hpp"
#include "experiments/scenario/input_error.hpp"
#include "result_format/output_error.hpp"
#include "result_format/results_layout.hpp"

namespace sarbench {

namespace {

// Thrown when the output cannot be written: exit code 1, not 2.
struct OutputFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void write_output(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text;
    return;
  }
  try {
    write_file_atomically(path, text);
  } catch (const OutputError& e) {
    throw OutputFailure(e.what());
  }
}

std::vector<ResultsSet> load_all(const std::vector<std::string>& paths) {
  std::vector<ResultsSet> sets;
  for (const std::string& p : paths) sets.push_back(load_results(p));
  return sets;
}

std::optional<std::vector<std::string>> optional_list(const std::vector<std::string>& v) {
  if (v.empty()) return std::nullopt;
  return v;
}

// "0.25" or "25%" as a fraction.
double parse_fraction(const std::string& text, const std::string& option) {
  std::string s = text;
  const bool percent = !s.empty() && s.back() == '%';
  if (percent) s.pop_back();
  double v = 0.0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || res.ec != std::errc() || res.ptr != s.data() + s.size() || !std::isfinite(v) || v < 0.0)
    throw AnalysisInputError(option + ": \"" + text + "\" is not a non-negative number (e.g. 0.01 or 1%)");
  return percent ? v / 100.0 : v;
}

}  // namespace

struct AnalysisCommands::State {
  CLI::App* app = nullptr;
  CLI::App *report = nullptr, *compare = nullptr, *export_cmd = nullptr, *export_ompl = nullptr, *export_mission = nullptr,
           *plot = nullptr;
  CLI::App *plot_coverage = nullptr, *plot_reach = nullptr, *plot_box = nullptr, *plot_success = nullptr,
           *plot_pos = nullptr, *plot_progress = nullptr, *plot_profile = nullptr;

  std::vector<std::string> inputs;
  std::vector<std::string> by, metrics;
  std::string format = "md";
  std::string output;
  std::string html;
  // compare
  std::string baseline, next;
  std::vector<std::string> tolerances;
  std::string timing_threshold = "0.25";
  bool timing = false;
  std::size_t min_samples = 5;
  // export
  std::string results;
  std::string mission_format;
  bool all = false, trial_given = false;
  std::string out_dir;
  // plot
  std::uint64_t trial = 0;
  std::string metric;
  std::string x_metric = "iterations";
  std::string pos_x = "time";
  std::string progress_cost;
  bool log_x = false;
  bool footprint = false;
  bool no_terrain = false;
  std::size_t vehicle = 0;  // plot profile: 0 every vehicle
  PlotSize size;
  std::string plot_format;  // svg, png or pdf; empty: from --out's extension
  std::vector<CLI::Option*> height_options;

  int run_report();
  void write_html_page(const std::vector<ResultsSet>& sets, const Report& r);
  int run_compare();
  int run_export();
  int run_export_mission();
  int run_plot();
};

AnalysisCommands::AnalysisCommands(CLI::App& app) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.app = &app;

  s.report = app.add_subcommand("report", "Summarise result sets per group (with reference values)");
  s.report->add_option("results", s.inputs, "Results directories or results.csv files")->required();
  s.report
      ->add_option("--by", s.by, "Grouping columns, comma-separated (default: experiment, algorithm, swept parameters)")
      ->delimiter(',');
  s.report
      ->add_option("--metrics", s.metrics,
                   "Metric columns, comma-separated (default: all non-empty; latex: the experiment kind's essential "
                   "ones that fit the page)")
      ->delimiter(',');
  s.report
      ->add_option("--format", s.format,
                   "md, latex (a booktabs table per experiment, a column per varying parameter, fitted to the page), "
                   "csv or json")
      ->check(CLI::IsMember({"md", "latex", "csv", "json"}));
  s.report->add_option("--output,-o", s.output, "Write to FILE instead of stdout");
  s.report->add_option("--html", s.html,
                       "Also write an interactive, self-contained results page to FILE (tables, charts, trial maps)");

  s.compare = app.add_subcommand("compare", "Compare two result sets; exit 1 on a regression");
  s.compare->add_option("baseline", s.baseline, "Baseline results")->required();
  s.compare->add_option("new", s.next, "New results")->required();
  s.compare->add_option("--metrics", s.metrics, "Metric columns, comma-separated (default: all)")->delimiter(',');
  s.compare->add_option("--tolerance", s.tolerances,
                        "METRIC=REL relative tolerance of a deterministic metric (repeatable)");
  s.compare->add_flag("--timing", s.timing, "Also compare the timing metrics (group medians, Mann-Whitney U, Holm-Bonferroni)");
  s.compare->add_option("--min-samples", s.min_samples, "Ok trials a group needs on each side for a timing verdict (default 5)")
      ->check(CLI::PositiveNumber);
  s.compare->add_option("--timing-threshold", s.timing_threshold,
                        "Relative change of a timing median that counts as large (default 0.25; 25% also works)");
  s.compare->add_option("--format", s.format, "md or json")->check(CLI::IsMember({"md", "json"}));
  s.compare->add_option("--output,-o", s.output, "Write to FILE instead of stdout");

  s.export_cmd = app.add_subcommand("export", "Export results to other tools' formats");
  s.export_cmd->require_subcommand(1);
  s.export_ompl =
      s.export_cmd->add_subcommand("ompl", "OMPL benchmark log(s) for ompl_benchmark_statistics / Planner Arena");
  s.export_ompl->add_option("results", s.results, "Results directory or results.csv")->required();
  s.export_ompl->add_option("--out", s.output, "Output FILE.log (FILE-<experiment>.log when several)")->required();

  s.export_mission = s.export_cmd->add_subcommand(
      "mission", "A coverage trial as a mission file for QGroundControl / PX4 (run with --save-paths)");
  s.export_mission->add_option("results", s.results, "Results directory")->required();
  s.export_mission->add_option("--trial", s.trial, "Trial index")->each([&s](const std::string&) {
    s.trial_given = true;
  });
  s.export_mission->add_flag("--all", s.all,
                             "Every ok coverage trial, as DIR/<trial>.plan, .waypoints, .geojson or .kml");
  s.export_mission
      ->add_option("--format", s.mission_format,
                   "plan (QGroundControl), wpl (QGC WPL 110), geojson (RFC 7946) or kml (Google Earth)")
      ->required()
      ->check(CLI::IsMember({"plan", "wpl", "geojson", "kml"}));
  s.export_mission->add_option("--out", s.output, "Output FILE (with --trial)");
  s.export_mission->add_option("--out-dir", s.out_dir, "Output directory (with --all)");

  s.plot = app.add_subcommand("plot", "Write a figure (SVG; PNG or PDF through rsvg-convert)");
  s.plot->require_subcommand(1);
  const auto common = [&](CLI::App* p) {
    p->add_option("--out", s.output, "Output FILE (.svg, .png or .pdf)")->required();
    p->add_option("--format", s.plot_format, "svg, png or pdf (default: from --out's extension, else svg); png and pdf through rsvg-convert");
    p->add_option("--width", s.size.width, "Width in px (default 800)")->check(CLI::Range(300, 4000));
    s.height_options.push_back(
        p->add_option("--height", s.size.height, "Height in px (default 500; coverage: from the area's aspect ratio; profile: 320 px a panel)")
            ->check(CLI::Range(200, 4000)));
  };
  s.plot_coverage =
      s.plot->add_subcommand("coverage", "A coverage trial's path over its region (run with --save-paths)");
  s.plot_coverage->add_option("results", s.results, "Results directory")->required();
  s.plot_coverage->add_option("--trial", s.trial, "Trial index (default 0)");
  s.plot_coverage->add_flag("--footprint", s.footprint, "Shade the area the square sensor footprint sweeps");
  s.plot_coverage->add_flag("--no-terrain", s.no_terrain,
                            "Leave out the elevation model's hillshade and contour lines (drawn when the region has one)");
  common(s.plot_coverage);
  s.plot_profile = s.plot->add_subcommand(
      "profile", "A coverage trial over terrain: ground and flight height along the path (run with --save-paths)");
  s.plot_profile->add_option("results", s.results, "Results directory")->required();
  s.plot_profile->add_option("--trial", s.trial, "Trial index (default 0)");
  s.plot_profile->add_option("--vehicle", s.vehicle, "A fleet's vehicle K (1-based; default: every vehicle, a panel each)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{10000}));
  common(s.plot_profile);
  s.plot_reach = s.plot->add_subcommand("reach", "A reach trial: obstacles, tree, path; top and side views");
  s.plot_reach->add_option("results", s.results, "Results directory")->required();
  s.plot_reach->add_option("--trial", s.trial, "Trial index (default 0)");
  common(s.plot_reach);
  s.plot_box = s.plot->add_subcommand("box", "Box plots of a metric by group");
  s.plot_box->add_option("results", s.inputs, "Results directories or results.csv files")->required();
  s.plot_box->add_option("--metric", s.metric, "Metric column")->required();
  s.plot_box->add_option("--by", s.by, "Grouping columns, comma-separated")->delimiter(',');
  common(s.plot_box);
  s.plot_success = s.plot->add_subcommand("success", "Cumulative success rate per planner");
  s.plot_success->add_option("results", s.inputs, "Results directories or results.csv files")->required();
  s.plot_success->add_option("--x", s.x_metric, "iterations (default) or plan_time_ms")
      ->check(CLI::IsMember({"iterations", "plan_time_ms"}));
  s.plot_success->add_flag("--log-x", s.log_x, "Logarithmic x axis");
  common(s.plot_success);
  s.plot_pos = s.plot->add_subcommand("pos", "POS against time per algorithm (run with a target and --save-curves)");
  s.plot_pos->add_option("results", s.inputs, "Results directories")->required();
  s.plot_pos->add_option("--by", s.by, "Grouping columns, comma-separated (default: algorithm and every varying parameter)")
      ->delimiter(',');
  s.plot_pos->add_option("--x", s.pos_x, "time (since takeoff, default) or distance (flown)")
      ->check(CLI::IsMember({"time", "distance"}));
  common(s.plot_pos);
  s.plot_progress = s.plot->add_subcommand(
      "progress", "Median best cost against planning time per planner, interquartile band, share solved (optimising runs)");
  s.plot_progress->add_option("results", s.inputs, "Results directories")->required();
  s.plot_progress->add_option("--by", s.by, "Grouping columns, comma-separated (default: algorithm and every varying parameter)")
      ->delimiter(',');
  s.plot_progress->add_option("--cost", s.progress_cost,
                              "length or flight_time (default: flight_time when every trial minimised it, else length)")
      ->check(CLI::IsMember({"length", "flight_time"}));
  common(s.plot_progress);
}

AnalysisCommands::~AnalysisCommands() = default;

bool AnalysisCommands::selected() const {
  const State& s = *state_;
  return *s.report || *s.compare || *s.export_cmd || *s.plot;
}

int AnalysisCommands::run() {
  State& s = *state_;
  try {
    if (*s.report) return s.run_report();
    if (*s.compare) return s.run_compare();
    if (*s.export_cmd) return s.run_export();
    if (*s.plot) return s.run_plot();
  } catch (const AnalysisInputError& e) {
    std::cerr << "sarbench: error: " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << "sarbench: error: " << e.what() << "\n";
    return 2;
  } catch (const OutputFailure& e) {
    std::cerr << "sarbench: error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}

int AnalysisCommands::State::run_report() {
  const std::vector<ResultsSet> sets = load_all(inputs);
  const Report r = build_report(sets, {optional_list(by), optional_list(metrics)});
  std::string text;
  if (format == "md")
    text = render_report_markdown(r);
  else if (format == "latex")
    text = render_report_latex(r);
  else if (format == "csv")
    text = render_report_csv(r);
  else
    text = render_report_json(r);
  if (html.empty() || !output.empty() || format != "md") write_output(output, text);
  if (!html.empty()) write_html_page(sets, r);
  return 0;
}

namespace {

// A coverage trial's saved path files: paths/<trial>.csv or paths/<trial>-v1.csv.
bool has_saved_path(const ResultsSet& set, const std::string& trial) {
  if (set.directory.empty()) return false;
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::path(set.directory) / "paths";
  return std::filesystem::exists(dir / (trial + ".csv"), ec) || std::filesystem::exists(dir / (trial + "-v1.csv"), ec);
}

}  // namespace

void AnalysisCommands::State::write_html_page(const std::vector<ResultsSet>& sets, const Report& r) {
  // SARBENCH_JAVASCRIPT_DIR: where libjs-vega's files are, when not Debian's place.
  const char* js_dir = std::getenv("SARBENCH_JAVASCRIPT_DIR");
  const std::string vega = vega_bundle_script(js_dir && *js_dir ? js_dir : kVegaDirectory);
  // Every coverage trial with a saved path gets a map; one that cannot be
  // rebuilt (no manifest, edited files) is left without one, and said so.
  std::vector<HtmlTrialMap> maps;
  for (std::size_t si = 0; si < sets.size(); ++si) {
    const ResultsSet& set = sets[si];
    std::size_t unmapped = 0;
    std::string first_problem;
    for (std::size_t row = 0; row < set.table.rows.size(); ++row) {
      const std::string& kind = set.cell(row, "kind");
      const std::string& trial = set.cell(row, "trial");
      if ((kind != "coverage" && kind != "mission") || !has_saved_path(set, trial)) continue;
      const std::uint64_t n = std::stoull(trial);
      try {
        maps.push_back({si, n, coverage_scene(set, n), read_trial_paths(set, n)});
      } catch (const AnalysisInputError& e) {
        if (unmapped++ == 0) first_problem = e.what();
      }
    }
    if (unmapped)
      std::cerr << "sarbench: warning: " << unmapped << " trial(s) of " << set.name
                << " have no map on the page: " << first_problem << "\n";
  }
  try {
    write_file_atomically(html, render_report_html(r, sets, maps, vega));
  } catch (const OutputError& e) {
    throw AnalysisInputError("--html " + html + ": cannot write the page: " + e.what());
  }
  std::cerr << "sarbench: results page " << html << " (" << maps.size() << " trial map"
            << (maps.size() == 1 ? "" : "s") << ")\n";
}

int AnalysisCommands::State::run_compare() {
  CompareOptions o;
  o.metrics = optional_list(metrics);
  for (const std::string& t : tolerances) {
    const std::size_t eq = t.find('=');
    if (eq == std::string::npos || eq == 0)
      throw AnalysisInputError("--tolerance: \"" + t + "\" is not METRIC=REL (e.g. path_length_m=0.001)");
    o.tolerance[t.substr(0, eq)] = parse_fraction(t.substr(eq + 1), "--tolerance " + t.substr(0, eq));
  }
  o.timing_threshold = parse_fraction(timing_threshold, "--timing-threshold");
  o.timing = timing;
  o.min_samples = min_samples;
  const ResultsSet base = load_results(baseline);
  const ResultsSet fresh = load_results(next);
  const Comparison c = compare_results(base, fresh, o);
  write_output(output, format == "json" ? render_comparison_json(c) : render_comparison_markdown(c));
  return c.regression() ? 1 : 0;
}

int AnalysisCommands::State::run_export() {
  if (*export_mission) return run_export_mission();
  const ResultsSet set = load_results(results);
  const std::vector<OmplLog> logs = ompl_benchmark_logs(set);
  for (const OmplLog& log : logs) {
    const std::string path = ompl_log_path(output, log.experiment, logs.size() > 1);
    write_output(path, log.text);
    std::cerr << "sarbench: experiment " << log.experiment << ": OMPL benchmark log " << path << "\n";
  }
  return 0;
}

int AnalysisCommands::State::run_export_mission() {
  const bool one_trial = !all && trial_given && !output.empty() && out_dir.empty();
  const bool every_trial = all && !trial_given && output.empty() && !out_dir.empty();
  if (!one_trial && !every_trial)
    throw AnalysisInputError("export mission: give --trial N with --out FILE, or --all with --out-dir DIR");
  const ResultsSet set = load_results(results);
  bool warned = false;
  const auto one = [&](std::uint64_t n, const std::string& file) {
    const std::vector<TrialFlight> flights = coverage_flights(set, n);
    // One file per vehicle and sortie, all made before any is written.
    struct Output {
      std::string path;
      std::size_t items = 0;
      std::string text;               // .plan or WPL
      std::optional<MissionGis> gis;  // GeoJSON or KML
    };
    std::vector<Output> outputs;
    std::vector<std::string> labels;  // per output: the algorithm, vehicle and sortie it flies
    for (std::size_t k = 0; k < flights.size(); ++k) {
      const TrialFlight& flight = flights[k];
      GeoPoint origin = px4_sitl_default_home;
      if (flight.origin)
        origin = *flight.origin;
      else if (!warned) {
        std::cerr << "sarbench: warning: the scenario has no geodetic origin; the mission uses PX4 SITL's default "
                     "home (47.397742 N, 8.545594 E, 488 m AMSL; the manifest's mission_origin)\n";
        warned = true;
      }
      // A fleet: <name>-v<k>; battery sorties: <name>[-v<k>]-s<j>, one
      // mission per sortie (no battery flies the whole one).
      const std::filesystem::path f(file);
      const std::string stem = f.stem().string() + (flights.size() > 1 ? "-v" + std::to_string(k + 1) : "");
      const std::vector<FlownPlan> plans = flight.sorties.empty() ? std::vector<FlownPlan>{flight.plan} : flight.sorties;
      for (std::size_t j = 0; j < plans.size(); ++j) {
        Output out;
        const std::string name = stem + (flight.sorties.empty() ? "" : "-s" + std::to_string(j + 1));
        out.path = name == f.stem().string() ? file : (f.parent_path() / (name + f.extension().string())).string();
        Mission mission;
        try {
          mission = make_mission(plans[j], origin);
        } catch (const std::invalid_argument& e) {
          throw AnalysisInputError(set.name + ": trial " + std::to_string(n) + ": " + e.what());
        }
        out.items = mission.items.size();
        if (mission_format == "geojson" || mission_format == "kml")
          out.gis = mission_gis(mission, origin, waypoint_arrival_times(plans[j], flight.profile));
        else
          out.text = mission_format == "plan" ? qgc_plan_text(mission) : wpl_text(mission);
        outputs.push_back(std::move(out));
        labels.push_back(flight.algorithm + (flight.sorties.empty() ? "" : ", sortie " + std::to_string(j + 1) + " of " +
                                                                               std::to_string(plans.size())));
      }
    }
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      const Output& out = outputs[k];
      try {
        if (out.gis)
          write_mission_gis(*out.gis, mission_format == "kml" ? GisFormat::kml : GisFormat::geojson, out.path);
        else
          write_file_atomically(out.path, out.text);
      } catch (const OutputError& e) {
        throw OutputFailure(e.what());
      }
      std::cerr << "sarbench: trial " << n << " (" << labels[k] << "): " << out.items
                << " mission items written to " << out.path << "\n";
    }
  };
  if (one_trial) {
    one(trial, output);
    return 0;
  }
  // Every ok coverage trial; the others are named in one line.
  std::vector<std::pair<std::uint64_t, std::string>> todo;
  std::size_t skipped = 0;
  for (std::size_t row = 0; row < set.table.rows.size(); ++row) {
    const std::string& kind = set.cell(row, "kind");
    if ((kind != "coverage" && kind != "mission") || set.cell(row, "status") != "ok") {
      ++skipped;
      continue;
    }
    const std::string& t = set.cell(row, "trial");
    todo.emplace_back(std::stoull(t), t);
  }
  if (todo.empty()) throw AnalysisInputError(set.name + ": no ok coverage trial to export");
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw OutputFailure(out_dir + ": cannot create: " + ec.message());
  const std::string ext = mission_format == "plan"  ? ".plan"
                          : mission_format == "wpl" ? ".waypoints"
                                                    : "." + mission_format;
  for (const auto& [n, label] : todo) one(n, (std::filesystem::path(out_dir) / (label + ext)).string());
  if (skipped) std::cerr << "sarbench: " << skipped << " trial(s) skipped (not ok, or not coverage trials)\n";
  return 0;
}

int AnalysisCommands::State::run_plot() {
  const PlotFormat fmt = plot_format_for(plot_format, output);
  for (const CLI::Option* o : height_options) size.height_given = size.height_given || o->count() > 0;
  std::string svg;
  if (*plot_coverage) {
    const ResultsSet set = load_results(results);
    CoverageScene scene = coverage_scene(set, trial);
    read_trial_paths(set, trial);  // no saved path: that error, before the sorties' own
    // Each vehicle's battery sorties as the runner split its flight.
    try {
      for (const TrialFlight& f : coverage_flights(set, trial)) scene.sorties.push_back(f.sorties);
    } catch (const AnalysisInputError& e) {
      scene.sorties.clear();
      std::cerr << "sarbench: warning: trial " << trial << ": sorties not drawn: " << e.what() << "\n";
    }
    if (no_terrain) scene.terrain.reset();
    svg = plot_coverage_svg(set, trial, scene, size, footprint);
  } else if (*plot_profile) {
    const ResultsSet set = load_results(results);
    const ProfileScene scene = profile_scene(set, trial, vehicle ? std::optional<std::size_t>(vehicle) : std::nullopt);
    svg = plot_profile_svg(set, trial, scene, size);
  } else if (*plot_reach) {
    const ResultsSet set = load_results(results);
    svg = plot_reach_svg(set, trial, reach_scene(set, trial), size);
  }
  else if (*plot_box)
    svg = plot_box_svg(load_all(inputs), metric, optional_list(by), size);
  else if (*plot_pos)
    svg = plot_pos_svg(load_all(inputs), size, pos_x, optional_list(by));
  else if (*plot_progress)
    svg = plot_progress_svg(load_all(inputs), size, progress_cost, optional_list(by));
  else
    svg = plot_success_svg(load_all(inputs), x_metric, log_x, size);
  if (fmt == PlotFormat::svg) {
    write_output(output, svg);
    return 0;
  }
  try {
    write_converted_figure(svg, fmt, output);
  } catch (const OutputError& e) {
    throw OutputFailure(e.what());
  }
  return 0;
}

}  // namespace sarbench
