#pragma once
// A vehicle's search trajectory over its battery sorties, on the mission's
// clock (time since the first takeoff).
//
// What searches is what the single flight searches (search_path): the leg
// from home to the first waypoint (round the zones, at mission altitude)
// and the pattern. The sorties only change when each part of it is flown: sortie
// k takes off at the sum of the earlier sorties' flight times plus one
// battery swap (swap_time_s) after each, flies from its takeoff point round
// the no-fly zones (legs.outbound) back to its resume point and along its
// piece of the pattern. Its leg from the base to the resume point is treated
// like every leg that is not the single flight's (the return to land, which
// the single flight does not search either): it does not search. So the
// cells searched, and each cell's passes (a pass across a cut point is one
// pass, as in the single flight), are the single flight's, and so is the
// final POS; only the detection times move.
#include <vector>

#include "core/energy/sorties.hpp"
#include "core/flight/flight.hpp"
#include "core/flight/timed_path.hpp"

namespace sarbench {

// The single flight's search trajectory (search_path: from its takeoff
// along its outbound leg and the pattern), with a vertex at every cut point
// and each segment timed as the sortie that flies it: the first sortie's
// piece as the single flight flies it, every later piece from its takeoff
// on the mission clock. t is then no longer continuous at a cut (the jump
// is the return, the swap and the transit back); s is the single flight's.
// One sortie (or none): search_path(single) itself.
TimedPath time_sortie_search(const Flight& single, const SortiePlan& plan, const FlightConditions& conditions);

// When sortie k takes off on the mission clock: the earlier flights and a
// swap after each.
double sortie_start_s(const SortiePlan& plan, std::size_t k, double swap_time_s);

}  // namespace sarbench
