// Profile figure: a coverage trial's ground and flight heights above sea
// level along the distance flown over the ground, one panel per vehicle.
#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/analysis_error.hpp"
#include "analysis/number_format.hpp"
#include "analysis/plot/plot_frame.hpp"
#include "analysis/plot/plots.hpp"
#include "analysis/plot/trial_artifacts.hpp"

namespace sarbench {

namespace {

using Part = ProfileFlight::Part;

const std::string kGroundFill = "#e6d8bd";
const std::string kGroundLine = "#8c6d46";
const std::string kClearanceColor = "#CC3311";

struct PartStyle {
  std::string color, dash, label;
};
// Colour and dash both tell the parts apart (in grey too).
PartStyle part_style(Part p) {
  switch (p) {
    case Part::takeoff:
    case Part::outbound: return {"#009E73", "7 3", "takeoff, outbound leg"};
    case Part::pattern: return {"#0072B2", "", "pattern"};
    case Part::ret:
    case Part::landing: return {"#D55E00", "2 2.5", "return, landing"};
  }
  return {};
}

struct Sample {
  double d;       // along the ground track (m)
  double ground;  // AMSL
  double flight;  // AMSL
};

// A piece sampled every `step` metres over the ground and at its vertices;
// a vertical segment is its two ends at one distance.
std::vector<Sample> sample_piece(const std::vector<Vec3>& pts, const TerrainGrid& grid, double ref, double step,
                                 double& d) {
  std::vector<Sample> out;
  auto add = [&](Vec3 p, double at) { out.push_back({at, grid.height(xy(p)), ref + p.z}); };
  if (pts.empty()) return out;
  add(pts.front(), d);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Vec3 a = pts[i - 1], b = pts[i];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      add(a + t * (b - a), d + t * len);
    }
    d += len;
  }
  return out;
}

// The points a pixel column shows of a line: its first, lowest, highest
// and last (x grows along the line), so that nothing visible is lost and
// a path of 10 km stays a few thousand points.
std::vector<Point2> thin(const std::vector<Point2>& pts) {
  std::vector<Point2> out;
  for (std::size_t i = 0; i < pts.size();) {
    const double col = std::floor(pts[i].first);
    std::size_t j = i, lo = i, hi = i;
    while (j < pts.size() && std::floor(pts[j].first) == col) {
      if (pts[j].second < pts[lo].second) lo = j;
      if (pts[j].second > pts[hi].second) hi = j;
      ++j;
    }
    std::vector<std::size_t> keep = {i, lo, hi, j - 1};
    std::sort(keep.begin(), keep.end());
    keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
    for (const std::size_t k : keep) out.push_back(pts[k]);
    i = j;
  }
  return out;
}

std::string cell_text(const ResultsSet& set, std::size_t row, const std::string& column) {
  const auto v = set.number(row, column);
  if (!v) return "";
  std::vector<double> all;
  for (std::size_t r = 0; r < set.table.rows.size(); ++r)
    if (const auto x = set.number(r, column)) all.push_back(*x);
  return fixed_number(*v, column_decimals(all, column));
}

}  // namespace

std::string plot_profile_svg(const ResultsSet& set, std::uint64_t trial, const ProfileScene& scene, PlotSize size) {
  const std::size_t row = find_trial_row(set, trial);
  if (!scene.terrain || scene.flights.empty()) throw AnalysisInputError(set.name + ": trial " + std::to_string(trial) + ": nothing to profile");
  const TerrainGrid& grid = *scene.terrain;
  const double step = grid.resolution_m() / 4.0;
  // Each vehicle's samples per piece, and its lowest point above the
  // ground along the outbound leg, the pattern and the return.
  struct Track {
    std::vector<std::pair<Part, std::vector<Sample>>> pieces;
    std::vector<Sample> ground;  // every sample in order
    Sample lowest{0, 0, 0};
    bool has_lowest = false;
    double length = 0.0;
  };
  std::vector<Track> tracks;
  double zlo = INFINITY, zhi = -INFINITY, dmax = 0.0;
  for (const ProfileFlight& f : scene.flights) {
    Track t;
    double d = 0.0;
    for (const ProfileFlight::Piece& piece : f.pieces) {
      std::vector<Sample> s = sample_piece(piece.points, grid, f.ground_ref_m, step, d);
      for (const Sample& x : s) {
        if (std::isnan(x.ground))
          throw AnalysisInputError(set.name + ": trial " + std::to_string(trial) + ": the terrain model has no data under the flight");
        t.ground.push_back(x);
        zlo = std::min({zlo, x.ground, x.flight});
        zhi = std::max({zhi, x.flight, x.ground + scene.min_clearance_m});
        if (piece.part != Part::takeoff && piece.part != Part::landing &&
            (!t.has_lowest || x.flight - x.ground < t.lowest.flight - t.lowest.ground))
          t.lowest = x, t.has_lowest = true;
      }
      t.pieces.emplace_back(piece.part, std::move(s));
    }
    t.length = d;
    dmax = std::max(dmax, d);
    tracks.push_back(std::move(t));
  }

  const std::string title = scene.algorithm + ", trial " + std::to_string(trial) + ": height profile";
  const std::string experiment = set.cell(row, "experiment");
  std::string subtitle = (experiment.empty() ? std::string() : "experiment " + experiment + ", ") + "region " +
                         scene.region_name + ", flown at " + scene.altitude_text + ", return at ";
  // A fleet's returns: each at its own (its last waypoint may be higher than rtl_altitude_m).
  double rtl_lo = INFINITY, rtl_hi = -INFINITY;
  for (const ProfileFlight& f : scene.flights) rtl_lo = std::min(rtl_lo, f.rtl_altitude_m), rtl_hi = std::max(rtl_hi, f.rtl_altitude_m);
  subtitle += (fixed_number(rtl_lo, 0) == fixed_number(rtl_hi, 0) ? fixed_number(rtl_hi, 0)
                                                                   : fixed_number(rtl_lo, 0) + "-" + fixed_number(rtl_hi, 0)) +
              " m above " + (scene.flights.size() > 1 ? "the takeoff points" : "home");
  const std::string min_agl = cell_text(set, row, "min_agl_m"), max_agl = cell_text(set, row, "max_agl_m");
  if (!min_agl.empty()) subtitle += "; min_agl_m " + min_agl + ", max_agl_m " + max_agl;
  const std::string status = set.cell(row, "status");
  if (!status.empty() && status != "ok") subtitle += "; status " + status;

  std::vector<LegendEntry> legend = {{LegendEntry::Symbol::box, "ground", kGroundFill, kGroundLine}};
  for (const Part p : {Part::outbound, Part::pattern, Part::ret}) {
    const PartStyle s = part_style(p);
    legend.push_back({LegendEntry::Symbol::line, s.label, s.color, "#333333", s.dash});
  }
  legend.push_back({LegendEntry::Symbol::line, "ground + min_clearance_m (" + fixed_number(scene.min_clearance_m, 0) + " m)",
                    kClearanceColor, "#333333", "5 3"});
  legend.push_back({LegendEntry::Symbol::ring, "lowest above the ground", "#000000"});

  // Panels one above the other on common scales, the legend in rows under them.
  const double w = static_cast<double>(size.width);
  SvgDocument scratch(size.width, 100, title);
  const double top = draw_title(scratch, title, subtitle) + 8;
  const double grid_h = legend_grid_height(legend, w - 20);
  const double n = static_cast<double>(tracks.size());
  const double gap = 50;  // under a panel: its x ticks and label
  double panel_h = tracks.size() == 1 ? 320.0 : 220.0;
  if (size.height_given) panel_h = std::max(120.0, (static_cast<double>(size.height) - top - grid_h - 16 - gap * n) / n);
  const double height = top + n * (panel_h + gap) + grid_h + 16;
  SvgDocument svg(size.width, static_cast<int>(std::ceil(height)), title + " (" + subtitle + ")");
  draw_title(svg, title, subtitle);
  const double pad = 0.06 * std::max(zhi - zlo, 10.0);
  const AxisScale y_probe(zlo - pad, zhi + pad, 1, 0);
  const double left = std::max(60.0, y_axis_margin(y_probe.nice()));
  for (std::size_t v = 0; v < tracks.size(); ++v) {
    const Track& t = tracks[v];
    const double y0 = top + static_cast<double>(v) * (panel_h + gap);
    const PlotArea area{left, y0, w - 20, y0 + panel_h};
    // A little room at both ends, so that the takeoff and the landing clear the frame.
    const double xpad = 0.012 * std::max(dmax, 1.0);
    const AxisScale xs(-xpad, std::max(dmax, 1.0) + xpad, area.left, area.right);
    const AxisScale ys = AxisScale(zlo - pad, zhi + pad, area.bottom, area.top).nice();
    const std::string who = scene.flights[v].label;
    draw_axes(svg, area, xs, ys, "distance along the ground track (m)",
              who.empty() ? std::string("height above sea level (m)") : who + ": height AMSL (m)");
    const double px_bottom = ys(ys.lo());
    // The ground, filled down to the frame.
    std::vector<Point2> ground;
    for (const Sample& s : t.ground) ground.push_back({xs(s.d), ys(s.ground)});
    ground = thin(ground);
    std::vector<Point2> fill = ground;
    fill.push_back({ground.back().first, px_bottom});
    fill.push_back({ground.front().first, px_bottom});
    svg.polygon(fill, "fill=\"" + kGroundFill + "\" stroke=\"none\"");
    // The ground line once, drawn twice: as itself, and raised by
    // min_clearance_m (the least height the flight may pass at).
    const std::string id = "ground-" + std::to_string(v + 1);
    svg.raw("<defs>");
    svg.polyline(ground, "id=\"" + id + "\"");
    svg.raw("</defs>\n");
    svg.raw("<use href=\"#" + id + "\" fill=\"none\" stroke=\"" + kGroundLine +
            "\" stroke-width=\"1\" stroke-linejoin=\"round\"/>\n");
    svg.raw("<use id=\"clearance-" + std::to_string(v + 1) + "\" href=\"#" + id + "\" transform=\"translate(0 " +
            SvgDocument::num(ys(scene.min_clearance_m) - ys(0.0)) + ")\" fill=\"none\" stroke=\"" + kClearanceColor +
            R"(" stroke-width="1.2" stroke-dasharray="5 3" stroke-linejoin="round"/>)" + "\n");
    // The flight, part by part.
    for (const auto& [part, samples] : t.pieces) {
      if (samples.empty()) continue;
      const PartStyle s = part_style(part);
      std::vector<Point2> line;
      for (const Sample& x : samples) line.push_back({xs(x.d), ys(x.flight)});
      const char* name = part == Part::takeoff ? "takeoff" : part == Part::outbound ? "outbound"
                         : part == Part::pattern ? "pattern" : part == Part::ret ? "return" : "landing";
      svg.polyline(thin(line), std::string("id=\"") + name + "-" + std::to_string(v + 1) + "\" fill=\"none\" stroke=\"" +
                                   s.color + "\" stroke-width=\"2\" stroke-linejoin=\"round\"" + dash_attribute(s.dash));
    }
    if (t.has_lowest) {
      const double x = xs(t.lowest.d), yf = ys(t.lowest.flight), yg = ys(t.lowest.ground);
      svg.line(x, yf, x, yg, R"(stroke="#000000" stroke-width="1" stroke-dasharray="2 2")");
      svg.circle(x, yf, 5, R"(fill="none" stroke="#000000" stroke-width="2")");
      const double agl = t.lowest.flight - t.lowest.ground;
      const std::string text = agl >= 0 ? "lowest: " + fixed_number(agl, 1) + " m above the ground"
                                        : "lowest: " + fixed_number(-agl, 1) + " m below the ground";
      const bool right_half = x > (area.left + area.right) / 2;
      const double ty = yf - 10 - 12 < area.top ? yf + 20 : yf - 10;
      svg.text(right_half ? x - 8 : x + 8, ty, text,
               std::string("id=\"lowest-") + std::to_string(v + 1) + "\" data-agl-m=\"" +
                   fixed_number(t.lowest.flight - t.lowest.ground, 3) + "\" data-distance-m=\"" +
                   fixed_number(t.lowest.d, 2) + "\" font-size=\"12\" text-anchor=\"" + (right_half ? "end" : "start") +
                   "\" stroke=\"#ffffff\" stroke-width=\"3\" paint-order=\"stroke\"");
    }
    // The data-to-pixel map, for readers that check the figure's numbers.
    svg.raw("<desc id=\"scale-" + std::to_string(v + 1) + "\">x " + fixed_number(xs(0.0), 4) + " " +
            fixed_number(xs(1.0) - xs(0.0), 6) + " y " + fixed_number(ys(0.0), 4) + " " + fixed_number(ys(1.0) - ys(0.0), 6) +
            "</desc>\n");
  }
  draw_legend_grid(svg, 10, top + n * (panel_h + gap), w - 20, legend);
  return svg.str();
}

}  // namespace sarbench
