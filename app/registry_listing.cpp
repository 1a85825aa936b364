#include "app/registry_listing.hpp"

#include <unistd.h>

#include <filesystem>
#include <vector>

#include "core/coverage/direction_objective.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "core/planners/planner_registry.hpp"
#include "core/world/generator_registry.hpp"
#include "experiments/plugins/plugin_loader.hpp"

#ifndef SARBENCH_SOURCE_DIR
#define SARBENCH_SOURCE_DIR ""
#endif

namespace sarbench {

namespace {

void list_params(std::ostream& out, const std::vector<ParamInfo>& params) {
  if (params.empty()) out << "  (no parameters)\n";
  for (const ParamInfo& p : params) {
    out << "  " << p.name << " = ";
    if (p.flag)
      out << (p.default_value != 0.0 ? "true" : "false") << " (flag)";
    else
      out << p.default_value << (p.integer ? " (integer)" : "") << " in [" << p.min << ", " << p.max << "]";
    out << ": " << p.help << "\n";
  }
}

template <typename Entry>
void list_entries(std::ostream& out, const Entry& e) {
  out << e.name;
  if (!e.plugin.empty()) out << " (plugin " << e.plugin << ")";
  out << ": " << e.description << "\n";
  list_params(out, e.params);
}

}  // namespace

void list_planners(std::ostream& out) {
  for (const PlannerEntry& e : planner_entries()) list_entries(out, e);
}

void list_patterns(std::ostream& out) {
  for (const PatternEntry& e : pattern_entries()) list_entries(out, e);
}

void list_generators(std::ostream& out) {
  for (const GeneratorEntry& e : generator_entries()) list_entries(out, e);
}

void list_objectives(std::ostream& out) {
  for (const std::string& name : direction_objective_names()) {
    const DirectionObjective* o = find_direction_objective(name);
    out << name << ": " << (o->description().empty() ? "(no description)" : o->description()) << "\n"
        << (o->reads_flight() ? "  reads the flight (speed and vehicle)\n" : "  reads the pattern's waypoints only\n");
  }
}

void list_plugins(std::ostream& out) {
  for (const LoadedPlugin& p : loaded_plugins())
    out << "plugin " << p.name << "@" << p.version << ": " << p.path << " (sha256 " << p.sha256 << ")\n";
}

std::string data_dir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "sarbench";
    if (fs::is_directory(installed / "scenarios", ec)) return installed.lexically_normal().string();
  }
  const fs::path source = SARBENCH_SOURCE_DIR;
  if (!source.empty() && fs::is_directory(source / "scenarios", ec)) return source.string();
  return "";
}

}  // namespace sarbench
