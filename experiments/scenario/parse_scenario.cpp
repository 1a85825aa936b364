// Scenario format version 1: parsing and validation. Each check names the
// JSON pointer of the offending value; scenarios/schema.json describes the
// same format for editors and other tools.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "core/random/fnv1a.hpp"
#include "experiments/areas/area_reader.hpp"
#include "experiments/kinds/experiment_kind.hpp"
#include "experiments/plugins/plugin_loader.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "experiments/scenario/scenario.hpp"
#include "result_format/columns.hpp"

namespace sarbench {

using nlohmann::json;

std::string fnv1a_hex(const std::string& text) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(text)));
  return buf;
}

namespace {

// A VTOL's forward transition ends at its transition airspeed: above the
// highest airspeed it may fly (airspeed_max_m_s), it never would. Checked
// over every preset and swept value of the two, failing at the override
// that makes it so.
void check_vtol_transition_airspeed(const VehicleSpec& v, const JsonReader& overrides) {
  const ProfileOverride* trans = nullptr;
  const ProfileOverride* top = nullptr;
  for (const ProfileOverride& o : v.overrides) {
    if (o.parameter->name == "transition_airspeed_m_s") trans = &o;
    if (o.parameter->name == "airspeed_max_m_s") top = &o;
  }
  for (const VehicleProfile& p : v.bases) {
    if (p.type != VehicleType::vtol) continue;
    const std::vector<double> ts = trans ? trans->values : std::vector<double>{p.transition_airspeed_m_s};
    const std::vector<double> ms = top ? top->values : std::vector<double>{p.airspeed_max_m_s};
    for (std::size_t i = 0; i < ts.size(); ++i)
      for (std::size_t j = 0; j < ms.size(); ++j) {
        if (ts[i] <= ms[j]) continue;
        const std::string key = trans ? "transition_airspeed_m_s" : "airspeed_max_m_s";
        const std::size_t at = trans ? i : j;
        const JsonReader item = overrides.at(key);
        std::ostringstream m;
        m << "transition_airspeed_m_s " << ts[i] << " m/s is above airspeed_max_m_s " << ms[j] << " m/s of VTOL profile "
          << p.name << ": its forward transition would never end (PX4's VT_ARSP_TRANS lies between FW_AIRSPD_MIN "
          << "and FW_AIRSPD_MAX)";
        (item.value().is_array() ? item.at(at) : item).fail(m.str());
      }
  }
}

VehicleSpec read_vehicle(const JsonReader& r) {
  r.allow_keys({"profile", "overrides"});
  VehicleSpec v;
  // Presets and corner models are named parameters: a list is a sweep axis.
  std::vector<std::string> presets = {std::string(kDefaultProfile)};
  if (auto p = r.find("profile")) {
    presets = p->as_string_list();
    if (presets.empty()) p->fail("expected a profile name or a non-empty list of them");
    for (std::size_t i = 0; i < presets.size(); ++i) {
      const JsonReader item = p->value().is_array() ? p->at(i) : *p;
      if (!find_profile(presets[i])) {
        const std::string hint = closest_match(presets[i], profile_names());
        item.fail("unknown profile \"" + presets[i] + "\"" + (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)") +
                  "; known profiles: " + join(profile_names()));
      }
      if (std::find(presets.begin(), presets.begin() + static_cast<std::ptrdiff_t>(i), presets[i]) !=
          presets.begin() + static_cast<std::ptrdiff_t>(i))
        item.fail("profile \"" + presets[i] + "\" is listed twice");
    }
  }
  std::vector<std::optional<CornerModel>> models = {std::nullopt};
  if (auto o = r.find("overrides")) {
    o->expect_object();
    if (auto cm = o->find("corner_model")) {
      models.clear();
      const std::vector<std::string> names = cm->as_string_list();
      if (names.empty()) cm->fail("expected a corner model or a non-empty list of them");
      for (std::size_t i = 0; i < names.size(); ++i) {
        const auto model = parse_corner_model(names[i]);
        const JsonReader item = cm->value().is_array() ? cm->at(i) : *cm;
        if (!model) item.fail("unknown corner model \"" + names[i] + "\"; known: projection, acceptance_radius, stop");
        if (std::find(models.begin(), models.end(), model) != models.end())
          item.fail("corner model \"" + names[i] + "\" is listed twice");
        models.push_back(model);
      }
    }
  }
  for (const std::string& preset : presets)
    for (const auto& model : models) {
      VehicleProfile base = *find_profile(preset);
      std::string label;
      if (presets.size() > 1) label = "profile=" + preset;
      if (model) {
        base.corner_model = *model;
        if (models.size() > 1) {
          if (!label.empty()) label += ';';
          label += "corner_model=";
          label += corner_model_name(*model);
        }
      }
      v.bases.push_back(std::move(base));
      v.labels.push_back(std::move(label));
    }
  if (auto o = r.find("overrides")) {
    std::vector<std::string> names;
    for (const ProfileParameter& p : profile_parameters()) names.emplace_back(p.name);
    names.emplace_back("corner_model");
    o->allow_keys(names);
    for (auto it = o->value().begin(); it != o->value().end(); ++it) {
      const JsonReader item = o->at(it.key());
      if (it.key() == "corner_model") continue;  // handled above
      const ProfileParameter* param = find_profile_parameter(it.key());
      // Each parameter's range is declared with it (jerk 0 switches the
      // jerk limit off, reserve_pct lies in [0, 100), ...).
      std::vector<double> values = item.as_number_list();
      for (std::size_t i = 0; i < values.size(); ++i)
        if (const std::string problem = profile_parameter_problem(*param, values[i]); !problem.empty())
          (item.value().is_array() ? item.at(i) : item).fail(problem);
      v.overrides.push_back({param, std::move(values)});
    }
    check_vtol_transition_airspeed(v, *o);
  }
  return v;
}

// Reference figures attached to result groups, e.g. a published table:
// {"source": "...", "groups": [{"match": {"algorithm": "parallel_line"},
//   "values": {"mission_time_s": 394}, "note": "..."}]}
std::vector<ReferenceGroup> read_references(const JsonReader& r) {
  r.allow_keys({"source", "groups"});
  const std::string source = r.has("source") ? r.at("source").as_string() : "";
  std::vector<ReferenceGroup> out;
  const JsonReader groups = r.at("groups");
  const std::size_t n = groups.array_size();
  // Groups are matched on parameter columns; values name metrics (or the
  // success rate, which reports compute per group).
  const std::vector<std::string> match_columns = column_names(ColumnRole::parameter);
  std::vector<std::string> metric_columns = column_names(ColumnRole::metric);
  metric_columns.push_back("success_rate");
  for (std::size_t i = 0; i < n; ++i) {
    const JsonReader g = groups.at(i);
    g.allow_keys({"match", "values", "note"});
    ReferenceGroup ref;
    ref.source = source;
    if (auto note = g.find("note")) ref.note = note->as_string();
    const JsonReader match = g.at("match");
    match.allow_keys(match_columns);
    for (auto it = match.value().begin(); it != match.value().end(); ++it) {
      const JsonReader v = match.at(it.key());
      ref.match.emplace_back(it.key(), v.value().is_string() ? v.as_string() : nlohmann::json(v.as_number()).dump());
    }
    const JsonReader values = g.at("values");
    values.allow_keys(metric_columns);
    if (values.value().empty()) values.fail("expected at least one reference value");
    for (auto it = values.value().begin(); it != values.value().end(); ++it)
      ref.values.emplace_back(it.key(), values.at(it.key()).as_number());
    out.push_back(std::move(ref));
  }
  return out;
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& file) {
  return parse_scenario(text, file, ScenarioOverrides{});
}

Scenario parse_scenario(const std::string& text, const std::string& file, const ScenarioOverrides& overrides) {
  json doc = parse_json_text(text, file);
  const bool overridden = !overrides.sets.empty() || overrides.seeds.has_value();
  if (overridden) apply_overrides(doc, overrides, file);
  const JsonReader root(doc, file);
  root.expect_object();
  root.allow_keys({"format_version", "name", "description", "seed", "plugins", "vehicle", "origin", "terrain", "experiments"});
  Scenario s;
  s.source_file = file;
  s.source_text = text;
  // The identity of a run: the file's text plus the command-line overrides.
  std::string identity = text;
  for (const std::string& set : overrides.sets) identity += "\n--set " + set;
  if (overrides.seeds) identity += "\n--seeds " + std::to_string(*overrides.seeds);
  s.hash = fnv1a_hex(identity);
  s.overrides = overrides;
  s.effective_text = overridden ? doc.dump(2) + "\n" : text;
  const JsonReader version = root.at("format_version");
  if (version.as_integer() != kScenarioFormatVersion)
    version.fail("unsupported format_version " + std::to_string(version.as_integer()) + "; this sarbench reads version " +
                 std::to_string(kScenarioFormatVersion));
  s.name = read_name(root.at("name"));
  // Plugins first, so that the experiments may name what they register.
  // Paths are relative to the scenario file.
  if (auto plugins = root.find("plugins")) {
    const std::size_t n = plugins->array_size();
    for (std::size_t i = 0; i < n; ++i) {
      const JsonReader item = plugins->at(i);
      const std::filesystem::path given = item.as_string();
      if (given.empty()) item.fail("expected a plugin path, got an empty string");
      const std::filesystem::path resolved =
          given.is_absolute() ? given : std::filesystem::path(file).parent_path() / given;
      s.plugins.push_back(resolved.string());
      load_plugin(resolved.string());
    }
  }
  if (auto d = root.find("description")) s.description = d->as_string();
  s.seed = root.has("seed") ? root.at("seed").as_seed() : 0;
  GeoContext geo;
  geo.scenario_file = file;
  if (auto o = root.find("origin")) {
    o->allow_keys({"lat_deg", "lon_deg", "alt_m"});
    GeoPoint g{o->at("lat_deg").as_number(), o->at("lon_deg").as_number(), o->has("alt_m") ? o->at("alt_m").as_number() : 0.0};
    if (!(g.lat_deg >= -90.0 && g.lat_deg <= 90.0)) o->at("lat_deg").fail("latitude must be in [-90, 90]");
    if (!(g.lon_deg >= -180.0 && g.lon_deg <= 180.0)) o->at("lon_deg").fail("longitude must be in [-180, 180]");
    geo.origin = g;
    geo.origin_source = "scenario";
  }
  geo.terrain = root.find("terrain");
  VehicleSpec vehicle;
  vehicle.bases = {*find_profile(kDefaultProfile)};
  vehicle.labels = {""};
  if (auto v = root.find("vehicle")) vehicle = read_vehicle(*v);

  const JsonReader exps = root.at("experiments");
  const std::size_t n = exps.array_size();
  if (n == 0) exps.fail("expected at least one experiment");
  std::set<std::string> names;
  for (std::size_t i = 0; i < n; ++i) {
    const JsonReader e = exps.at(i);
    e.expect_object();
    ExperimentSpec x;
    const JsonReader kind = e.at("kind");
    x.kind = find_experiment_kind(kind.as_string());
    if (!x.kind) {
      const std::string k = kind.as_string();
      const std::string hint = closest_match(k, experiment_kind_names());
      kind.fail("unknown experiment kind \"" + k + "\"" + (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)") +
                "; known kinds: " + join(experiment_kind_names()));
    }
    std::vector<std::string> keys = {"name", "kind", "seeds", "vehicle", "reference"};
    for (const std::string& k : x.kind->keys()) keys.push_back(k);
    e.allow_keys(keys);
    x.name = e.has("name") ? read_name(e.at("name")) : "experiment" + std::to_string(i);
    if (!names.insert(x.name).second) e.at("name").fail("duplicate experiment name \"" + x.name + "\"");
    if (auto seeds = e.find("seeds")) {
      const std::int64_t k = seeds->as_integer();
      if (k < 1) seeds->fail("must be at least 1, got " + std::to_string(k));
      x.seeds = static_cast<std::uint64_t>(k);
    }
    x.vehicle = e.has("vehicle") ? read_vehicle(e.at("vehicle")) : vehicle;
    x.spec = x.kind->parse(e, KindContext{s.seed, x.name, &x.vehicle, &geo, &s.warnings});
    if (auto ref = e.find("reference")) x.references = read_references(*ref);
    s.experiments.push_back(std::move(x));
  }
  s.origin = geo.origin;
  s.origin_source = geo.origin_source;
  s.area_origins = geo.area_origins;
  return s;
}

Scenario load_scenario(const std::string& path, const ScenarioOverrides& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open scenario file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_scenario(ss.str(), path, overrides);
}

void apply_overrides(nlohmann::json& doc, const ScenarioOverrides& overrides, const std::string& file) {
  for (const std::string& set : overrides.sets) {
    const auto eq = set.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(file, "", "--set " + set + ": expected PATH=VALUE, e.g. /experiments/0/sweep_width_m=[5,10]");
    std::string path = set.substr(0, eq);
    const std::string value_text = set.substr(eq + 1);
    // Accept JSON pointers (/a/0/b) and dotted paths (a.0.b).
    if (path.front() != '/') {
      std::string p = "/";
      for (char c : path) p += c == '.' ? '/' : c;
      path = p;
    }
    json value;
    try {
      value = json::parse(value_text);
    } catch (const json::exception&) {
      value = value_text;  // a bare word is a string
    }
    json::json_pointer ptr;
    try {
      ptr = json::json_pointer(path);
    } catch (const json::exception& e) {
      throw InputError(file, path, std::string("--set: invalid path: ") + e.what());
    }
    // The parent must exist: --set changes or adds one value, it does not
    // create structure by accident (a typo would otherwise pass silently).
    if (!ptr.empty()) {
      const json::json_pointer parent = ptr.parent_pointer();
      if (!doc.contains(parent))
        throw InputError(file, parent.to_string(), "--set " + set + ": no such location in the scenario");
      const json& where = doc.at(parent);
      if (where.is_array()) {
        const std::string last = ptr.back();
        const bool index_ok = !last.empty() && std::all_of(last.begin(), last.end(), ::isdigit) &&
                              std::stoull(last) < where.size();
        if (!index_ok) throw InputError(file, path, "--set " + set + ": array index out of range");
      } else if (!where.is_object()) {
        throw InputError(file, parent.to_string(), "--set " + set + ": parent is not an object or array");
      }
    }
    doc[ptr] = value;
  }
  if (overrides.seeds) {
    if (*overrides.seeds < 1) throw InputError(file, "", "--seeds must be at least 1");
    if (doc.is_object() && doc.contains("experiments") && doc["experiments"].is_array())
      for (json& e : doc["experiments"])
        if (e.is_object()) e["seeds"] = *overrides.seeds;
  }
}

}  // namespace sarbench
