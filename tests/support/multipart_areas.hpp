#pragma once
// Random multi-part search areas for the property tests: two or three of
// the non-star areas (nonstar_areas.hpp), each with its holes and no-fly
// zones, placed side by side along x with random gaps (a stream's width,
// from 2 % to 30 % of a part's size) and random offsets along y.
#include <algorithm>
#include <string>
#include <vector>

#include "support/nonstar_areas.hpp"

namespace sarbench::test {

struct MultiPartArea {
  SearchArea area;
  double smallest_size = 0.0;  // the smallest part's size (nonstar_area's)
  std::string description;
};

inline Ring shifted(const Ring& ring, Vec2 by) {
  Ring out;
  for (const Vec2& p : ring) out.push_back(p + by);
  return out;
}

inline MultiPartArea multipart_area(Rng& rng, int n) {
  const int parts = 2 + static_cast<int>(rng.below(2));
  std::vector<Region> regions;
  std::vector<Ring> zones;
  double margin = 0.0, x = 0.0, smallest = 1e300;
  std::string description;
  for (int k = 0; k < parts; ++k) {
    const NonStarArea a = nonstar_area(rng, n + k);
    if (k == 0) margin = a.area.no_fly_margin_m;
    const Box2 b = a.area.bounds();
    const Vec2 by{x - b.min.x, rng.uniform(-0.3, 0.3) * a.size - b.min.y};
    std::vector<Ring> holes;
    for (const Ring& h : a.area.region.holes()) holes.push_back(shifted(h, by));
    regions.emplace_back(shifted(a.area.region.outer(), by), holes);
    for (const Ring& z : a.area.no_fly) zones.push_back(shifted(z, by));
    x = b.max.x + by.x + rng.uniform(0.02, 0.3) * a.size;
    smallest = std::min(smallest, a.size);
    description += (k ? " + " : "") + a.describe();
  }
  // Zones placed beside one part may cover the next: redrawn without them
  // when they leave too little.
  try {
    SearchArea area = make_search_area(regions, zones, margin);
    double total = 0.0;
    for (const Region& r : regions) total += r.area();
    if (area.searchable_area_m2 >= 0.2 * total) return {std::move(area), smallest, description};
  } catch (const std::invalid_argument&) {
  }
  return {make_search_area(regions, {}, 0.0), smallest, description + " (zones dropped)"};
}

}  // namespace sarbench::test
