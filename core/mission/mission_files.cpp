#include "core/mission/mission_files.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace sarbench {

namespace {

using nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json polygon_json(const std::vector<GeoPoint>& ring, bool inclusion) {
  json poly = json::array();
  for (const GeoPoint& p : ring) poly.push_back({p.lat_deg, p.lon_deg});
  return {{"inclusion", inclusion}, {"polygon", poly}, {"version", 1}};
}

// Shortest text that reads back to the same double.
std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

[[noreturn]] void bad(const std::string& name, const std::string& where, const std::string& what) {
  throw std::invalid_argument(name + ": " + where + (where.empty() ? "" : ": ") + what);
}

double item_number(const json& v, const std::string& name, const std::string& where, const char* field,
                   bool null_ok) {
  if (v.is_null() && null_ok) return mission_unset;
  if (!v.is_number()) bad(name, where, std::string(field) + " is missing or not a number");
  return v.get<double>();
}

void check_coordinate(const MissionItem& it, const std::string& name, const std::string& where) {
  if (!std::isfinite(it.lat_deg) || it.lat_deg < -90.0 || it.lat_deg > 90.0)
    bad(name, where, "latitude " + number_text(it.lat_deg) + " is outside [-90, 90]");
  if (!std::isfinite(it.lon_deg) || it.lon_deg < -180.0 || it.lon_deg > 180.0)
    bad(name, where, "longitude " + number_text(it.lon_deg) + " is outside [-180, 180]");
  if (!std::isfinite(it.alt_m)) bad(name, where, "altitude is not a finite number");
}

bool has_coordinate(const MissionItem& it) { return it.frame != mav::frame_mission; }

// The item's QGroundControl altitude mode: as stated, else its frame's.
int altitude_mode_of(const MissionItem& it) {
  if (it.altitude_mode != 0) return it.altitude_mode;
  return it.frame == mav::frame_global ? qgc::altitude_absolute : qgc::altitude_relative;
}

void check_frame(int frame, const std::string& name, const std::string& where) {
  if (frame != mav::frame_global && frame != mav::frame_mission && frame != mav::frame_global_relative_alt)
    bad(name, where, "unsupported frame " + std::to_string(frame) + " (0, 2 and 3 are read)");
}

// QGroundControl's AltitudeMode beside the frame: 1 relative (frame 3), 2
// absolute (frame 0), 3 calculated above terrain (frame 0, params[6] the
// AMSL altitude, AMSLAltAboveTerrain the same, Altitude the height above
// the terrain). Mode 4 is the terrain frame (10), refused with it.
void read_altitude_mode(const json& ij, MissionItem& it, const std::string& name, const std::string& where) {
  if (!ij.contains("AltitudeMode") || ij["AltitudeMode"].is_null()) return;
  if (!ij["AltitudeMode"].is_number_integer()) bad(name, where, "AltitudeMode is not an integer");
  const int mode = ij["AltitudeMode"].get<int>();
  const int want = mode == qgc::altitude_relative ? mav::frame_global_relative_alt
                   : mode == qgc::altitude_absolute || mode == qgc::altitude_above_terrain ? mav::frame_global
                                                                                          : -1;
  if (want < 0)
    bad(name, where, "AltitudeMode " + std::to_string(mode) + " is not read (1 relative, 2 absolute, 3 above terrain)");
  if (it.frame != want)
    bad(name, where, "AltitudeMode " + std::to_string(mode) + " with frame " + std::to_string(it.frame) +
                         " (QGroundControl writes it with frame " + std::to_string(want) + ")");
  it.altitude_mode = mode;
  if (mode != qgc::altitude_above_terrain) return;
  // params[6] is what the autopilot flies; the copies must agree with it.
  if (ij.contains("AMSLAltAboveTerrain") && !ij["AMSLAltAboveTerrain"].is_null()) {
    const double amsl = item_number(ij["AMSLAltAboveTerrain"], name, where, "AMSLAltAboveTerrain", false);
    if (std::abs(amsl - it.alt_m) > 0.005)
      bad(name, where, "AMSLAltAboveTerrain " + number_text(amsl) + " is not the item's AMSL altitude " +
                           number_text(it.alt_m) + " (params[6])");
  }
  if (ij.contains("Altitude") && !ij["Altitude"].is_null())
    it.ground_amsl_m = it.alt_m - item_number(ij["Altitude"], name, where, "Altitude", false);
}

}  // namespace

std::string qgc_plan_text(const Mission& m) {
  json items = json::array();
  int jump = 1;
  for (const MissionItem& it : m.items) {
    const bool coord = has_coordinate(it);
    json params = json::array();
    for (double p : it.param) params.push_back(number_or_null(p));
    params.push_back(coord ? json(it.lat_deg) : json(0));
    params.push_back(coord ? json(it.lon_deg) : json(0));
    params.push_back(coord ? json(it.alt_m) : json(0));
    json item = {{"type", "SimpleItem"},
                 {"command", it.command},
                 {"frame", it.frame},
                 {"params", params},
                 {"autoContinue", it.autocontinue},
                 {"doJumpId", jump++}};
    if (coord) {
      // QGroundControl's altitude fields: the height as the mode states it
      // (mode 3: above the terrain under the item, whose AMSL altitude is
      // params[6] and AMSLAltAboveTerrain).
      const int mode = altitude_mode_of(it);
      const bool terrain = mode == qgc::altitude_above_terrain;
      item["Altitude"] = terrain ? it.alt_m - it.ground_amsl_m : it.alt_m;
      item["AltitudeMode"] = mode;
      item["AMSLAltAboveTerrain"] = terrain ? json(it.alt_m) : json(nullptr);
    }
    items.push_back(std::move(item));
  }
  json polygons = json::array();
  if (!m.fence_inclusion.empty()) polygons.push_back(polygon_json(m.fence_inclusion, true));
  for (const auto& part : m.more_parts) polygons.push_back(polygon_json(part.front(), true));
  for (const auto& z : m.fence_exclusion) polygons.push_back(polygon_json(z, false));
  const json plan = {
      {"fileType", "Plan"},
      {"version", 1},
      {"groundStation", "QGroundControl"},
      {"mission",
       {{"cruiseSpeed", m.cruise_speed_m_s},
        {"hoverSpeed", m.hover_speed_m_s},
        {"firmwareType", 12},  // PX4
        {"vehicleType", m.mav_type},  // MAV_TYPE: 2 quadrotor, 1 fixed wing, 22 VTOL
        {"globalPlanAltitudeMode", m.altitude_mode},
        {"version", 2},
        {"plannedHomePosition", {m.home.lat_deg, m.home.lon_deg, m.home.alt_m}},
        {"items", items}}},
      {"geoFence", {{"circles", json::array()}, {"polygons", polygons}, {"version", 2}}},
      {"rallyPoints", {{"points", json::array()}, {"version", 2}}},
  };
  return plan.dump(4) + "\n";
}

std::string wpl_text(const Mission& m) {
  std::string out = "QGC WPL 110\n";
  auto row = [&](std::size_t index, int current, int frame, int command, const std::array<double, 4>& p, double lat,
                 double lon, double alt, bool autocontinue) {
    out += std::to_string(index) + '\t' + std::to_string(current) + '\t' + std::to_string(frame) + '\t' +
           std::to_string(command);
    for (double v : p) out += '\t' + number_text(v);
    out += '\t' + number_text(lat) + '\t' + number_text(lon) + '\t' + number_text(alt) + '\t' +
           (autocontinue ? "1" : "0") + '\n';
  };
  row(0, 1, mav::frame_global, mav::cmd_nav_waypoint, {0.0, 0.0, 0.0, 0.0}, m.home.lat_deg, m.home.lon_deg,
      m.home.alt_m, true);
  for (std::size_t i = 0; i < m.items.size(); ++i) {
    const MissionItem& it = m.items[i];
    const bool coord = has_coordinate(it);
    row(i + 1, 0, it.frame, it.command, it.param, coord ? it.lat_deg : 0.0, coord ? it.lon_deg : 0.0,
        coord ? it.alt_m : 0.0, it.autocontinue);
  }
  return out;
}

Mission read_qgc_plan(const std::string& text, const std::string& name) {
  const json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) bad(name, "", "not a JSON object");
  if (!doc.contains("fileType") || doc["fileType"] != "Plan") bad(name, "", "fileType is not \"Plan\"");
  if (!doc.contains("version") || doc["version"] != 1) bad(name, "", "version is not 1");
  if (!doc.contains("mission") || !doc["mission"].is_object()) bad(name, "", "no mission object");
  const json& mj = doc["mission"];
  if (!mj.contains("version") || mj["version"] != 2) bad(name, "mission", "version is not 2");
  Mission m;
  if (!mj.contains("plannedHomePosition") || !mj["plannedHomePosition"].is_array() ||
      mj["plannedHomePosition"].size() != 3)
    bad(name, "mission", "plannedHomePosition is not [lat, lon, alt]");
  const json& h = mj["plannedHomePosition"];
  m.home = {item_number(h[0], name, "plannedHomePosition", "latitude", false),
            item_number(h[1], name, "plannedHomePosition", "longitude", false),
            item_number(h[2], name, "plannedHomePosition", "altitude", false)};
  {
    MissionItem probe;
    probe.lat_deg = m.home.lat_deg, probe.lon_deg = m.home.lon_deg, probe.alt_m = m.home.alt_m;
    check_coordinate(probe, name, "plannedHomePosition");
  }
  if (mj.contains("globalPlanAltitudeMode") && mj["globalPlanAltitudeMode"].is_number_integer())
    m.altitude_mode = mj["globalPlanAltitudeMode"].get<int>();
  if (mj.contains("cruiseSpeed") && mj["cruiseSpeed"].is_number()) m.cruise_speed_m_s = mj["cruiseSpeed"].get<double>();
  if (mj.contains("hoverSpeed") && mj["hoverSpeed"].is_number()) m.hover_speed_m_s = mj["hoverSpeed"].get<double>();
  if (mj.contains("vehicleType") && mj["vehicleType"].is_number_integer()) m.mav_type = mj["vehicleType"].get<int>();
  if (!mj.contains("items") || !mj["items"].is_array()) bad(name, "mission", "items is not a list");
  const json& items = mj["items"];
  // One SimpleItem, also those a ComplexItem stores (its "type" may be absent there).
  const auto simple_item = [&](const json& ij, const std::string& where, bool inner) {
    if (!ij.is_object()) bad(name, where, "not an object");
    if (!inner && (!ij.contains("type") || ij["type"] != "SimpleItem")) bad(name, where, "not a SimpleItem");
    if (!ij.contains("command") || !ij["command"].is_number_integer()) bad(name, where, "command is not an integer");
    if (!ij.contains("frame") || !ij["frame"].is_number_integer()) bad(name, where, "frame is not an integer");
    // Two forms: params [p1..p4, lat, lon, alt] (what QGroundControl writes
    // now), or params [p1..p4] with "coordinate": [lat, lon, alt] (older
    // files, e.g. QGroundControl's own SectionTest.plan).
    const bool old_form = ij.contains("coordinate");
    if (!ij.contains("params") || !ij["params"].is_array() || ij["params"].size() != (old_form ? 4u : 7u))
      bad(name, where, old_form ? "params is not a list of 4 (with coordinate)" : "params is not a list of 7");
    if (old_form && (!ij["coordinate"].is_array() || ij["coordinate"].size() != 3))
      bad(name, where, "coordinate is not [lat, lon, alt]");
    MissionItem it;
    it.command = ij["command"].get<int>();
    it.frame = ij["frame"].get<int>();
    check_frame(it.frame, name, where);
    const json& p = ij["params"];
    for (std::size_t k = 0; k < 4; ++k) it.param[k] = item_number(p[k], name, where, "a parameter", true);
    if (has_coordinate(it)) {
      const json& c = old_form ? ij["coordinate"] : p;
      const std::size_t at = old_form ? 0 : 4;
      it.lat_deg = item_number(c[at], name, where, "latitude", false);
      it.lon_deg = item_number(c[at + 1], name, where, "longitude", false);
      it.alt_m = item_number(c[at + 2], name, where, "altitude", false);
      check_coordinate(it, name, where);
    }
    it.autocontinue = !ij.contains("autoContinue") || ij["autoContinue"] == true;
    if (has_coordinate(it)) read_altitude_mode(ij, it, name, where);
    m.items.push_back(it);
  };
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string where = "item " + std::to_string(i);
    const json& ij = items[i];
    if (ij.is_object() && ij.contains("type") && ij["type"] == "ComplexItem") {
      // Survey and corridor scan: the SimpleItems QGroundControl expanded
      // them into (TransectStyleComplexItem.Items). Others (structure scan)
      // store no items and are refused.
      const std::string kind = ij.contains("complexItemType") && ij["complexItemType"].is_string()
                                   ? ij["complexItemType"].get<std::string>()
                                   : std::string("?");
      if (kind == "survey" && ij.contains("version") &&
          (!ij["version"].is_number_integer() || ij["version"].get<int>() < 2 || ij["version"].get<int>() > 5))
        bad(name, where, "survey version " + ij["version"].dump() + " (2 to 5 are read)");
      if (!ij.contains("TransectStyleComplexItem") || !ij["TransectStyleComplexItem"].is_object() ||
          !ij["TransectStyleComplexItem"].contains("Items") || !ij["TransectStyleComplexItem"]["Items"].is_array())
        bad(name, where, "ComplexItem \"" + kind + "\" without TransectStyleComplexItem.Items is not supported");
      const json& inner = ij["TransectStyleComplexItem"]["Items"];
      for (std::size_t k = 0; k < inner.size(); ++k)
        simple_item(inner[k], where + " (" + kind + ") item " + std::to_string(k), true);
      continue;
    }
    simple_item(ij, where, false);
  }
  if (m.items.empty()) bad(name, "mission", "empty mission (no items)");
  if (doc.contains("geoFence") && doc["geoFence"].is_object() && doc["geoFence"].contains("polygons") &&
      doc["geoFence"]["polygons"].is_array()) {
    for (const json& pj : doc["geoFence"]["polygons"]) {
      if (!pj.is_object() || !pj.contains("polygon") || !pj["polygon"].is_array()) continue;
      std::vector<GeoPoint> ring;
      for (const json& v : pj["polygon"])
        if (v.is_array() && v.size() >= 2 && v[0].is_number() && v[1].is_number())
          ring.push_back({v[0].get<double>(), v[1].get<double>(), m.home.alt_m});
      if (pj.contains("inclusion") && pj["inclusion"] == true && m.fence_inclusion.empty())
        m.fence_inclusion = std::move(ring);
      else if (pj.contains("inclusion") && pj["inclusion"] == true)
        m.more_parts.push_back({std::move(ring)});
      else if (pj.contains("inclusion") && pj["inclusion"] == false)
        m.fence_exclusion.push_back(std::move(ring));
    }
  }
  return m;
}

Mission read_wpl(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) bad(name, "line 1", "empty file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.rfind("QGC WPL 110", 0) != 0) bad(name, "line 1", "the header is not \"QGC WPL 110\"");
  Mission m;
  bool have_home = false;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = "line " + std::to_string(number);
    std::vector<std::string> f;
    std::size_t start = 0;
    for (;;) {
      const std::size_t tab = line.find('\t', start);
      f.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
      if (tab == std::string::npos) break;
      start = tab + 1;
    }
    if (f.size() != 12) bad(name, where, std::to_string(f.size()) + " tab-separated fields, not 12");
    auto num = [&](std::size_t k, const char* what) {
      try {
        std::size_t used = 0;
        const double v = std::stod(f[k], &used);
        if (used != f[k].size()) throw std::invalid_argument(f[k]);
        return v;
      } catch (const std::exception&) {
        bad(name, where, std::string(what) + " \"" + f[k] + "\" is not a number");
      }
    };
    MissionItem it;
    it.frame = static_cast<int>(num(2, "the frame"));
    it.command = static_cast<int>(num(3, "the command"));
    for (std::size_t k = 0; k < 4; ++k) it.param[k] = num(4 + k, "a parameter");
    it.lat_deg = num(8, "the latitude");
    it.lon_deg = num(9, "the longitude");
    it.alt_m = num(10, "the altitude");
    it.autocontinue = num(11, "autocontinue") != 0.0;
    check_frame(it.frame, name, where);
    if (!have_home) {  // row 0: home
      check_coordinate(it, name, where);
      m.home = {it.lat_deg, it.lon_deg, it.alt_m};
      have_home = true;
      continue;
    }
    if (has_coordinate(it)) check_coordinate(it, name, where);
    else it.lat_deg = it.lon_deg = it.alt_m = 0.0;
    m.items.push_back(it);
  }
  if (!have_home) bad(name, "", "no home row");
  if (m.items.empty()) bad(name, "", "empty mission (only the home row)");
  return m;
}

}  // namespace sarbench
