#pragma once
// The figures of a search from its detections in time order: pos, the
// times POS reaches half and nine tenths of poa, the expected time to
// detection, the curve and the POS at each mark. Every evaluation (cell
// centres, areas) ends with it; E has t (s), s (path distance, m) and
// value (POS added).
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "core/flight/timed_path.hpp"
#include "core/search/detection.hpp"

namespace sarbench {

template <class E>
void fill_event_figures(SearchFigures& out, const std::vector<E>& events, const std::vector<const TimedPath*>& paths,
                        double poa, std::size_t curve_points, bool moves, const PosMarks& marks) {
  double end_time = 0.0, start_time = std::numeric_limits<double>::infinity(), end_length = 0.0;
  for (const TimedPath* p : paths) {
    if (p->t.empty()) continue;
    start_time = std::min(start_time, p->t.front());
    if (p->end_time() >= end_time) end_time = p->end_time(), end_length = p->length();
  }
  const bool timed = start_time < std::numeric_limits<double>::infinity();
  double sum = 0.0, weighted = 0.0;
  const double step = curve_points > 0 && moves ? (end_time - start_time) / static_cast<double>(curve_points) : 0.0;
  if (curve_points > 0 && timed) out.curve.push_back({start_time, 0.0, 0.0});
  for (std::size_t j = 0; j < events.size(); ++j) {
    const E& e = events[j];
    sum += e.value;
    weighted += e.t * e.value;
    if (!out.t_pos50_s && sum >= 0.5 * poa * (1.0 - 1e-12)) out.t_pos50_s = e.t;
    if (!out.t_pos90_s && sum >= 0.9 * poa * (1.0 - 1e-12)) out.t_pos90_s = e.t;
    if (curve_points > 0) {
      const bool last = j + 1 == events.size();
      if (last || (events[j + 1].t > e.t && e.t - out.curve.back().time_s >= step))
        out.curve.push_back({e.t, e.s, sum});
    }
  }
  if (curve_points > 0 && timed && end_time > out.curve.back().time_s)
    out.curve.push_back({end_time, end_length, sum});
  out.pos = sum;
  if (sum > 0.0) out.etd_s = weighted / sum;
  for (double mark : marks.at) {
    double upto = 0.0;
    for (const E& e : events)
      if ((marks.by_distance ? e.s : e.t) <= mark) upto += e.value;
    out.pos_at.push_back(upto);
  }
}

}  // namespace sarbench
