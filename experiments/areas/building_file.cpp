#include "experiments/areas/building_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/geo/local_frame.hpp"
#include "core/params/closest_match.hpp"
#include "experiments/areas/vector_file.hpp"

namespace sarbench {

namespace {

namespace fs = std::filesystem;

std::string resolve(const GeoContext& geo, const std::string& file) {
  const fs::path p(file);
  if (p.is_absolute()) return file;
  return (fs::path(geo.scenario_file).parent_path() / p).string();
}

std::string feature_label(const VectorFeature& f) {
  return "feature " + std::to_string(f.index) + (f.name.empty() ? "" : " (\"" + f.name + "\")");
}

// A height as files write it: a number, optionally followed by " m"
// (OpenStreetMap's height tag); nothing else.
bool parse_height(const std::string& text, double& out) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  out = std::strtod(begin, &end);
  if (end == begin || errno == ERANGE) return false;
  std::string rest(end);
  rest.erase(std::remove(rest.begin(), rest.end(), ' '), rest.end());
  return (rest.empty() || rest == "m") && std::isfinite(out);
}

// The polygons of a feature: its first, then the rest of a MultiPolygon.
std::vector<const std::vector<std::vector<GeoPoint>>*> polygons_of(const VectorFeature& f) {
  std::vector<const std::vector<std::vector<GeoPoint>>*> out{&f.rings};
  for (const auto& p : f.more_polygons) out.push_back(&p);
  return out;
}

}  // namespace

BuildingWorld read_building_world(const JsonReader& r, GeoContext& geo) {
  r.expect_object();
  r.allow_keys({"file", "height_property", "height_scale", "default_height_m", "margin_m"});
  const JsonReader file = r.at("file");
  const std::string name = file.as_string();
  if (name.empty()) file.fail("expected the path of a vector file (GeoJSON, Shapefile, GeoPackage), got an empty string");
  const std::string path = resolve(geo, name);
  const std::string property = r.has("height_property") ? r.at("height_property").as_string() : "height_m";
  const double scale = r.has("height_scale") ? r.at("height_scale").as_positive() : 1.0;
  std::optional<double> default_height;
  if (auto d = r.find("default_height_m")) default_height = d->as_positive();
  double margin = 20.0;
  if (auto m = r.find("margin_m")) {
    margin = m->as_number();
    if (margin < 0.0) m->fail("margin_m must be non-negative, got " + std::to_string(margin));
  }

  std::error_code ec;
  if (!fs::exists(path, ec)) {
    // A typo in the name: the nearest name in the folder it points to.
    std::vector<std::string> near;
    const fs::path folder = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
    for (const auto& entry : fs::directory_iterator(folder, ec)) near.push_back(entry.path().filename().string());
    const std::string hint = closest_match(fs::path(path).filename().string(), near);
    file.fail("no such file \"" + name + "\" (looked for " + path +
              (hint.empty() ? ": relative paths start at the scenario file's folder)" : "; did you mean \"" + hint + "\"?)"));
  }
  auto it = geo.files.find(path);
  if (it == geo.files.end()) {
    try {
      it = geo.files.emplace(path, read_vector_file(path)).first;
    } catch (const std::runtime_error& e) {
      file.fail(e.what());
    }
  }
  const std::vector<VectorFeature>& features = it->second;

  std::size_t polygons = 0, with_height = 0;
  std::map<std::string, std::size_t> other_types;
  double lat_sum = 0.0, lon_sum = 0.0, count = 0.0;
  for (const VectorFeature& f : features) {
    if (!f.is_polygon()) {
      ++other_types[f.geometry_type];
      continue;
    }
    ++polygons;
    with_height += f.fields.count(property);
    for (const auto* poly : polygons_of(f))
      for (const auto& ring : *poly)
        for (const GeoPoint& p : ring) {
          std::ostringstream s;
          if (!(p.lat_deg >= -90.0 && p.lat_deg <= 90.0)) s << "latitude " << p.lat_deg << " outside [-90, 90]";
          else if (!(p.lon_deg >= -180.0 && p.lon_deg <= 180.0)) s << "longitude " << p.lon_deg << " outside [-180, 180]";
          if (!s.str().empty())
            file.fail(name + " " + feature_label(f) + ": " + s.str() +
                      ": a file in local metres or a projected CRS that it does not declare?");
          lat_sum += p.lat_deg, lon_sum += p.lon_deg, count += 1.0;
        }
  }
  std::string found;
  for (const auto& [type, n] : other_types) found += (found.empty() ? "" : ", ") + std::to_string(n) + " " + type;
  if (polygons == 0) {
    file.fail(name + " holds no polygon features" + (found.empty() ? " (it is empty)" : " (it has " + found + ")") +
              ": building footprints must be polygons or multipolygons");
  }
  if (with_height == 0 && !default_height) {
    std::set<std::string> keys;
    for (const VectorFeature& f : features)
      for (const auto& [k, v] : f.fields) keys.insert(k);
    std::string listed;
    for (const std::string& k : keys) listed += (listed.empty() ? "\"" : ", \"") + k + "\"";
    (r.has("height_property") ? r.at("height_property") : r)
        .fail("no feature of " + name + " has the height property \"" + property + "\" (its properties: " +
              (listed.empty() ? std::string("none") : listed) +
              "): name the one that holds heights in \"height_property\", or give \"default_height_m\"");
  }
  if (!geo.origin) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(6) << "a building file needs the scenario's \"origin\" to place it in the local frame; "
      << name << " centres on lat " << lat_sum / count << ", lon " << lon_sum / count
      << ": add \"origin\": {\"lat_deg\": " << lat_sum / count << ", \"lon_deg\": " << lon_sum / count << "}";
    file.fail(s.str());
  }

  const LocalFrame frame(*geo.origin);
  BuildingWorld out;
  out.skipped = found;
  const double inf = std::numeric_limits<double>::infinity();
  Vec2 lo{inf, inf}, hi{-inf, -inf};
  double top = 0.0;
  for (const VectorFeature& f : features) {
    if (!f.is_polygon()) continue;
    double height = 0.0;
    const auto field = f.fields.find(property);
    if (field == f.fields.end()) {
      if (!default_height)
        file.fail(name + " " + feature_label(f) + " has no \"" + property +
                  "\" (some features have one): give \"default_height_m\" for those without");
      height = *default_height;
    } else {
      double value = 0.0;
      if (!parse_height(field->second, value))
        file.fail(name + " " + feature_label(f) + ": its \"" + property + "\" is \"" + field->second +
                  "\", not a number of metres");
      height = value * scale;
      if (!(height > 0.0)) {
        std::ostringstream s;
        s << name << " " << feature_label(f) << ": its \"" << property << "\" is " << field->second
          << (value < 0.0 ? ", a negative height" : ", a zero height")
          << ": heights must be greater than 0 (a depth or an offset in this field? fix the feature or name another "
             "\"height_property\")";
        file.fail(s.str());
      }
    }
    for (const auto* poly : polygons_of(f)) {
      std::vector<Ring> rings;
      for (const auto& geo_ring : *poly) {
        Ring ring;
        for (const GeoPoint& p : geo_ring) {
          const Vec3 v = frame.to_local(p);  // as every GIS input: the vertex on the ellipsoid
          ring.push_back({v.x, v.y});
          lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
          hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
        }
        rings.push_back(std::move(ring));
      }
      if (const std::string p = polygon_problem(rings.front(), {rings.begin() + 1, rings.end()}); !p.empty())
        file.fail(name + " " + feature_label(f) + ": the footprint's " + p.substr(p.rfind("the ", 0) == 0 ? 4 : 0) +
                  ": repair the file (ogr2ogr -makevalid) or drop the feature");
      out.buildings.push_back(make_prism(std::move(rings), 0.0, height));
    }
    top = std::max(top, height);
  }
  out.bounds_min = {lo.x - margin, lo.y - margin, 0.0};
  out.bounds_max = {hi.x + margin, hi.y + margin, top + std::max(margin, 1.0)};
  return out;
}

}  // namespace sarbench
