#include "experiments/areas/area_reader.hpp"

#include "experiments/areas/terrain_file.hpp"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "experiments/areas/vector_file.hpp"

namespace sarbench {

namespace {

namespace fs = std::filesystem;

// A circle as a polygon: 256 vertices keep the area within 1e-4 of pi r^2.
constexpr int kCircleVertices = 256;

// Local metres from the origin: beyond this the geometry's arithmetic (and
// the trial's work) is no longer meaningful; docs/areas.md.
constexpr double kMaxLocalCoordinateM = 1e7;

Vec2 read_xy(const JsonReader& r) {
  if (r.array_size() != 2) r.fail("expected [x, y], an array of 2 numbers");
  const Vec2 p{r.at(std::size_t{0}).as_number(), r.at(std::size_t{1}).as_number()};
  for (std::size_t i = 0; i < 2; ++i) {
    const double v = i == 0 ? p.x : p.y;
    if (std::abs(v) > kMaxLocalCoordinateM) {
      std::ostringstream s;
      s << "coordinate " << v << " m is beyond the bound of 1e7 m (10 000 km) from the local origin: a typo in the "
           "exponent, or a unit slip (millimetres or centimetres given as metres)?";
      r.at(i).fail(s.str());
    }
  }
  return p;
}

Ring read_ring(const JsonReader& r) {
  Ring ring;
  const std::size_t n = r.array_size();
  for (std::size_t i = 0; i < n; ++i) ring.push_back(read_xy(r.at(i)));
  return ring;
}

std::string resolve(const GeoContext& geo, const std::string& file) {
  const fs::path p(file);
  if (p.is_absolute()) return file;
  return (fs::path(geo.scenario_file).parent_path() / p).string();
}

bool truthy(const std::string& v) { return v == "1" || v == "true" || v == "yes" || v == "True" || v == "TRUE"; }

const std::vector<VectorFeature>& features_of(GeoContext& geo, const JsonReader& at, const std::string& path) {
  auto it = geo.files.find(path);
  if (it != geo.files.end()) return it->second;
  try {
    return geo.files.emplace(path, read_vector_file(path)).first->second;
  } catch (const std::runtime_error& e) {
    at.fail(e.what());
  }
}

void check_coordinates(const JsonReader& at, const VectorFeature& f) {
  auto check = [&](const std::vector<std::vector<GeoPoint>>& rings) {
    for (const auto& ring : rings)
      for (const GeoPoint& p : ring) {
        std::ostringstream s;
        if (!(p.lat_deg >= -90.0 && p.lat_deg <= 90.0)) s << "latitude " << p.lat_deg << " outside [-90, 90]";
        else if (!(p.lon_deg >= -180.0 && p.lon_deg <= 180.0)) s << "longitude " << p.lon_deg << " outside [-180, 180]";
        if (!s.str().empty()) at.fail("feature " + std::to_string(f.index) + ": " + s.str());
      }
  };
  check(f.rings);
  for (const auto& polygon : f.more_polygons) check(polygon);
}

// Parts 0..k - 1 are checked already: part k's own rings, then overlaps
// with the parts before it.
std::string part_problem(const std::vector<Region>& parts, const Ring& outer, const std::vector<Ring>& holes) {
  if (std::string p = polygon_problem(outer, holes); !p.empty()) return p;
  std::vector<Region> so_far = parts;
  so_far.emplace_back(outer, holes);
  return parts_problem(so_far);
}

// The scenario's frame, or the feature's own: its centroid (of the outer
// ring's vertices, on the ellipsoid's surface).
GeoPoint origin_for(const GeoContext& geo, const VectorFeature& f) {
  if (geo.origin) return *geo.origin;
  double lat = 0.0, lon = 0.0;
  for (const GeoPoint& p : f.rings.front()) lat += p.lat_deg, lon += p.lon_deg;
  const double n = static_cast<double>(f.rings.front().size());
  return GeoPoint{lat / n, lon / n, 0.0};
}

Ring to_local(const LocalFrame& frame, const std::vector<GeoPoint>& ring) {
  Ring out;
  for (const GeoPoint& p : ring) {
    const Vec3 v = frame.to_local(p);
    out.push_back({v.x, v.y});
  }
  return out;
}

const VectorFeature& pick_feature(const JsonReader& r, const std::vector<VectorFeature>& features, const std::string& file,
                                  const std::optional<JsonReader>& which, const std::string& no_fly_property) {
  if (!which) {
    for (const VectorFeature& f : features)
      if (f.is_polygon() && (no_fly_property.empty() || !truthy(f.fields.count(no_fly_property) ? f.fields.at(no_fly_property) : "")))
        return f;
    r.at("file").fail(file + " holds no polygon feature");
  }
  if (which->value().is_string()) {
    const std::string name = which->as_string();
    std::string names;
    for (const VectorFeature& f : features) {
      if (f.name == name) return f;
      if (!f.name.empty()) names += (names.empty() ? "" : ", ") + ("\"" + f.name + "\"");
    }
    which->fail("no feature named \"" + name + "\" in " + file + (names.empty() ? "" : "; names: " + names));
  }
  const std::int64_t k = which->as_integer();
  if (k < 0 || static_cast<std::size_t>(k) >= features.size())
    which->fail("feature " + std::to_string(k) + " is not in " + file + " (it has " + std::to_string(features.size()) +
                " feature(s))");
  return features[static_cast<std::size_t>(k)];
}

void require_polygon(const JsonReader& at, const VectorFeature& f, const std::string& file) {
  if (!f.is_polygon())
    at.fail(file + " feature " + std::to_string(f.index) + " is a " + f.geometry_type + ", not a polygon");
}

std::string label_of(Vec2 p) {
  std::ostringstream s;
  s << "(" << p.x << "," << p.y << ")";
  return s.str();
}

}  // namespace

std::vector<std::shared_ptr<const CoverageRegion>> read_region(const JsonReader& r, std::size_t index,
                                                               double no_fly_margin_m, GeoContext& geo) {
  r.allow_keys({"name", "length_m", "breadth_m", "polygon", "holes", "parts", "circle", "file", "feature", "no_fly",
                "no_fly_property", "home", "terrain"});
  const std::string name = r.has("name") ? read_name(r.at("name")) : "region" + std::to_string(index);
  const int forms =
      (r.has("length_m") || r.has("breadth_m")) + r.has("polygon") + r.has("parts") + r.has("circle") + r.has("file");
  if (forms != 1) r.fail("give exactly one of length_m and breadth_m, polygon, parts, circle or file");
  if (r.has("holes") && !r.has("polygon")) r.at("holes").fail("holes belong to a \"polygon\" region");
  if (r.has("feature") && !r.has("file")) r.at("feature").fail("feature belongs to a \"file\" region");
  std::optional<LocalFrame> frame;
  std::optional<GeoPoint> origin = geo.origin;
  if (origin) frame = LocalFrame(*origin);
  const std::string no_fly_property = r.has("no_fly_property") ? r.at("no_fly_property").as_string() : "";

  // The shapes: several for a swept rectangle.
  struct Shape {
    std::vector<Region> parts;  // one, or the disjoint parts of a multi-part area
    std::optional<Rectangle> rectangle;
  };
  std::vector<Shape> shapes;
  std::string file_path;
  if (r.has("length_m") || r.has("breadth_m")) {
    for (double l : r.at("length_m").as_positive_list())
      for (double b : r.at("breadth_m").as_positive_list()) shapes.push_back({{Region::rectangle({l, b})}, Rectangle{l, b}});
  } else if (auto poly = r.find("polygon")) {
    const Ring outer = read_ring(*poly);
    std::vector<Ring> holes;
    if (auto h = r.find("holes"))
      for (std::size_t i = 0; i < h->array_size(); ++i) holes.push_back(read_ring(h->at(i)));
    if (const std::string p = polygon_problem(outer, holes); !p.empty()) poly->fail(p);
    shapes.push_back({{Region(outer, holes)}, std::nullopt});
  } else if (auto parts = r.find("parts")) {
    // A multi-part area: {"polygon": ..., "holes": ...} for each part.
    const std::size_t n = parts->array_size();
    if (n == 0) parts->fail("expected at least one part, {\"polygon\": [[x, y], ...], \"holes\": [...]}");
    Shape shape;
    for (std::size_t k = 0; k < n; ++k) {
      const JsonReader part = parts->at(k);
      part.allow_keys({"polygon", "holes"});
      const Ring outer = read_ring(part.at("polygon"));
      std::vector<Ring> holes;
      if (auto h = part.find("holes"))
        for (std::size_t i = 0; i < h->array_size(); ++i) holes.push_back(read_ring(h->at(i)));
      if (const std::string p = part_problem(shape.parts, outer, holes); !p.empty())
        (p.rfind("part ", 0) == 0 ? part : part.at("polygon")).fail(p);
      shape.parts.emplace_back(outer, holes);
    }
    shapes.push_back(std::move(shape));
  } else if (auto c = r.find("circle")) {
    c->allow_keys({"centre", "radius_m"});
    const Vec2 centre = read_xy(c->at("centre"));
    const double radius = c->at("radius_m").as_positive();
    Ring ring;
    for (int i = 0; i < kCircleVertices; ++i) {
      const double a = 2.0 * std::numbers::pi * i / kCircleVertices;
      ring.push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)});
    }
    shapes.push_back({{Region(ring)}, std::nullopt});
  } else {
    const JsonReader f = r.at("file");
    file_path = resolve(geo, f.as_string());
    const auto& features = features_of(geo, f, file_path);
    const std::optional<JsonReader> which = r.find("feature");
    const VectorFeature& feature = pick_feature(r, features, f.as_string(), which, no_fly_property);
    require_polygon(which ? *which : f, feature, f.as_string());
    check_coordinates(which ? *which : f, feature);
    origin = origin_for(geo, feature);
    frame = LocalFrame(*origin);
    // A MultiPolygon feature: one part per polygon.
    Shape shape;
    for (std::size_t k = 0; k <= feature.more_polygons.size(); ++k) {
      const auto& rings = k == 0 ? feature.rings : feature.more_polygons[k - 1];
      const Ring outer = to_local(*frame, rings.front());
      std::vector<Ring> holes;
      for (std::size_t i = 1; i < rings.size(); ++i) holes.push_back(to_local(*frame, rings[i]));
      if (const std::string p = part_problem(shape.parts, outer, holes); !p.empty())
        (which ? *which : f)
            .fail("feature " + std::to_string(feature.index) + ": " +
                  (feature.more_polygons.empty() || p.rfind("part ", 0) == 0 ? p : "part " + std::to_string(k) + ": " + p));
      shape.parts.emplace_back(outer, holes);
    }
    shapes.push_back(std::move(shape));
  }

  // No-fly zones: local rings, or polygon features of a file whose
  // no_fly_property field is true ({"file": ..., "property": ...}).
  std::vector<Ring> no_fly;
  if (auto nf = r.find("no_fly")) {
    for (std::size_t i = 0; i < nf->array_size(); ++i) {
      const JsonReader z = nf->at(i);
      if (z.value().is_array()) {
        const Ring ring = read_ring(z);
        if (const std::string p = ring_problem(ring); !p.empty()) z.fail("the no-fly zone " + p);
        no_fly.push_back(ring);
        continue;
      }
      z.allow_keys({"file", "property"});
      const std::string rel = z.has("file") ? z.at("file").as_string() : "";
      const std::string path = rel.empty() ? file_path : resolve(geo, rel);
      if (path.empty()) z.fail("give the \"file\" that holds the no-fly zones");
      const std::string property = z.at("property").as_string();
      const auto& features = features_of(geo, z, path);
      std::size_t found = 0;
      for (const VectorFeature& f : features) {
        const auto it = f.fields.find(property);
        if (it == f.fields.end() || !truthy(it->second)) continue;
        require_polygon(z, f, rel.empty() ? r.at("file").as_string() : rel);
        check_coordinates(z, f);
        if (!frame) {
          if (!geo.origin) z.fail("no-fly zones from a file need a geographic area or the scenario's origin");
          origin = geo.origin;
          frame = LocalFrame(*origin);
        }
        // A MultiPolygon zone: every polygon's outline.
        for (std::size_t k = 0; k <= f.more_polygons.size(); ++k) {
          const Ring ring = to_local(*frame, (k == 0 ? f.rings : f.more_polygons[k - 1]).front());
          if (const std::string p = ring_problem(ring); !p.empty())
            z.fail("feature " + std::to_string(f.index) + ": the no-fly zone " + p);
          no_fly.push_back(ring);
        }
        ++found;
      }
      if (found == 0) z.fail("no polygon feature of " + path + " has \"" + property + "\" set to true");
    }
  }

  // The elevation model: the region's own, else the scenario's.
  std::optional<JsonReader> terrain_at = r.find("terrain");
  if (!terrain_at) terrain_at = geo.terrain;
  const std::shared_ptr<const TerrainGrid> terrain = terrain_at ? read_terrain(*terrain_at, geo, origin) : nullptr;

  std::vector<std::shared_ptr<const CoverageRegion>> out;
  for (Shape& shape : shapes) {
    CoverageRegion region;
    region.name = name;
    region.origin = origin;
    try {
      region.area = make_search_area(shape.parts, no_fly, no_fly_margin_m);
    } catch (const std::invalid_argument& e) {
      r.at("no_fly").fail(e.what());
    }
    region.pointer = r.pointer();
    const Box2 box = region.area.bounds();
    region.length_m = shape.rectangle ? shape.rectangle->length_m : box.width();
    region.breadth_m = shape.rectangle ? shape.rectangle->breadth_m : box.height();
    // Home: a corner of a rectangle (default A), the centre, or a point.
    std::string home = "A";
    if (!shape.rectangle) {
      region.home = shape.parts.front().outer().front();
      region.home_label = label_of(region.home);
    }
    if (auto h = r.find("home")) {
      if (h->value().is_string()) {
        home = h->as_string();
        if (home == "centre" || home == "center") {
          region.home = region.area.centroid();
          region.home_label = "centre";
        } else if (home.size() == 1 && home[0] >= 'A' && home[0] <= 'D') {
          if (!shape.rectangle) h->fail("corner homes A-D need a rectangle; use \"centre\" or {\"x_m\": .., \"y_m\": ..}");
        } else {
          h->fail("unknown home \"" + home + "\"; use a corner \"A\", \"B\", \"C\", \"D\", \"centre\" or {\"x_m\": .., \"y_m\": ..}");
        }
      } else if (h->has("lat_deg") || h->has("lon_deg")) {
        home.clear();  // not a corner: the rectangle's default A must not replace it
        h->allow_keys({"lat_deg", "lon_deg"});
        if (!frame) h->fail("a geographic home needs a geographic area or the scenario's origin");
        const GeoPoint g{h->at("lat_deg").as_number(), h->at("lon_deg").as_number(), 0.0};
        if (!(g.lat_deg >= -90 && g.lat_deg <= 90)) h->at("lat_deg").fail("latitude outside [-90, 90]");
        const Vec3 v = frame->to_local(g);
        region.home = {v.x, v.y};
        region.home_label = label_of(region.home);
      } else {
        home.clear();
        h->allow_keys({"x_m", "y_m"});
        region.home = {h->at("x_m").as_number(), h->at("y_m").as_number()};
        std::ostringstream s;
        s << "(" << region.home.x << "," << region.home.y << ")";
        region.home_label = s.str();
      }
    }
    if (shape.rectangle && (home.size() == 1 && home[0] >= 'A' && home[0] <= 'D')) {
      const Rectangle& rc = *shape.rectangle;
      region.home = home == "B" ? Vec2{rc.length_m, 0.0} : home == "C" ? Vec2{rc.length_m, rc.breadth_m}
                                                       : home == "D" ? Vec2{0.0, rc.breadth_m} : Vec2{0.0, 0.0};
      region.home_label = home;
    }
    for (std::size_t k = 0; k < region.area.keep_out.size(); ++k)
      if (ring_contains(region.area.keep_out[k], region.home))
        (r.has("home") ? r.at("home") : r.at("no_fly")).fail("home lies inside no-fly zone " + std::to_string(k));
    if (terrain) {
      // The area, the home and what lies between stand on the model, with data.
      region.terrain = terrain;
      const JsonReader& at = r.has("terrain") ? r.at("terrain") : r;
      for (std::size_t k = 0; k < region.area.part_count(); ++k)
        for (const Vec2& v : region.area.part(k).outer()) require_on_terrain(at, *terrain, v, "region \"" + name + "\" vertex");
      require_on_terrain(r.has("home") ? r.at("home") : at, *terrain, region.home, "region \"" + name + "\" home");
      Box2 b = region.area.bounds();
      const Vec2 lo{std::min(b.min.x, region.home.x), std::min(b.min.y, region.home.y)};
      const Vec2 hi{std::max(b.max.x, region.home.x), std::max(b.max.y, region.home.y)};
      require_terrain_data(at, *terrain, lo, hi, "region \"" + name + "\" (its area and home)");
    }
    if (region.origin) geo.area_origins.emplace_back(region.name, *region.origin);
    out.push_back(std::make_shared<const CoverageRegion>(std::move(region)));
  }
  return out;
}

}  // namespace sarbench
