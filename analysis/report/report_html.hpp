#pragma once
// `sarbench report --html`: one self-contained HTML page (Vega and the data
// inlined; nothing is loaded at view time) with the report's groups as a
// sortable, filterable table, box plots and POS curves by a chosen metric
// and grouping, and a map of a chosen trial's path over its area.
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/plot/plots.hpp"
#include "analysis/report/report.hpp"
#include "analysis/results_set.hpp"
#include "core/geometry/vec.hpp"

namespace sarbench {

// A coverage trial the page can map: its scene, rebuilt by the caller from
// the manifest, and its saved path per vehicle.
struct HtmlTrialMap {
  std::size_t set = 0;  // index into the sets
  std::uint64_t trial = 0;
  CoverageScene scene;
  std::vector<std::vector<Vec3>> paths;
};

// The prior over the area's bounding box is embedded in blocks of whole
// cells, at most this many a side.
inline constexpr std::size_t kHtmlPriorBlocks = 200;

// `vega_script` is vega_bundle_script()'s text. Curves are read from each
// set's DIR/curves/<trial>.csv where present.
std::string render_report_html(const Report& report, const std::vector<ResultsSet>& sets,
                               const std::vector<HtmlTrialMap>& maps, const std::string& vega_script);

// The page's data block alone (what the page's script reads), for tests.
std::string report_html_data(const Report& report, const std::vector<ResultsSet>& sets,
                             const std::vector<HtmlTrialMap>& maps);

}  // namespace sarbench
