#include "experiments/kinds/target_spec.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "core/geo/local_frame.hpp"
#include "experiments/areas/area_reader.hpp"
#include "experiments/areas/raster_file.hpp"
#include "experiments/areas/raster_placement.hpp"
#include "experiments/scenario/param_axes.hpp"

namespace sarbench {

namespace {

Vec2 read_point(const JsonReader& r) {
  if (!r.value().is_array() || r.array_size() != 2) r.fail("expected [x, y], an array of 2 numbers");
  return {r.at(std::size_t{0}).as_number(), r.at(std::size_t{1}).as_number()};
}

std::string resolve_file(const GeoContext& geo, const std::string& file) {
  const std::filesystem::path p(file);
  if (p.is_absolute()) return file;
  return (std::filesystem::path(geo.scenario_file).parent_path() / p).string();
}

// The raster, and under crop_radius_m its uncropped copy (`whole`).
std::shared_ptr<const ProbabilityGrid> read_raster_prior(const JsonReader& r, const GeoContext& geo,
                                                         std::shared_ptr<const ProbabilityGrid>& whole) {
  const JsonReader f = r.at("file");
  const std::string path = resolve_file(geo, f.as_string());
  RasterData data;
  try {
    data = read_raster_file(path);
  } catch (const std::exception& e) {
    f.fail(e.what());
  }
  if (data.georeferenced && !data.has_wgs84_corners && !r.has("centre")) {
    // Its geotransform says where and how large its cells are, but in no
    // known frame: placing it at [0, 0] with 30 m cells would be a guess.
    std::ostringstream s;
    s << "raster " << f.as_string() << " has a geotransform (cells " << std::abs(data.geotransform[1]) << " x "
      << std::abs(data.geotransform[5]) << " in its own units) but no CRS, so sarbench cannot place it: give \"centre\" (and "
      << "\"cell_m\") in local metres, or assign its CRS (gdal_edit.py -a_srs EPSG:<code>)";
    f.fail(s.str());
  }
  auto g = std::make_shared<ProbabilityGrid>();
  g->cell_m = r.has("cell_m") ? r.at("cell_m").as_positive() : 30.0;
  g->rows = data.rows;
  g->cols = data.cols;
  Vec2 centre = r.has("centre") ? read_point(r.at("centre")) : Vec2{0.0, 0.0};
  g->origin = {centre.x - 0.5 * g->cell_m * static_cast<double>(g->cols),
               centre.y - 0.5 * g->cell_m * static_cast<double>(g->rows)};
  if (data.has_wgs84_corners && !r.has("centre")) {
    // A georeferenced raster: placed through the scenario's origin, its
    // cells as wide as its south-west to north-east diagonal says (north-up
    // rasters in metres; square cells within 1 % in the local frame).
    if (!geo.origin) f.fail("a georeferenced raster needs the scenario's \"origin\" (or give \"centre\" and \"cell_m\")");
    const std::array<Vec2, 4> corners = raster_corners_local(data, LocalFrame(*geo.origin));
    const Vec2 sw = corners[0], ne = corners[2];
    const double cw = (ne.x - sw.x) / static_cast<double>(data.cols), ch = (ne.y - sw.y) / static_cast<double>(data.rows);
    if (!(cw > 0.0 && ch > 0.0) || std::abs(cw - ch) > 0.01 * std::max(cw, ch)) {
      std::ostringstream s;
      s << "raster " << f.as_string() << " is not north-up with square cells in the local frame (" << cw << " x " << ch
        << " m): give \"centre\" and \"cell_m\"";
      f.fail(s.str());
    }
    if (!r.has("cell_m")) g->cell_m = 0.5 * (cw + ch);
    g->origin = sw;
    centre = {sw.x + 0.5 * g->cell_m * static_cast<double>(g->cols), sw.y + 0.5 * g->cell_m * static_cast<double>(g->rows)};
  }
  // SAREnv's .npy maps start with the southern row; GIS rasters (GeoTIFF,
  // ESRI ASCII grid) with the northern one.
  bool north_first = std::filesystem::path(path).extension() != ".npy";
  if (auto o = r.find("row0")) north_first = read_known_name(*o, {"south", "north"}, "row0 value") == "north";
  g->mass.resize(data.values.size());
  double total = 0.0;
  for (std::size_t row = 0; row < data.rows; ++row)
    for (std::size_t col = 0; col < data.cols; ++col) {
      double v = data.values[row * data.cols + col];
      if (data.has_nodata && v == data.nodata) v = 0.0;
      if (!std::isfinite(v) || v < 0.0) {
        std::ostringstream s;
        s << "raster " << f.as_string() << " has a " << (std::isnan(v) ? "NaN" : v < 0.0 ? "negative" : "infinite")
          << " cell (row " << row << ", column " << col << "): probabilities must be finite and >= 0";
        f.fail(s.str());
      }
      const std::size_t dest_row = north_first ? data.rows - 1 - row : row;
      g->mass[dest_row * data.cols + col] = v;
      total += v;
    }
  if (!(total > 0.0)) f.fail("raster " + f.as_string() + " is all zeros: no probability anywhere");
  // Normalised to total 1 over the raster (SAREnv's maps already are).
  if (total != 1.0)
    for (double& m : g->mass) m /= total;
  if (auto c = r.find("crop_radius_m")) {
    whole = std::make_shared<const ProbabilityGrid>(*g);
    crop_to_circle(*g, centre, c->as_positive());
  }
  return g;
}

}  // namespace

DetectionModel DetectionSpec::model(double sweep_width, double altitude) const {
  DetectionModel m;
  m.kind = kind;
  m.pd = pd;
  m.width_m = kind == DetectionModel::Kind::inverse_cube && sweep_width_m ? *sweep_width_m : sweep_width;
  if (kind == DetectionModel::Kind::disc)
    m.radius_m = radius_m ? *radius_m : altitude * std::tan(0.5 * *fov_deg * std::numbers::pi / 180.0);
  return m;
}

TargetSpec read_target(const JsonReader& r, const GeoContext& geo) {
  r.expect_object();
  r.allow_keys({"prior", "detection", "targets_per_trial"});
  TargetSpec t;
  t.file = r.file();
  const JsonReader p = r.at("prior");
  t.prior_pointer = p.pointer();
  std::string kind;
  if (p.value().is_string()) {
    kind = read_known_name(p, {"uniform"}, "prior (a string prior is \"uniform\"; others are objects)");
  } else {
    p.expect_object();
    kind = read_known_name(p.at("kind"), {"uniform", "gaussian", "isrid", "raster"}, "prior kind");
  }
  TargetPrior& prior = t.prior;
  if (kind == "uniform") {
    prior.kind = TargetPrior::Kind::uniform;
    if (p.value().is_object()) p.allow_keys({"kind", "grid_m"});
  } else if (kind == "gaussian") {
    prior.kind = TargetPrior::Kind::gaussian;
    p.allow_keys({"kind", "centre", "sigma_m", "sigma_x_m", "sigma_y_m", "rotation_deg", "grid_m"});
    prior.centre = read_point(p.at("centre"));
    if (p.has("sigma_m")) {
      if (p.has("sigma_x_m") || p.has("sigma_y_m")) p.fail("give sigma_m or sigma_x_m and sigma_y_m, not both");
      prior.sigma_x_m = prior.sigma_y_m = p.at("sigma_m").as_positive();
    } else {
      prior.sigma_x_m = p.at("sigma_x_m").as_positive();
      prior.sigma_y_m = p.at("sigma_y_m").as_positive();
    }
    if (auto a = p.find("rotation_deg")) prior.rotation_deg = a->as_number();
  } else if (kind == "isrid") {
    prior.kind = TargetPrior::Kind::isrid;
    p.allow_keys({"kind", "ipp", "terrain", "climate", "grid_m"});
    prior.centre = read_point(p.at("ipp"));
    const std::string terrain = read_known_name(p.at("terrain"), {"flat", "mountainous"}, "ISRID terrain");
    const std::string climate = read_known_name(p.at("climate"), {"temperate", "dry"}, "ISRID climate");
    prior.rings.q = isrid_quartiles_m(terrain, climate);
  } else {
    prior.kind = TargetPrior::Kind::raster;
    p.allow_keys({"kind", "file", "cell_m", "centre", "row0", "crop_radius_m", "evaluate"});
    prior.raster = read_raster_prior(p, geo, prior.raster_uncropped);
    if (auto e = p.find("evaluate"))
      t.evaluate_area = read_known_name(*e, {"centres", "area"}, "evaluate value") == "area";
  }
  if (auto g = p.value().is_object() ? p.find("grid_m") : std::nullopt) prior.grid_m = g->as_positive();
  else prior.grid_m = 0.0;  // the default, from each region's size (coverage_kind)

  if (auto d = r.find("detection")) {
    std::string dk;
    if (d->value().is_string()) {
      dk = read_known_name(*d, {"footprint", "disc", "inverse_cube"}, "detection model");
      if (dk == "disc") d->fail("a disc model needs radius_m or fov_deg: {\"kind\": \"disc\", \"radius_m\": ...}");
    } else {
      d->expect_object();
      dk = read_known_name(d->at("kind"), {"footprint", "disc", "inverse_cube"}, "detection model");
    }
    DetectionSpec& ds = t.detection;
    if (dk == "footprint") {
      ds.kind = DetectionModel::Kind::footprint;
      if (d->value().is_object()) d->allow_keys({"kind", "pd"});
    } else if (dk == "disc") {
      ds.kind = DetectionModel::Kind::disc;
      d->allow_keys({"kind", "pd", "radius_m", "fov_deg"});
      if (d->has("radius_m") == d->has("fov_deg")) d->fail("give radius_m or fov_deg (one of them)");
      if (auto rr = d->find("radius_m")) ds.radius_m = rr->as_positive();
      if (auto fv = d->find("fov_deg")) {
        ds.fov_deg = fv->as_positive();
        if (*ds.fov_deg >= 180.0) fv->fail("must be less than 180");
      }
    } else {
      ds.kind = DetectionModel::Kind::inverse_cube;
      if (d->value().is_object()) d->allow_keys({"kind", "sweep_width_m"});
      if (auto w = d->find("sweep_width_m")) ds.sweep_width_m = w->as_positive();
    }
    if (auto pd = d->value().is_object() ? d->find("pd") : std::nullopt) {
      ds.pd = pd->as_number();
      if (!(ds.pd > 0.0 && ds.pd <= 1.0)) pd->fail("must be in (0, 1]");
    }
  }
  if (t.evaluate_area && t.detection.kind == DetectionModel::Kind::inverse_cube)
    p.at("evaluate").fail("\"area\" scores the swept share of each cell, which the inverse_cube model has not: use "
                          "\"centres\" or a disc or footprint detection");
  if (auto n = r.find("targets_per_trial")) {
    if (!n->value().is_number() || !(n->as_number() >= 1.0) || n->as_number() != std::floor(n->as_number()) ||
        n->as_number() > 1e8)
      n->fail("expected a positive integer (at most 100000000)");
    t.targets_per_trial = static_cast<std::size_t>(n->as_number());
  }
  return t;
}

Budget read_budget(const JsonReader& r) {
  r.expect_object();
  r.allow_keys({"path_length_m", "flight_time_s", "per"});
  Budget b;
  if (auto p = r.find("per"))
    b.per_vehicle = read_known_name(*p, {"fleet", "vehicle"}, "budget owner") == "vehicle";
  if (r.has("path_length_m") == r.has("flight_time_s")) r.fail("give path_length_m or flight_time_s (one of them)");
  if (auto l = r.find("path_length_m")) b.path_length_m = l->as_positive();
  if (auto t = r.find("flight_time_s")) b.flight_time_s = t->as_positive();
  return b;
}

}  // namespace sarbench
