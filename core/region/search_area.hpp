#pragma once
// What a coverage plan works on: the region (its holes need no search but
// may be overflown), possibly with further disjoint parts (a GIS
// MultiPolygon: two meadows either side of a stream), and the no-fly zones
// no part of the flight may enter, inflated by a margin. The searchable
// area (the parts minus holes minus the inflated zones, possibly in several
// pieces) is derived once, when the scenario is read.
#include <cstddef>
#include <string>
#include <vector>

#include "core/region/region.hpp"

namespace sarbench {

struct SearchArea {
  Region region;                   // the area, or its first part
  std::vector<Region> more_parts;  // the other parts of a multi-part area (disjoint)
  std::vector<Ring> no_fly;   // as given
  double no_fly_margin_m = 0.0;
  // Derived by make_search_area:
  std::vector<Region> searchable;  // pieces, each an outer ring with holes
  // For each searchable piece, the part it lies in (0: region, k:
  // more_parts[k - 1]); empty when every piece lies in the region.
  std::vector<std::size_t> piece_part;
  std::vector<Ring> keep_out;      // the no-fly zones inflated by the margin
  double searchable_area_m2 = 0.0;

  std::size_t part_count() const { return 1 + more_parts.size(); }
  const Region& part(std::size_t k) const { return k == 0 ? region : more_parts[k - 1]; }
  std::size_t part_of_piece(std::size_t i) const { return piece_part.empty() ? 0 : piece_part[i]; }
  // Over every part: the bounding box, the area-weighted centroid, and
  // whether p lies in one of them (within `tol` of a boundary counts).
  Box2 bounds() const;
  Vec2 centroid() const;
  bool contains(Vec2 p, double tol = 1e-9) const;

  // A region without no-fly zones: searchable is the region itself.
  static SearchArea plain(Region region);
};

// Throws std::invalid_argument when the no-fly zones leave nothing to search.
SearchArea make_search_area(Region region, std::vector<Ring> no_fly, double margin_m);
// An area of several parts (the first becomes `region`); each part's
// searchable pieces are its own (parts that share an edge stay apart).
SearchArea make_search_area(std::vector<Region> parts, std::vector<Ring> no_fly, double margin_m);

// What is wrong with a multi-part area: "part 2 overlaps part 0 (by 12.5
// m^2)", or empty. Parts may touch (share an edge or a vertex).
std::string parts_problem(const std::vector<Region>& parts);

// True when the segment a-b passes through the interior of a keep-out ring
// (touching its boundary is allowed).
bool segment_enters(const Ring& zone, Vec2 a, Vec2 b);

// The parts shrunk by `distance` (holes grow): the area at least
// `distance` inside their boundary, possibly in several parts or empty.
std::vector<Region> offset_inward(const std::vector<Region>& parts, double distance);

// What of `parts` lies farther than `distance` from every point of
// `cores`: the parts minus the cores grown by `distance` (outer rings grown
// with round corners drawn as chords, holes shrunk; at distance 0 the cores
// as they are), and minus the
// `also_seen` rings (any orientation; their union is taken first, so many
// small ones cost little). Pieces smaller than `min_area` are dropped.
std::vector<Region> beyond_reach(const std::vector<Region>& parts, const std::vector<Region>& cores, double distance,
                                 double min_area, const std::vector<Ring>& also_seen = {});

// The parts grown by `distance` as above, minus the keep-out rings: where a
// vehicle may fly to see the parts' edges with a footprint reaching
// `distance`.
std::vector<Region> grown_outside(const std::vector<Region>& parts, double distance, const std::vector<Ring>& keep_out);

// Where a datum-centred pattern starts when no datum is given: the
// area's centroid when it lies inside a part's outer ring and outside every
// no-fly zone (a hole may be overflown), otherwise the middle of the widest
// searchable stretch of the horizontal line through the centroid of the
// largest searchable part.
Vec2 default_datum(const SearchArea& area);

// What of `parts` lies inside the simple polygon `clip` (a fleet vehicle's
// strip): possibly several pieces, slivers under 1e-9 m^2 dropped.
std::vector<Region> clip_parts(const std::vector<Region>& parts, const Ring& clip);

// Whether p lies in one of the parts (within `tol` of a boundary counts).
bool parts_contain(const std::vector<Region>& parts, Vec2 p, double tol = 1e-9);

// The ring grown outward by `distance` (mitred corners: a superset of the
// points within `distance`); a negative distance shrinks it.
Ring inflate_ring(const Ring& ring, double distance);

}  // namespace sarbench
