#pragma once
// The ground of a reach world from an elevation model (docs/worlds.md): the
// world's `terrain` object
//   {"file": "dem.tif", "window": {"min": [x, y], "max": [x, y]},
//    "clearance_m": 5, "margin_m": 50}
// read and placed as a coverage scenario's terrain is (terrain_file.hpp),
// the window's cells turned into a TerrainMesh. Heights (and the world's z)
// are metres above sea level, the model's own.
#include <memory>

#include "core/terrain/terrain_mesh.hpp"
#include "experiments/areas/area_reader.hpp"
#include "experiments/scenario/json_reader.hpp"

namespace sarbench {

struct TerrainWorld {
  std::shared_ptr<const TerrainMesh> mesh;
  double clearance_m = 0.0;
  // The window (or the largest box centred in the model) from the lowest
  // ground to the highest plus margin_m.
  Vec3 bounds_min{}, bounds_max{};
  // Whether a window was given: given bounds must then lie inside it (the
  // mesh reaches round the window, not round wider bounds).
  bool windowed = false;
};

// `reach`: the largest UAV radius; the mesh extends the bounds by it plus
// the clearance where the model has cells, so that a UAV at the bounds'
// edge meets the ground it overhangs.
// Fails through the reader (file, JSON pointer, what is wrong): the model's
// own problems (missing, unreadable, no CRS where one is needed), a window
// that leaves the model's cell centres or is empty, a no-data cell in it,
// a negative clearance or margin.
TerrainWorld read_terrain_world(const JsonReader& r, GeoContext& geo, double reach);

// Fails at `at` unless the xy rectangle of given bounds [lo, hi] lies
// within the terrain's window (when it has one) and its mesh.
void require_inside_terrain(const JsonReader& at, const TerrainWorld& terrain, Vec3 lo, Vec3 hi);

}  // namespace sarbench
