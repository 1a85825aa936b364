#pragma once
// Mission files (issue 12): QGroundControl .plan (JSON) and MAVLink
// "QGC WPL 110" text, written from and read into a Mission. Text in, text
// out (no file I/O): the CLI writes exports, the mission experiment kind
// reads imports.
#include <string>

#include "core/mission/mission.hpp"

namespace sarbench {

// fileType "Plan", version 1, mission.version 2 with SimpleItems (doJumpId
// 1..n; Altitude, AltitudeMode and AMSLAltAboveTerrain as QGroundControl
// writes them for the item's mode), geoFence version 2 (the area as inclusion polygon, every no-fly
// zone as exclusion polygon), rallyPoints version 2 (no points).
std::string qgc_plan_text(const Mission& mission);

// "QGC WPL 110", then row 0 = home (frame 0, AMSL), then one row per item;
// 12 tab-separated fields: index current frame command p1 p2 p3 p4 lat lon
// alt autocontinue. Unset parameters are written as "nan".
std::string wpl_text(const Mission& mission);

// Readers: the items of a .plan (SimpleItems in either QGroundControl form,
// and the SimpleItems survey / corridor-scan ComplexItems store in
// TransectStyleComplexItem.Items), its geoFence version 2 polygons, the
// home and vehicleType (mav_type); a WPL 110 file's rows. Frames 0, 2 and 3 only; a .plan item's
// AltitudeMode 1 (frame 3), 2 or 3 ("calculated above terrain", frame 0,
// AMSLAltAboveTerrain equal to params[6] within 5 mm, the terrain under it
// from Altitude) and globalPlanAltitudeMode are kept. Every command is kept
// (the caller picks the navigation ones). Throw std::invalid_argument with
// `name` and the item index or line number on malformed input.
Mission read_qgc_plan(const std::string& text, const std::string& name);
Mission read_wpl(const std::string& text, const std::string& name);

}  // namespace sarbench
