#include "experiments/areas/terrain_world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/geo/local_frame.hpp"
#include "experiments/areas/terrain_file.hpp"

namespace sarbench {

namespace {

// A window corner: [x, y] local metres or {"lat_deg", "lon_deg"}.
struct Corner {
  Vec2 local{};
  bool geographic = false;
  GeoPoint geo{};
};

Corner read_corner(const JsonReader& r, const std::optional<GeoPoint>& origin) {
  Corner c;
  if (r.value().is_array()) {
    if (r.array_size() != 2) r.fail("expected [x, y] in local metres or {\"lat_deg\": .., \"lon_deg\": ..}");
    c.local = {r.at(std::size_t{0}).as_number(), r.at(std::size_t{1}).as_number()};
    return c;
  }
  r.expect_object();
  r.allow_keys({"lat_deg", "lon_deg"});
  if (!origin) r.fail("a window in latitude and longitude needs the scenario's \"origin\"");
  c.geographic = true;
  c.geo = {r.at("lat_deg").as_number(), r.at("lon_deg").as_number(), 0.0};
  if (!(c.geo.lat_deg >= -90 && c.geo.lat_deg <= 90)) r.at("lat_deg").fail("latitude outside [-90, 90]");
  return c;
}

std::string box_text(Vec2 lo, Vec2 hi) {
  std::ostringstream s;
  s << "(" << lo.x << ", " << lo.y << ") to (" << hi.x << ", " << hi.y << ") m";
  return s.str();
}

// The cell centres' extent in the local frame (the grid may be turned).
std::string centres_text(const TerrainGrid& g) {
  const GridPlacement& p = g.placement();
  const double c1 = static_cast<double>(g.cols() - 1), r1 = static_cast<double>(g.rows() - 1);
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}, hi = -1.0 * lo;
  for (const Vec2 q : {p.local(0, 0), p.local(c1, 0), p.local(c1, r1), p.local(0, r1)}) {
    lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)};
    hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
  }
  return box_text(lo, hi);
}

// The largest axis-aligned box, centred where the outline's centre is,
// inside the mesh outline (a parallelogram): bisection on its scale.
void inscribed_box(const TerrainMesh& mesh, Vec2& lo, Vec2& hi) {
  const auto o = mesh.outline();
  Vec2 a = o[0], b = o[0];
  for (const Vec2& q : o) {
    a = {std::min(a.x, q.x), std::min(a.y, q.y)};
    b = {std::max(b.x, q.x), std::max(b.y, q.y)};
  }
  const Vec2 centre = 0.25 * (o[0] + o[1] + o[2] + o[3]);
  const auto fits = [&](double s) {
    const Vec2 l = centre + s * (a - centre), h = centre + s * (b - centre);
    for (const Vec2 q : {l, Vec2{h.x, l.y}, h, Vec2{l.x, h.y}})
      if (!mesh.covers(q)) return false;
    return true;
  };
  double in = 0.0, out = 1.0;
  if (fits(1.0)) {
    in = 1.0;
  } else {
    for (int i = 0; i < 60; ++i) (fits(0.5 * (in + out)) ? in : out) = 0.5 * (in + out);
  }
  lo = centre + in * (a - centre);
  hi = centre + in * (b - centre);
}

}  // namespace

TerrainWorld read_terrain_world(const JsonReader& r, GeoContext& geo, double reach) {
  r.expect_object();
  r.allow_keys({"file", "window", "clearance_m", "margin_m"});
  TerrainWorld out;
  auto non_negative = [&r](const char* key, double fallback) {
    const std::optional<JsonReader> k = r.find(key);
    if (!k) return fallback;
    const double v = k->as_number();
    if (v < 0.0) k->fail(std::string(key) + " must be a number >= 0");
    return v;
  };
  out.clearance_m = non_negative("clearance_m", 0.0);
  const double margin = non_negative("margin_m", 50.0);
  const JsonReader file = r.at("file");
  const std::shared_ptr<const TerrainGrid> grid = read_terrain_model(file, geo, geo.origin);
  if (grid->rows() < 2 || grid->cols() < 2) file.fail("terrain model " + file.as_string() + " has fewer than 2 x 2 cells");

  CellWindow cells{0, 0, grid->rows(), grid->cols()};
  std::optional<JsonReader> window = r.find("window");
  Vec2 lo{}, hi{};
  if (window) {
    window->expect_object();
    window->allow_keys({"min", "max"});
    const Corner a = read_corner(window->at("min"), geo.origin), b = read_corner(window->at("max"), geo.origin);
    if (a.geographic != b.geographic)
      window->fail("give both corners in local metres or both in latitude and longitude");
    if (a.geographic) {
      // The local box round the four corners of the latitude-longitude box.
      const LocalFrame frame(*geo.origin);
      lo = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
      hi = -1.0 * lo;
      for (const GeoPoint g : {a.geo, GeoPoint{a.geo.lat_deg, b.geo.lon_deg, 0.0}, b.geo,
                               GeoPoint{b.geo.lat_deg, a.geo.lon_deg, 0.0}}) {
        const Vec3 v = frame.to_local(g);
        lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
        hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
      }
      if (!(a.geo.lat_deg < b.geo.lat_deg && a.geo.lon_deg < b.geo.lon_deg))
        window->at("max").fail("the window's max (north-east corner) must lie north and east of its min");
    } else {
      lo = a.local, hi = b.local;
      if (!(lo.x < hi.x && lo.y < hi.y)) window->at("max").fail("the window's max must exceed its min in x and y");
    }
    if (!window_covering(*grid, lo, hi))
      window->fail("the window " + box_text(lo, hi) + " leaves the terrain model " + file.as_string() +
                   ", whose cell centres span " + centres_text(*grid) +
                   " in the local frame: a smaller window, or a wrong origin?");
    // Grown by the reach round the window, as far as the model goes.
    const Vec2 grow{reach + out.clearance_m, reach + out.clearance_m};
    cells = *window_covering(*grid, lo - grow, hi + grow, true);
  }
  // No-data cells: the mesh needs a height at every vertex.
  for (std::size_t rr = 0; rr < cells.rows; ++rr)
    for (std::size_t cc = 0; cc < cells.cols; ++cc) {
      const std::size_t row = cells.row0 + rr, col = cells.col0 + cc;
      if (std::isfinite(grid->at(row, col))) continue;
      const Vec2 p = grid->placement().local(static_cast<double>(col), static_cast<double>(row));
      std::ostringstream s;
      s << "the terrain model " << file.as_string() << " has a no-data cell (row " << row << ", column " << col
        << ", at (" << p.x << ", " << p.y << ") m) in the world's " << (window ? "window" : "model")
        << ": fill it (gdal_fillnodata.py) or " << (window ? "move the window" : "give a window without it");
      (window ? *window : file).fail(s.str());
    }
  out.mesh = std::make_shared<const TerrainMesh>(*grid, cells);
  out.windowed = window.has_value();
  if (!window) inscribed_box(*out.mesh, lo, hi);
  out.bounds_min = {lo.x, lo.y, out.mesh->min_height()};
  out.bounds_max = {hi.x, hi.y, out.mesh->max_height() + std::max(margin, 1.0)};
  return out;
}

void require_inside_terrain(const JsonReader& at, const TerrainWorld& terrain, Vec3 lo, Vec3 hi) {
  const Vec3 wl = terrain.bounds_min, wh = terrain.bounds_max;
  if (terrain.windowed && (lo.x < wl.x || lo.y < wl.y || hi.x > wh.x || hi.y > wh.y))
    at.fail("the bounds' rectangle " + box_text({lo.x, lo.y}, {hi.x, hi.y}) + " leaves the terrain's window " +
            box_text({wl.x, wl.y}, {wh.x, wh.y}) + ": widen the window or shrink the bounds");
  const TerrainMesh& mesh = *terrain.mesh;
  for (const Vec2 q : {Vec2{lo.x, lo.y}, Vec2{hi.x, lo.y}, Vec2{hi.x, hi.y}, Vec2{lo.x, hi.y}}) {
    if (mesh.covers(q)) continue;
    Vec2 a = mesh.outline()[0], b = a;
    for (const Vec2& o : mesh.outline()) {
      a = {std::min(a.x, o.x), std::min(a.y, o.y)};
      b = {std::max(b.x, o.x), std::max(b.y, o.y)};
    }
    std::ostringstream s;
    s << "the bounds' corner (" << q.x << ", " << q.y << ") lies outside the terrain mesh, which spans about "
      << box_text(a, b) << " between its outer cell centres: shrink the bounds";
    at.fail(s.str());
  }
}

}  // namespace sarbench
