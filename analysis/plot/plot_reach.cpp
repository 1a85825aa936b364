// Reach figure: the trial's world (bounds, obstacles), the planner's tree
// and the path from start to goal, in a top (x-y) and a side (x-z) view.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/analysis_error.hpp"
#include "analysis/number_format.hpp"
#include "analysis/plot/plot_frame.hpp"
#include "analysis/plot/plots.hpp"
#include "analysis/plot/trial_artifacts.hpp"

namespace sarbench {

namespace {

const std::string kObstacle = R"(fill="#8c8c8c" fill-opacity="0.55" stroke="#505050" stroke-width="1")";
const std::string kTreeColor = "#9ab8d0";
const std::string kPathColor = "#D55E00";
const std::string kStartColor = "#009E73";
const std::string kGoalColor = "#CC0000";

// One view: which world axes are horizontal and vertical on screen.
struct View {
  bool side;  // false: x-y (top), true: x-z (side)
  double h(const Vec3& p) const { return p.x; }
  double v(const Vec3& p) const { return side ? p.z : p.y; }
};

void draw_obstacle(SvgDocument& svg, const Obstacle& o, const View& view, const AxisScale& xs, const AxisScale& ys) {
  const double r = std::abs(xs(o.radius) - xs(0));
  const Vec3& p = o.position;
  switch (o.kind) {
    case ObstacleKind::sphere:
      svg.circle(xs(p.x), ys(view.v(p)), r, kObstacle);
      break;
    case ObstacleKind::cylinder:
      if (view.side)
        svg.rect(xs(p.x - o.radius), ys(p.z + o.height), 2 * r, ys(p.z) - ys(p.z + o.height), kObstacle);
      else
        svg.circle(xs(p.x), ys(p.y), r, kObstacle);
      break;
    case ObstacleKind::cone:
      if (view.side) {
        svg.polygon({{xs(p.x - o.radius), ys(p.z)}, {xs(p.x + o.radius), ys(p.z)}, {xs(p.x), ys(p.z + o.height)}},
                    kObstacle);
      } else {
        svg.circle(xs(p.x), ys(p.y), r, kObstacle);
        svg.circle(xs(p.x), ys(p.y), 1.5, R"(fill="#505050")");  // apex
      }
      break;
    case ObstacleKind::box: {
      const double a = o.yaw_deg * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
      const double hx = o.size.x / 2, hy = o.size.y / 2, hz = o.size.z / 2;
      if (view.side) {
        const double ex = std::abs(c) * hx + std::abs(s) * hy;
        svg.rect(xs(p.x - ex), ys(p.z + hz), xs(p.x + ex) - xs(p.x - ex), ys(p.z - hz) - ys(p.z + hz), kObstacle);
      } else {
        std::vector<Point2> corners;
        for (const auto& [u, w] : {std::pair{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}})
          corners.push_back({xs(p.x + c * u - s * w), ys(p.y + s * u + c * w)});
        svg.polygon(corners, kObstacle);
      }
      break;
    }
    case ObstacleKind::prism: {
      if (o.rings.empty()) break;
      if (view.side) {
        double lo = o.rings.front().front().x, hi = lo;
        for (const Vec2& v : o.rings.front()) lo = std::min(lo, v.x), hi = std::max(hi, v.x);
        svg.rect(xs(lo), ys(p.z + o.height), xs(hi) - xs(lo), ys(p.z) - ys(p.z + o.height), kObstacle);
        break;
      }
      // The footprint; its holes (courtyards) drawn over it in white.
      for (std::size_t i = 0; i < o.rings.size(); ++i) {
        std::vector<Point2> ring;
        for (const Vec2& v : o.rings[i]) ring.push_back({xs(v.x), ys(v.y)});
        svg.polygon(ring, i == 0 ? kObstacle : R"(fill="#ffffff" stroke="#505050" stroke-width="1")");
      }
      break;
    }
  }
}

void draw_view(SvgDocument& svg, const PlotArea& area, const View& view, const WorldSpec& world,
               const std::vector<std::pair<Vec3, Vec3>>& tree, const std::vector<Vec3>& path, const Vec3& start,
               const Vec3& goal, double goal_tolerance) {
  const auto [xs, ys] = equal_aspect_scales(world.bounds_min.x, world.bounds_max.x, view.v(world.bounds_min),
                                            view.v(world.bounds_max), area);
  draw_axes(svg, area, xs, ys, "x (m)", view.side ? "z, up (m)" : "y (m)");
  svg.text((area.left + area.right) / 2, area.top - 6, view.side ? "side view (x-z)" : "top view (x-y)",
           R"(text-anchor="middle" font-size="13")");
  svg.rect(xs(world.bounds_min.x), ys(view.v(world.bounds_max)), xs(world.bounds_max.x) - xs(world.bounds_min.x),
           ys(view.v(world.bounds_min)) - ys(view.v(world.bounds_max)),
           R"(fill="none" stroke="#333333" stroke-width="1" stroke-dasharray="2 2")");
  // Top view: lower obstacles first so taller ones stay visible.
  std::vector<Obstacle> obstacles = world.obstacles;
  if (!view.side)
    std::stable_sort(obstacles.begin(), obstacles.end(), [](const Obstacle& a, const Obstacle& b) {
      return a.position.z + a.height < b.position.z + b.height;
    });
  for (const Obstacle& o : obstacles) draw_obstacle(svg, o, view, xs, ys);
  svg.begin_group("stroke=\"" + kTreeColor + R"(" stroke-width="0.8")");
  for (const auto& [a, b] : tree) svg.line(xs(a.x), ys(view.v(a)), xs(b.x), ys(view.v(b)), "");
  svg.end_group();
  std::vector<Point2> px;
  for (const Vec3& p : path) px.push_back({xs(p.x), ys(view.v(p))});
  if (px.size() > 1)
    svg.polyline(px, "fill=\"none\" stroke=\"" + kPathColor + R"(" stroke-width="2.5" stroke-linejoin="round")");
  const double tol_px = std::abs(xs(goal_tolerance) - xs(0));
  svg.circle(xs(goal.x), ys(view.v(goal)), tol_px, "fill=\"none\" stroke=\"" + kGoalColor + R"(" stroke-width="1")");
  svg.circle(xs(start.x), ys(view.v(start)), 5, "fill=\"" + kStartColor + R"(" stroke="#333333")");
  svg.circle(xs(goal.x), ys(view.v(goal)), 5, "fill=\"" + kGoalColor + R"(" stroke="#333333")");
  draw_scale_bar(svg, area.left + 8, area.bottom - 8, xs, area.width() / 4);
}

}  // namespace

std::string plot_reach_svg(const ResultsSet& set, std::uint64_t trial, const ReachScene& t, PlotSize size) {
  const std::size_t row = find_trial_row(set, trial);
  const WorldSpec& world = t.world;
  const std::string status = set.cell(row, "status");
  const std::vector<Vec3> path = status == "ok" ? read_trial_path(set, trial) : std::vector<Vec3>{};
  const std::vector<std::pair<Vec3, Vec3>> tree = read_trial_tree(set, trial);

  const std::string title = t.algorithm + ", trial " + std::to_string(trial) + ": " + status;
  std::string params = t.params;
  for (std::size_t k = params.find(';'); k != std::string::npos; k = params.find(';', k + 2)) params.replace(k, 1, ", ");
  const std::string subtitle =
      (params.empty() ? std::string() : params + ", ") + "seed index " + std::to_string(t.seed_index);
  SvgDocument svg(size.width, size.height, title + " (" + subtitle + ")");
  const double top_y = draw_title(svg, title, subtitle) + 18;
  const double w = static_cast<double>(size.width), h = static_cast<double>(size.height);
  std::vector<LegendEntry> legend = {
      {LegendEntry::Symbol::box, "obstacle", "#8c8c8c"},
      {LegendEntry::Symbol::line, "tree (" + std::to_string(tree.size()) + " edges)", kTreeColor},
      {LegendEntry::Symbol::line, status == "ok" ? "path (" + std::to_string(path.size()) + " waypoints)" : "no path",
       kPathColor},
      {LegendEntry::Symbol::dot, "start", kStartColor},
      {LegendEntry::Symbol::dot, "goal (tolerance " + exact_number(t.goal_tolerance_m) + " m)", kGoalColor}};
  const double legend_w = legend_width(legend), gap = 75;
  const double panel_w = (w - 60 - legend_w - gap - 10) / 2;
  const PlotArea top{60, top_y, 60 + panel_w, h - 50};
  const PlotArea side{top.right + gap, top_y, top.right + gap + panel_w, h - 50};
  draw_view(svg, top, View{false}, world, tree, path, t.start, t.goal, t.goal_tolerance_m);
  draw_view(svg, side, View{true}, world, tree, path, t.start, t.goal, t.goal_tolerance_m);

  const double legend_bottom = draw_legend(svg, w - 10, top_y, legend);
  std::vector<std::string> stats;
  if (const auto v = set.number(row, "iterations")) stats.push_back("iterations " + exact_number(*v));
  if (const auto v = set.number(row, "path_length_m"))
    stats.push_back("path " + display_number(*v, "path_length_m") + " m");
  if (const auto v = set.number(row, "flight_time_s"))
    stats.push_back("flight " + display_number(*v, "flight_time_s") + " s");
  for (std::size_t i = 0; i < stats.size(); ++i)
    svg.text(w - 10, legend_bottom + 18 + 16.0 * static_cast<double>(i), stats[i],
             R"(text-anchor="end" font-size="12")");
  return svg.str();
}

}  // namespace sarbench
