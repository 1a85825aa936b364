#include "experiments/areas/terrain_file.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "experiments/areas/area_reader.hpp"
#include "experiments/areas/raster_file.hpp"
#include "experiments/areas/raster_placement.hpp"

namespace sarbench {

namespace {

std::string resolve_path(const GeoContext& geo, const std::string& file) {
  const std::filesystem::path p(file);
  if (p.is_absolute()) return file;
  return (std::filesystem::path(geo.scenario_file).parent_path() / p).string();
}

// Local metres of the raster's pixel/line edge coordinates (u, v):
// o + u U + v V, the affine map; GridPlacement is its inverse on cell centres.
GridPlacement placement_of(Vec2 o, Vec2 U, Vec2 V) {
  const double det = U.x * V.y - V.x * U.y;
  // Inverse of [U V]: rows (V.y, -V.x) and (-U.y, U.x) over det.
  GridPlacement p;
  p.cx = V.y / det, p.cy = -V.x / det;
  p.rx = -U.y / det, p.ry = U.x / det;
  p.c0 = -(p.cx * o.x + p.cy * o.y) - 0.5;
  p.r0 = -(p.rx * o.x + p.ry * o.y) - 0.5;
  return p;
}

}  // namespace

std::shared_ptr<const TerrainGrid> read_terrain(const JsonReader& t, GeoContext& geo,
                                                const std::optional<GeoPoint>& origin) {
  if (t.value().is_string()) {
    if (t.as_string() != "flat")
      t.fail("unknown terrain \"" + t.as_string() + "\": give \"flat\" or {\"file\": \"dem.tif\"}");
    return nullptr;
  }
  t.expect_object();
  t.allow_keys({"file"});
  return read_terrain_model(t.at("file"), geo, origin);
}

std::shared_ptr<const TerrainGrid> read_terrain_model(const JsonReader& f, GeoContext& geo,
                                                      const std::optional<GeoPoint>& origin) {
  const std::string path = resolve_path(geo, f.as_string());
  std::ostringstream key;
  key.precision(17);
  key << path << '|';
  if (origin) key << origin->lat_deg << ',' << origin->lon_deg;
  if (auto it = geo.terrains.find(key.str()); it != geo.terrains.end()) return it->second;
  if (std::filesystem::path(path).extension() == ".npy")
    f.fail("terrain model " + f.as_string() + " is a .npy array, which says nowhere where its cells are: give a "
           "GeoTIFF (or any raster GDAL reads with a geotransform)");
  RasterData data;
  try {
    data = read_raster_file(path);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    f.fail("terrain model: " + what +
           (what.rfind("no such file", 0) == 0 ? " (a path relative to the scenario file?)"
                                               : " (not a raster GDAL reads: a GeoTIFF or ESRI ASCII grid?)"));
  }
  if (!data.georeferenced)
    f.fail("terrain model " + f.as_string() + " has no geotransform, so neither its place nor its cell size is "
           "known: give it one (gdal_translate -a_ullr, -a_srs)");
  Vec2 o, U, V;
  if (data.has_wgs84_corners) {
    if (!origin)
      f.fail("terrain model " + f.as_string() + " is in a CRS, which needs the scenario's \"origin\" (or a "
             "geographic area) to place it in the local frame");
    // The affine map that fits the four corners (least squares; exact for a
    // parallelogram): pixel/line corners (0, rows), (cols, rows), (cols, 0), (0, 0).
    const std::array<Vec2, 4> c = raster_corners_local(data, LocalFrame(*origin));
    const double cols = static_cast<double>(data.cols), rows = static_cast<double>(data.rows);
    U = (1.0 / (2.0 * cols)) * ((c[1] - c[0]) + (c[2] - c[3]));
    V = (1.0 / (2.0 * rows)) * ((c[0] - c[3]) + (c[1] - c[2]));
    const Vec2 mean = 0.25 * (c[0] + c[1] + c[2] + c[3]);
    o = mean - (0.5 * cols) * U - (0.5 * rows) * V;
  } else {
    if (origin) {
      std::ostringstream s;
      s << "terrain model " << f.as_string() << " has a geotransform but no CRS, and the region's frame is geographic "
        << "(origin " << origin->lat_deg << ", " << origin->lon_deg << "), so sarbench cannot place it: assign its CRS "
        << "(gdal_edit.py -a_srs EPSG:<code>)";
      f.fail(s.str());
    }
    // No CRS, no geographic origin: its coordinates are the local metres.
    const auto& g = data.geotransform;
    o = {g[0], g[3]};
    U = {g[1], g[4]};
    V = {g[2], g[5]};
  }
  if (!(std::abs(U.x * V.y - V.x * U.y) > 0.0))
    f.fail("terrain model " + f.as_string() + " has a degenerate geotransform (cells of no area)");
  std::vector<double> heights(data.values.size());
  for (std::size_t i = 0; i < heights.size(); ++i) {
    const double v = data.values[i];
    heights[i] = (data.has_nodata && v == data.nodata) || !std::isfinite(v) ? std::numeric_limits<double>::quiet_NaN() : v;
  }
  auto grid = std::make_shared<const TerrainGrid>(data.rows, data.cols, std::move(heights), placement_of(o, U, V));
  geo.terrains.emplace(key.str(), grid);
  return grid;
}

void require_on_terrain(const JsonReader& at, const TerrainGrid& grid, Vec2 p, const std::string& what) {
  if (grid.covers(p)) return;
  const Vec2 a = grid.placement().local(-0.5, -0.5);
  const Vec2 b = grid.placement().local(static_cast<double>(grid.cols()) - 0.5, static_cast<double>(grid.rows()) - 0.5);
  std::ostringstream s;
  s << what << " (" << p.x << ", " << p.y << ") lies outside the terrain model, which spans (" << std::min(a.x, b.x) + 0.0
    << ", " << std::min(a.y, b.y) + 0.0 << ") to (" << std::max(a.x, b.x) + 0.0 << ", " << std::max(a.y, b.y) + 0.0
    << ") m in the local frame: the model of another place, or a wrong origin?";
  at.fail(s.str());
}

void require_terrain_data(const JsonReader& at, const TerrainGrid& grid, Vec2 lo, Vec2 hi, const std::string& what) {
  const double margin = 1.5 * grid.resolution_m() + 1.0;
  lo = lo - Vec2{margin, margin};
  hi = hi + Vec2{margin, margin};
  for (std::size_t r = 0; r < grid.rows(); ++r)
    for (std::size_t c = 0; c < grid.cols(); ++c) {
      if (!std::isnan(grid.at(r, c))) continue;
      const Vec2 p = grid.placement().local(static_cast<double>(c), static_cast<double>(r));
      if (p.x < lo.x || p.y < lo.y || p.x > hi.x || p.y > hi.y) continue;
      std::ostringstream s;
      s << "the terrain model has a no-data cell (row " << r << ", column " << c << ", at (" << p.x << ", " << p.y
        << ") m) under " << what << ": fill it (gdal_fillnodata.py) or move the area";
      at.fail(s.str());
    }
}

}  // namespace sarbench
