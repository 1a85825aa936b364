// Coverage figure: the region, the pattern's path with direction arrows,
// its turns, the start waypoint and home, a scale bar. A fleet's vehicles
// each in their own colour.
#include <algorithm>
#include <cmath>

#include "analysis/analysis_error.hpp"
#include "analysis/number_format.hpp"
#include "analysis/plot/plot_frame.hpp"
#include "analysis/plot/plots.hpp"
#include "analysis/plot/prior_layer.hpp"
#include "analysis/plot/trial_artifacts.hpp"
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

std::string plot_coverage_svg(const ResultsSet& set, std::uint64_t trial, const CoverageScene& t, PlotSize size,
                              bool footprint) {
  const std::size_t row = find_trial_row(set, trial);
  const std::vector<std::vector<Vec3>> paths = read_trial_paths(set, trial);
  const bool fleet = paths.size() > 1;
  auto color_of = [&](std::size_t k) { return fleet ? kVehicleColors[k % kVehicleColors.size()] : kPathColor; };
  Box2 box = t.region.bounds();
  for (const Region& part : t.more_parts) {
    const Box2 o = part.bounds();
    box.min = {std::min(box.min.x, o.min.x), std::min(box.min.y, o.min.y)};
    box.max = {std::max(box.max.x, o.max.x), std::max(box.max.y, o.max.y)};
  }
  const double L = box.width(), B = box.height();

  // A rectangle's sides exactly; another area's bounding box to the metre.
  const bool rect = t.region.as_rectangle().has_value() && t.more_parts.empty();
  const std::string size_text = rect ? exact_number(L) + " m x " + exact_number(B) + " m"
                                     : fixed_number(L, 0) + " m x " + fixed_number(B, 0) + " m box";
  const std::string title = t.algorithm + ", region " + t.region_name + " (" + size_text + "), sweep width " +
                            exact_number(t.sweep_width_m) + " m, trial " + std::to_string(trial);
  SvgDocument svg(size.width, size.height, title);
  draw_title(svg, title);
  std::size_t turns = 0;
  for (const std::vector<Vec3>& path : paths)
    for (std::size_t i = 1; i + 1 < path.size(); ++i) turns += is_turn(path[i - 1], path[i], path[i + 1]) ? 1 : 0;
  std::vector<LegendEntry> legend;
  if (fleet)
    for (std::size_t k = 0; k < paths.size(); ++k)
      legend.push_back({LegendEntry::Symbol::line,
                        "vehicle " + std::to_string(k + 1) + " (" + std::to_string(paths[k].size()) + " waypoints)",
                        color_of(k)});
  else
    legend.push_back({LegendEntry::Symbol::line, "path (" + std::to_string(paths[0].size()) + " waypoints)", kPathColor});
  legend.insert(legend.end(), {
      {LegendEntry::Symbol::arrow, "direction", color_of(0)},
      {LegendEntry::Symbol::dot, "turn (" + std::to_string(turns) + ")", kTurnColor},
      {LegendEntry::Symbol::dot, "start", kStartColor},
      {LegendEntry::Symbol::box, "home " + set.cell(row, "home"), kHomeColor},
      {LegendEntry::Symbol::dashed_line, "takeoff, return", kTransitColor},
      {LegendEntry::Symbol::box, "region", "#eef3f8"}});
  // A fleet's other bases (its vehicles take off there), in their own colour.
  std::vector<Vec2> other_bases;
  for (const Vec2& b : t.vehicle_bases)
    if (!(b == t.home) && std::find(other_bases.begin(), other_bases.end(), b) == other_bases.end())
      other_bases.push_back(b);
  if (!other_bases.empty())
    legend.push_back({LegendEntry::Symbol::box,
                      other_bases.size() == 1 ? "other base" : "other bases (" + std::to_string(other_bases.size()) + ")",
                      kBaseColor});
  if (!t.no_fly.empty()) legend.push_back({LegendEntry::Symbol::box, "no-fly zone", "#CC0000"});
  if (footprint) legend.push_back({LegendEntry::Symbol::box, "footprint swept", kFootprintColor});
  if (t.prior) legend.push_back({LegendEntry::Symbol::box, "prior (scale below)", "#fd8d3c"});
  const double legend_w = legend_width(legend);
  const PlotArea area{70, 40, static_cast<double>(size.width) - legend_w - 25, static_cast<double>(size.height) - 60};
  const double pad = 0.08 * std::max(L, B);
  const auto [xs, ys] = equal_aspect_scales(box.min.x - pad, box.max.x + pad, box.min.y - pad, box.max.y + pad, area);
  draw_axes(svg, area, xs, ys, "x, east (m)", "y, north (m)");

  const std::string region_style = R"(fill="#eef3f8" stroke="#333333" stroke-width="1.5")";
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
  PriorLayer prior;
  if (t.prior) {
    prior = draw_prior(svg, *t.prior, xs, ys);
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
  for (std::size_t v = 0; v < paths.size(); ++v) {
    const std::vector<Vec3>& path = paths[v];
    std::vector<Point2> px;
    for (const Vec3& p : path) px.push_back({xs(p.x), ys(p.y)});
    if (!px.empty()) {
      // Takeoff from home to the first waypoint and return from the last.
      const std::string transit =
          "stroke=\"" + kTransitColor + R"(" stroke-width="1.5" stroke-dasharray="5 4" fill="none")";
      // Round the no-fly zones as the mission flies them.
      const Vec2 home = v < t.vehicle_bases.size() ? t.vehicle_bases[v] : t.home;
      const HomeLegs legs = home_legs(home, path, t.keep_out);
      std::vector<Point2> out_leg = {{xs(home.x), ys(home.y)}}, back_leg = {px.back()};
      for (const Vec2& c : legs.outbound) out_leg.push_back({xs(c.x), ys(c.y)});
      out_leg.push_back(px.front());
      for (const Vec2& c : legs.inbound) back_leg.push_back({xs(c.x), ys(c.y)});
      back_leg.push_back({xs(home.x), ys(home.y)});
      svg.polyline(out_leg, transit);
      svg.polyline(back_leg, transit);
      svg.polyline(px, "fill=\"none\" stroke=\"" + color_of(v) + R"(" stroke-width="2.5" stroke-linejoin="round")");
    }
    // One arrow per leg long enough to hold it; at most about 40.
    const std::size_t legs = px.size() > 1 ? px.size() - 1 : 0;
    const std::size_t every = std::max<std::size_t>(1, (legs + 39) / 40);
    for (std::size_t i = 0; i < legs; i += every) {
      const double dx = px[i + 1].first - px[i].first, dy = px[i + 1].second - px[i].second;
      if (std::hypot(dx, dy) < 24) continue;
      svg.polygon(arrow_head((px[i].first + px[i + 1].first) / 2, (px[i].second + px[i + 1].second) / 2, dx, dy, 7),
                  "fill=\"" + color_of(v) + "\"");
    }
    for (std::size_t i = 1; i + 1 < path.size(); ++i)
      if (is_turn(path[i - 1], path[i], path[i + 1])) {
        svg.circle(px[i].first, px[i].second, 3.5, "fill=\"#ffffff\" stroke=\"" + kTurnColor + R"(" stroke-width="2")");
      }
    if (!px.empty())
      svg.circle(px.front().first, px.front().second, 6, "fill=\"" + kStartColor + R"(" stroke="#333333")");
  }
  svg.rect(xs(t.home.x) - 6, ys(t.home.y) - 6, 12, 12, "fill=\"" + kHomeColor + "\"");
  for (const Vec2& b : other_bases)
    svg.rect(xs(b.x) - 6, ys(b.y) - 6, 12, 12, "fill=\"" + kBaseColor + "\" stroke=\"" + kHomeColor + "\" stroke-width=\"2\"");
  draw_scale_bar(svg, area.left + 12, area.bottom - 12, xs, area.width() / 4);
  draw_legend(svg, size.width - 10, area.top, legend);

  // The row's figures under the legend.
  const std::vector<std::string> stats = {
      "path " + display_number(set.number(row, "path_length_m").value_or(NAN), "path_length_m") + " m",
      "mission " + display_number(set.number(row, "mission_time_s").value_or(NAN), "mission_time_s") + " s",
      "return " + display_number(set.number(row, "rtl_time_s").value_or(NAN), "rtl_time_s") + " s"};
  std::vector<std::string> extra = stats;
  if (fleet) {
    extra[0] = "paths " + display_number(set.number(row, "path_length_m").value_or(NAN), "path_length_m") + " m in all";
    extra[1] = std::to_string(paths.size()) + " vehicles, makespan " +
               display_number(set.number(row, "makespan_s").value_or(NAN), "makespan_s") + " s";
    extra[2] = "last return " + display_number(set.number(row, "rtl_time_s").value_or(NAN), "rtl_time_s") + " s";
  }
  if (!t.origin.empty()) extra.push_back(t.origin);
  if (const auto c = set.number(row, "coverage_ratio")) extra.push_back("coverage " + fixed_number(*c * 100.0, 2) + " %");
  if (const auto p = set.number(row, "pos")) extra.push_back("pos " + fixed_number(*p, 4));
  for (std::size_t i = 0; i < extra.size(); ++i)
    svg.text(size.width - 10, area.top + 18.0 * static_cast<double>(legend.size()) + 26 + 16.0 * static_cast<double>(i),
             extra[i], R"(text-anchor="end" font-size="12")");
  const double bar_w = std::max(120.0, legend_w - 10);
  draw_prior_scale(svg, size.width - 10 - bar_w,
                   area.top + 18.0 * static_cast<double>(legend.size()) + 26 + 16.0 * static_cast<double>(extra.size()) + 18,
                   bar_w, prior);
  return svg.str();
}

}  // namespace sarbench
