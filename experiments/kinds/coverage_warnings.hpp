#pragma once
// Values a coverage experiment accepts but that are probably slips: each
// gives one warning line naming the value and the likely slip (printed by
// the CLI before anything runs; Scenario::warnings).
#include <string>
#include <vector>

#include "experiments/kinds/coverage_kind.hpp"
#include "experiments/scenario/json_reader.hpp"
#include "experiments/scenario/scenario.hpp"

namespace sarbench {

// Drones fly below this without a special permit in most countries (EU
// Open category 120 m, FAA Part 107 400 ft); higher altitudes warn.
inline constexpr double kAltitudeCeilingM = 120.0;
// Geographic areas further than this from their frame's origin warn (a
// distant origin, or its latitude and longitude swapped).
inline constexpr double kFarFromOriginM = 100e3;

// A speed above the profile's max_speed_xy_m_s (it flies capped).
void warn_speed_above_limit(const JsonReader& speeds, const VehicleSpec& vehicle, std::vector<std::string>& warnings);
// An altitude above kAltitudeCeilingM (feet typed as metres?).
void warn_altitude_above_ceiling(const JsonReader& altitudes, std::vector<std::string>& warnings);
// A region (read from `at`): a no-fly zone wholly outside it, an area far
// from its geodetic origin.
void warn_about_region(const JsonReader& at, const CoverageRegion& region, std::vector<std::string>& warnings);
// For an error about a region's size: a hint when its coordinates look
// like degrees pasted into a metre field, or "".
std::string degrees_hint(const CoverageRegion& region);

}  // namespace sarbench
