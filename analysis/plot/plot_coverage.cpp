// Coverage figure: the region, the pattern's path with direction arrows,
// its turns, the start waypoint and home, a scale bar. A fleet's vehicles
// each in their own colour.
#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/analysis_error.hpp"
#include "analysis/number_format.hpp"
#include "analysis/plot/plot_frame.hpp"
#include "analysis/plot/plots.hpp"
#include "analysis/plot/prior_layer.hpp"
#include "analysis/plot/terrain_layer.hpp"
#include "analysis/plot/trial_artifacts.hpp"
#include "core/kinematics/fixed_wing_limits.hpp"
#include "core/path/transit.hpp"
#include "core/region/region.hpp"

namespace sarbench {

namespace {

const std::string kPathColor = "#0072B2";
const std::string kTurnColor = "#D55E00";
const std::string kStartColor = "#009E73";
const std::string kHomeColor = "#000000";
const std::string kBaseColor = "#E69F00";  // a fleet's other bases (home is black)
const std::string kTransitColor = "#777777";
const std::string kFootprintColor = "#9ad29a";

// An arrowhead at (x, y) pointing along (dx, dy) (pixels).
std::vector<Point2> arrow_head(double x, double y, double dx, double dy, double size) {
  const double len = std::hypot(dx, dy);
  const double ux = dx / len, uy = dy / len;
  return {{x + ux * size, y + uy * size},
          {x - ux * size * 0.6 - uy * size * 0.6, y - uy * size * 0.6 + ux * size * 0.6},
          {x - ux * size * 0.6 + uy * size * 0.6, y - uy * size * 0.6 - ux * size * 0.6}};
}

// A fleet's vehicles (Paul Tol's muted scheme, then the path blue): none
// is the turn, start or transit colour.
const std::vector<std::string> kVehicleColors = {"#0072B2", "#CC6677", "#117733", "#AA4499", "#DDAA33",
                                                 "#44AA99", "#882255", "#999933"};

bool is_turn(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double x1 = b.x - a.x, y1 = b.y - a.y, x2 = c.x - b.x, y2 = c.y - b.y;
  const double cross = x1 * y2 - y1 * x2, dot = x1 * x2 + y1 * y2;
  return std::abs(std::atan2(cross, dot)) > 1e-6;
}

}  // namespace

namespace {

// The decimals a position needs to show at the area's scale: whole metres
// over a hundred metres and more, so (1.7e-10, -4.5e-10) is (0, 0).
int position_decimals(double extent) {
  if (!(extent > 0)) return 0;
  return std::clamp(2 - static_cast<int>(std::floor(std::log10(extent))), 0, 2);
}

std::string position_text(Vec2 p, int decimals) {
  std::string s = "(";
  s += fixed_number(p.x, decimals);
  s += ", ";
  s += fixed_number(p.y, decimals);
  s += ")";
  return s;
}

// A number of the row at its column's precision in this results set.
std::string cell_text(const ResultsSet& set, std::size_t row, const std::string& column) {
  const auto v = set.number(row, column);
  if (!v) return "";
  std::vector<double> all;
  for (std::size_t r = 0; r < set.table.rows.size(); ++r)
    if (const auto x = set.number(r, column)) all.push_back(*x);
  return fixed_number(*v, column_decimals(all, column));
}

// Sortie j of n of a vehicle: from a darker to a lighter shade of its colour.
std::string sortie_color(const std::string& base, std::size_t j, std::size_t n) {
  if (n <= 1) return base;
  const double t = -0.35 + 0.8 * static_cast<double>(j) / static_cast<double>(n - 1);
  return shade_color(base, t);
}

const std::string kSwapColor = "#FFFFFF";

}  // namespace

std::string plot_coverage_svg(const ResultsSet& set, std::uint64_t trial, const CoverageScene& t, PlotSize size,
                              bool footprint) {
  const std::size_t row = find_trial_row(set, trial);
  const std::vector<std::vector<Vec3>> paths = read_trial_paths(set, trial);
  const bool fleet = paths.size() > 1;
  auto color_of = [&](std::size_t k) { return fleet ? kVehicleColors[k % kVehicleColors.size()] : kPathColor; };
  // Each vehicle's flights: its battery sorties, or its one flight from its base.
  struct Leg {
    Vec2 takeoff, landing;
    std::vector<Vec3> waypoints;
    std::vector<Vec2> outbound, inbound;  // detour corners; empty: computed round the keep-out zones
    bool given = false;
  };
  std::vector<std::vector<Leg>> flights(paths.size());
  std::size_t swaps = 0, sortie_vehicles = 0;
  for (std::size_t v = 0; v < paths.size(); ++v) {
    const Vec2 base = v < t.vehicle_bases.size() ? t.vehicle_bases[v] : t.home;
    if (v < t.sorties.size() && t.sorties[v].size() > 1) {
      ++sortie_vehicles;
      swaps += t.sorties[v].size() - 1;
      for (const FlownPlan& p : t.sorties[v])
        flights[v].push_back({p.home, p.landing.value_or(p.home), p.waypoints, p.outbound, p.inbound, true});
    } else {
      flights[v].push_back({base, base, paths[v], {}, {}, false});
    }
  }
  Box2 box = t.region.bounds();
  for (const Region& part : t.more_parts) {
    const Box2 o = part.bounds();
    box.min = {std::min(box.min.x, o.min.x), std::min(box.min.y, o.min.y)};
    box.max = {std::max(box.max.x, o.max.x), std::max(box.max.y, o.max.y)};
  }
  const double L = box.width(), B = box.height();
  const int pos_decimals = position_decimals(std::max(L, B));

  // A rectangle's sides exactly; another area's bounding box to the metre.
  const bool rect = t.region.as_rectangle().has_value() && t.more_parts.empty();
  const std::string size_text = rect ? fixed_number(L, column_decimals({L, B}, "length_m")) + " m x " + fixed_number(B, column_decimals({L, B}, "length_m")) + " m"
                                     : fixed_number(L, 0) + " m x " + fixed_number(B, 0) + " m box";
  std::string sweep = cell_text(set, row, "sweep_width_m");
  if (sweep.empty()) sweep = fixed_number(t.sweep_width_m, column_decimals({t.sweep_width_m}, "sweep_width_m"));
  const std::string title = t.algorithm + ", trial " + std::to_string(trial);
  const std::string experiment = set.cell(row, "experiment");
  const std::string subtitle = (experiment.empty() ? std::string() : "experiment " + experiment + ", ") + "region " +
                               t.region_name + " (" + size_text + "), sweep width " + sweep + " m" +
                               (fleet ? ", " + std::to_string(paths.size()) + " vehicles" : "");
  // A corner is a turn; on a flown path a run of arc chords (no longer
  // than an arc's sampling step, turning at an end) is one arc.
  auto arcs_of = [&](std::size_t v) { return v < t.flies_arcs.size() && t.flies_arcs[v]; };
  const double longest_chord = arc_sample_step_m(std::numeric_limits<double>::infinity()) * (1.0 + 1e-9);
  auto arc_chord = [&](const std::vector<Vec3>& path, std::size_t i) {  // the segment i -> i + 1
    if (i + 1 >= path.size() || std::hypot(path[i + 1].x - path[i].x, path[i + 1].y - path[i].y) > longest_chord)
      return false;
    return (i > 0 && is_turn(path[i - 1], path[i], path[i + 1])) ||
           (i + 2 < path.size() && is_turn(path[i], path[i + 1], path[i + 2]));
  };
  std::size_t turns = 0, arcs = 0;
  for (std::size_t v = 0; v < paths.size(); ++v) {
    const std::vector<Vec3>& path = paths[v];
    if (arcs_of(v)) {
      for (std::size_t i = 0; i + 1 < path.size(); ++i) arcs += arc_chord(path, i) && !(i > 0 && arc_chord(path, i - 1)) ? 1 : 0;
    } else {
      for (std::size_t i = 1; i + 1 < path.size(); ++i) turns += is_turn(path[i - 1], path[i], path[i + 1]) ? 1 : 0;
    }
  }
  const bool any_arcs = std::any_of(t.flies_arcs.begin(), t.flies_arcs.end(), [](bool b) { return b; });
  std::vector<LegendEntry> legend;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const std::size_t n = flights[k].size();
    const std::string who = fleet ? "vehicle " + std::to_string(k + 1) : "path";
    if (n > 1 && (fleet || n > 6)) {
      legend.push_back({LegendEntry::Symbol::line, who + " (" + std::to_string(n) + " sorties, dark to light)", color_of(k)});
    } else if (n > 1) {
      for (std::size_t j = 0; j < n; ++j)
        legend.push_back({LegendEntry::Symbol::line,
                          "sortie " + std::to_string(j + 1) + " (" + std::to_string(flights[k][j].waypoints.size()) +
                              " waypoints)",
                          sortie_color(color_of(k), j, n)});
    } else {
      legend.push_back({LegendEntry::Symbol::line, who + " (" + std::to_string(paths[k].size()) + " waypoints)", color_of(k)});
    }
  }
  // A fleet's other bases (its vehicles take off there), in their own colour.
  std::vector<Vec2> other_bases;
  auto note_base = [&](Vec2 b) {
    if (!(b == t.home) && std::find(other_bases.begin(), other_bases.end(), b) == other_bases.end()) other_bases.push_back(b);
  };
  for (const Vec2& b : t.vehicle_bases) note_base(b);
  for (const auto& legs : flights)
    for (const Leg& l : legs) note_base(l.takeoff), note_base(l.landing);
  const std::string home_label = set.cell(row, "home");
  const bool named_home = !home_label.empty() && home_label.front() != '(';
  legend.insert(legend.end(), {
      {LegendEntry::Symbol::arrow, "direction", color_of(0)},
  });
  if (!any_arcs || turns > 0) legend.push_back({LegendEntry::Symbol::ring, "turn (" + std::to_string(turns) + ")", kTurnColor});
  if (any_arcs) legend.push_back({LegendEntry::Symbol::line, "turn, flown as an arc (" + std::to_string(arcs) + ")", kTurnColor});
  legend.insert(legend.end(), {
      {LegendEntry::Symbol::dot, "start", kStartColor},
      {LegendEntry::Symbol::square, "home " + (named_home ? home_label + " " : "") + position_text(t.home, pos_decimals),
       kHomeColor, "none"},
      {LegendEntry::Symbol::dashed_line, "takeoff, return", kTransitColor},
      {LegendEntry::Symbol::box, "region", t.terrain ? "#dbe9f6" : "#eef3f8"}});
  if (!other_bases.empty())
    legend.push_back({LegendEntry::Symbol::square,
                      other_bases.size() == 1 ? "other base" : "other bases (" + std::to_string(other_bases.size()) + ")",
                      kBaseColor, kHomeColor});
  if (swaps)
    legend.push_back({LegendEntry::Symbol::diamond, "base of battery swaps (" + std::to_string(swaps) + " in all)", kSwapColor, "#000000"});
  if (!t.no_fly.empty()) legend.push_back({LegendEntry::Symbol::hatch, "no-fly zone", "url(#nofly)", "#CC0000"});
  if (footprint) legend.push_back({LegendEntry::Symbol::box, "footprint swept", kFootprintColor});
  if (t.prior) legend.push_back({LegendEntry::Symbol::box, "prior (scale below)", "#fd8d3c"});
  // The contour interval is known once the map's window is: the entry's
  // text is filled in below, its width reserved here.
  const std::size_t terrain_entry = legend.size();
  if (t.terrain) {
    legend.push_back({LegendEntry::Symbol::box, "hillshade (sun 315\u00b0, 45\u00b0)", "#a8a8a8"});
    legend.push_back({LegendEntry::Symbol::line, "contours every 0000 m (0000-0000 m)", "#7a5230"});
  }

  // The row's figures under the legend, each at its column's precision.
  std::vector<std::string> extra;
  if (fleet) {
    extra.push_back("paths " + cell_text(set, row, "path_length_m") + " m in all");
    extra.push_back(std::to_string(paths.size()) + " vehicles, makespan " + cell_text(set, row, "makespan_s") + " s");
    extra.push_back("last return " + cell_text(set, row, "rtl_time_s") + " s");
  } else {
    extra.push_back("path " + cell_text(set, row, "path_length_m") + " m");
    extra.push_back("mission " + cell_text(set, row, "mission_time_s") + " s");
    extra.push_back("return " + cell_text(set, row, "rtl_time_s") + " s");
  }
  if (swaps) {
    extra.push_back(std::to_string(swaps + sortie_vehicles) + " sorties, total " + cell_text(set, row, "total_time_s") + " s");
    // Swaps per base, in order of first use.
    std::vector<std::pair<Vec2, std::size_t>> per_base;
    for (const auto& legs : flights)
      for (std::size_t j = 0; j + 1 < legs.size(); ++j) {
        auto it = std::find_if(per_base.begin(), per_base.end(), [&](const auto& p) { return p.first == legs[j].landing; });
        if (it == per_base.end()) per_base.push_back({legs[j].landing, 1}); else ++it->second;
      }
    for (const auto& [b, count] : per_base)
      extra.push_back(std::to_string(count) + " swap" + (count == 1 ? "" : "s") + " at " +
                      (b == t.home ? std::string("home") : "base " + position_text(b, pos_decimals)));
  }
  if (!t.origin.empty()) extra.push_back(t.origin);
  if (const auto c = set.number(row, "coverage_ratio")) {
    std::vector<double> all;
    for (std::size_t r = 0; r < set.table.rows.size(); ++r)
      if (const auto x = set.number(r, "coverage_ratio")) all.push_back(100.0 * *x);
    extra.push_back("coverage " + fixed_number(*c * 100.0, column_decimals(all, "coverage_ratio")) + " %");
  }
  if (set.number(row, "pos")) extra.push_back("pos " + cell_text(set, row, "pos"));

  const double legend_w = std::max(legend_width(legend), 130.0);
  const double w = static_cast<double>(size.width);
  // The title block's height, measured on a scratch page.
  SvgDocument scratch(size.width, 100, title);
  const double top = draw_title(scratch, title, subtitle) + 6;
  const double pad = 0.08 * std::max(L, B);
  // The y ticks' room from the data range (the ticks do not depend on pixels).
  const double left = std::max(60.0, y_axis_margin(AxisScale(box.min.y - pad, box.max.y + pad, 1, 0)));
  const double right = w - legend_w - 30;
  const double bottom_margin = 52;
  // The side column: legend, figures, the prior's scale, the scale bar.
  const double side_h = legend_height(legend) + 14 + 16.0 * static_cast<double>(extra.size()) + (t.prior ? 62 : 0) + 40;
  double height = size.height;
  if (!size.height_given) {
    // The map at this width, then room for the legend column; at most 1.5 x the width.
    const double map_h = (right - left) * (B + 2 * pad) / std::max(L + 2 * pad, 1e-9);
    height = std::clamp(top + std::max(map_h, side_h) + bottom_margin, 300.0, std::max(300.0, 1.5 * w));
  }
  SvgDocument svg(size.width, static_cast<int>(std::lround(height)), title + " (" + subtitle + ")");
  draw_title(svg, title, subtitle);
  const PlotArea area{left, top, right, static_cast<double>(svg.height()) - bottom_margin};
  const auto [xs, ys] = equal_aspect_scales(box.min.x - pad, box.max.x + pad, box.min.y - pad, box.max.y + pad, area);
  draw_axes(svg, area, xs, ys, "x, east (m)", "y, north (m)");
  // The metres-to-pixel map (px = a + b x), for readers that check the figure's numbers.
  svg.raw("<desc id=\"map-scale\">x " + fixed_number(xs(0.0), 4) + " " + fixed_number(xs(1.0) - xs(0.0), 6) + " y " +
          fixed_number(ys(0.0), 4) + " " + fixed_number(ys(1.0) - ys(0.0), 6) + "</desc>\n");
  // The relief under everything; the area tinted over it, not hiding it.
  TerrainLayer relief;
  if (t.terrain) relief = draw_hillshade(svg, *t.terrain, xs, ys, area);
  const std::string region_style = relief.drawn ? R"(fill="#dbe9f6" fill-opacity="0.45" stroke="#333333" stroke-width="1.5")"
                                                : R"(fill="#eef3f8" stroke="#333333" stroke-width="1.5")";
  // Every part of a multi-part area, each with its holes.
  auto draw_parts = [&](const std::string& part_style, const std::string& hole_style) {
    for (std::size_t k = 0; k <= t.more_parts.size(); ++k) {
      const Region& part = k == 0 ? t.region : t.more_parts[k - 1];
      std::vector<Point2> outer;
      for (const Vec2& p : part.outer()) outer.push_back({xs(p.x), ys(p.y)});
      svg.polygon(outer, part_style);
      for (const Ring& h : part.holes()) {
        std::vector<Point2> hole;
        for (const Vec2& p : h) hole.push_back({xs(p.x), ys(p.y)});
        svg.polygon(hole, hole_style);
      }
    }
  };
  if (rect && t.region.holes().empty())
    svg.rect(xs(0), ys(B), xs(L) - xs(0), ys(0) - ys(B), region_style);
  else
    draw_parts(region_style, R"(fill="#ffffff" stroke="#333333" stroke-width="1")");
  // The prior over the region (its outline drawn again on top), so that a
  // reader sees where the mass is that the path went for.
  if (relief.drawn) {
    draw_contours(svg, *t.terrain, xs, ys, area, relief);
    legend[terrain_entry + 1].label = "contours every " + fixed_number(relief.interval_m, relief.interval_m < 1 ? 1 : 0) +
                                      " m (" + fixed_number(relief.lo_m, 0) + "-" + fixed_number(relief.hi_m, 0) + " m)";
  } else if (t.terrain) {
    legend.erase(legend.begin() + static_cast<std::ptrdiff_t>(terrain_entry), legend.begin() + static_cast<std::ptrdiff_t>(terrain_entry) + 2);
  }
  PriorLayer prior;
  if (t.prior) {
    prior = draw_prior(svg, *t.prior, xs, ys, relief.drawn ? 0.6 : 0.85);
    draw_parts(R"(fill="none" stroke="#333333" stroke-width="1.5")", R"(fill="none" stroke="#333333" stroke-width="1")");
  }
  // No-fly zones, hatched.
  if (!t.no_fly.empty()) {
    svg.raw(R"svg(<defs><pattern id="nofly" patternUnits="userSpaceOnUse" width="8" height="8" patternTransform="rotate(45)">)svg"
            R"svg(<line x1="0" y1="0" x2="0" y2="8" stroke="#CC0000" stroke-width="2"/></pattern></defs>)svg");
    for (const Ring& z : t.no_fly) {
      std::vector<Point2> zone;
      for (const Vec2& p : z) zone.push_back({xs(p.x), ys(p.y)});
      svg.polygon(zone, R"svg(fill="url(#nofly)" fill-opacity="0.6" stroke="#CC0000" stroke-width="1.5")svg");
    }
  }
  // Footprints first (under every path), then each vehicle's path.
  for (const std::vector<Vec3>& path : paths) {
    if (footprint && !path.empty()) {
      // The square of side sw along each leg, extended sw/2 past its ends
      // (one square for a one-waypoint path), as coverage_ratio counts it.
      const double half = t.sweep_width_m / 2.0;
      std::string d;
      auto add_leg = [&](Vec2 a, Vec2 b) {
        Vec2 u = b - a;
        const double len = norm(u);
        u = len > 0.0 ? (1.0 / len) * u : Vec2{1.0, 0.0};
        const Vec2 n{-u.y, u.x};
        const Vec2 p = a - half * u, q = b + half * u;
        const Vec2 c[4] = {p - half * n, q - half * n, q + half * n, p + half * n};
        for (int k = 0; k < 4; ++k) d += (k ? " L" : " M") + fixed_number(xs(c[k].x), 1) + " " + fixed_number(ys(c[k].y), 1);
        d += " Z";
      };
      if (path.size() == 1) add_leg(xy(path[0]), xy(path[0]));
      for (std::size_t i = 1; i < path.size(); ++i)
        if (!(xy(path[i - 1]) == xy(path[i]))) add_leg(xy(path[i - 1]), xy(path[i]));
      // One path, non-zero fill: overlaps are shaded once.
      svg.raw("<path d=\"" + d + "\" fill=\"" + kFootprintColor + "\" fill-opacity=\"0.55\" fill-rule=\"nonzero\"/>");
    }
  }
  const std::string transit = "stroke=\"" + kTransitColor + R"(" stroke-width="1.5" stroke-dasharray="5 4" fill="none")";
  std::vector<std::pair<Vec2, std::size_t>> swap_marks;  // a base and the vehicle that swapped there
  for (std::size_t v = 0; v < paths.size(); ++v) {
    const std::size_t n = flights[v].size();
    for (std::size_t j = 0; j < n; ++j) {
      const Leg& leg = flights[v][j];
      const std::string color = sortie_color(color_of(v), j, n);
      std::vector<Point2> px;
      for (const Vec3& p : leg.waypoints) px.push_back({xs(p.x), ys(p.y)});
      if (px.empty()) continue;
      // Takeoff to the first waypoint and back from the last, round the
      // no-fly zones as the mission flies them.
      std::vector<Vec2> outbound = leg.outbound, inbound = leg.inbound;
      if (!leg.given) {
        const HomeLegs legs = home_legs(leg.takeoff, leg.waypoints, t.keep_out);
        outbound = legs.outbound;
        inbound = legs.inbound;
      }
      std::vector<Point2> out_leg = {{xs(leg.takeoff.x), ys(leg.takeoff.y)}}, back_leg = {px.back()};
      for (const Vec2& c : outbound) out_leg.push_back({xs(c.x), ys(c.y)});
      out_leg.push_back(px.front());
      for (const Vec2& c : inbound) back_leg.push_back({xs(c.x), ys(c.y)});
      back_leg.push_back({xs(leg.landing.x), ys(leg.landing.y)});
      svg.polyline(out_leg, transit);
      svg.polyline(back_leg, transit);
      svg.polyline(px, "fill=\"none\" stroke=\"" + color + R"(" stroke-width="2.5" stroke-linejoin="round")");
      if (j + 1 < n) swap_marks.push_back({leg.landing, v});
      // One arrow per leg long enough to hold it; at most about 40 a vehicle.
      const std::size_t legs = px.size() - 1;
      const std::size_t every = std::max<std::size_t>(1, (paths[v].size() + 39) / 40);
      for (std::size_t i = 0; i < legs; i += every) {
        const double dx = px[i + 1].first - px[i].first, dy = px[i + 1].second - px[i].second;
        if (std::hypot(dx, dy) < 24) continue;
        svg.polygon(arrow_head((px[i].first + px[i + 1].first) / 2, (px[i].second + px[i + 1].second) / 2, dx, dy, 7),
                    "fill=\"" + color + "\"");
      }
    }
    const std::vector<Vec3>& path = paths[v];
    std::vector<Point2> px;
    for (const Vec3& p : path) px.push_back({xs(p.x), ys(p.y)});
    if (arcs_of(v)) {
      // Each arc over the path, its chords in the turn colour.
      for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        if (!arc_chord(path, i)) continue;
        std::size_t j = i;
        while (arc_chord(path, j + 1)) ++j;
        svg.polyline(std::vector<Point2>(px.begin() + static_cast<std::ptrdiff_t>(i),
                                         px.begin() + static_cast<std::ptrdiff_t>(j + 2)),
                     "fill=\"none\" stroke=\"" + kTurnColor + R"(" stroke-width="2.5" stroke-linejoin="round")");
        i = j;
      }
    } else {
      for (std::size_t i = 1; i + 1 < path.size(); ++i)
        if (is_turn(path[i - 1], path[i], path[i + 1]))
          svg.circle(px[i].first, px[i].second, 3.5, "fill=\"#ffffff\" stroke=\"" + kTurnColor + R"(" stroke-width="2")");
    }
    if (!px.empty())
      svg.circle(px.front().first, px.front().second, 5, "fill=\"" + kStartColor + R"(" stroke="#333333")");
  }
  draw_contour_labels(svg, relief);
  svg.rect(xs(t.home.x) - 6, ys(t.home.y) - 6, 12, 12, "fill=\"" + kHomeColor + "\"");
  for (const Vec2& b : other_bases)
    svg.rect(xs(b.x) - 6, ys(b.y) - 6, 12, 12, "fill=\"" + kBaseColor + "\" stroke=\"" + kHomeColor + "\" stroke-width=\"2\"");
  // The bases where batteries are swapped: a diamond beside each (the
  // counts are in the legend and under it).
  std::vector<Vec2> swap_bases;
  for (const auto& [b, v] : swap_marks)
    if (std::find(swap_bases.begin(), swap_bases.end(), b) == swap_bases.end()) swap_bases.push_back(b);
  for (const Vec2& b : swap_bases) {
    const double x = xs(b.x) + 15, y = ys(b.y) - 13;
    svg.polygon({{x, y - 7}, {x + 7, y}, {x, y + 7}, {x - 7, y}},
                "fill=\"" + kSwapColor + R"(" stroke="#000000" stroke-width="1.5")");
  }

  const double legend_bottom = draw_legend(svg, w - 10, area.top, legend);
  for (std::size_t i = 0; i < extra.size(); ++i)
    svg.text(w - 10, legend_bottom + 18 + 16.0 * static_cast<double>(i), shorten_text(extra[i], legend_w + 20, 12),
             R"(text-anchor="end" font-size="12")");
  const double bar_w = std::max(text_width("prior, per km\u00b2 (cells of 000 m)", 12), legend_w - 10);
  const double prior_y = legend_bottom + 18 + 16.0 * static_cast<double>(extra.size()) + 10;
  draw_prior_scale(svg, w - 10 - bar_w, prior_y, bar_w, prior);
  // The scale bar at the foot of the side column, off the map; inside the
  // map's corner when the column has no room left (a small --height).
  const double bar_max = std::min(legend_w, area.width() / 3);
  const double bar_y = (prior.drawn ? prior_y + 36 : prior_y - 4) + 24;
  if (bar_y + 4 <= static_cast<double>(svg.height()) - 8)
    draw_scale_bar(svg, w - 10 - bar_max, bar_y, xs, bar_max);
  else
    draw_scale_bar(svg, area.left + 12, area.bottom - 12, xs, area.width() / 4);
  return svg.str();
}

}  // namespace sarbench
