// Reach figure: the trial's world (bounds, obstacles, a terrain's contours
// and silhouette), the planner's tree and the path from start to goal, in
// a top (x-y) and a side (x-z) view; over a terrain whose start and goal lie
// farther apart in y than in x, the side view is y-z.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/analysis_error.hpp"
#include "analysis/number_format.hpp"
#include "analysis/plot/plot_frame.hpp"
#include "analysis/plot/plots.hpp"
#include "analysis/plot/terrain_mesh_layer.hpp"
#include "analysis/plot/trial_artifacts.hpp"

namespace sarbench {

namespace {

const std::string kObstacle = R"(fill="#8c8c8c" fill-opacity="0.55" stroke="#505050" stroke-width="1")";
const std::string kTreeColor = "#9ab8d0";
const std::string kPathColor = "#D55E00";
const std::string kStartColor = "#009E73";
const std::string kGoalColor = "#CC0000";
const std::string kGroundColor = "#9c7a4f";
const std::string kGroundHighest = "#e0d2bd";

// One view: which world axes are horizontal and vertical on screen.
struct View {
  bool side;             // false: x-y (top), true: x-z or y-z (side)
  bool along_y = false;  // side view only: y across the figure instead of x
  double h(const Vec3& p) const { return side && along_y ? p.y : p.x; }
  double v(const Vec3& p) const { return side ? p.z : p.y; }
};

void draw_obstacle(SvgDocument& svg, const Obstacle& o, const View& view, const AxisScale& xs, const AxisScale& ys) {
  const double r = std::abs(xs(o.radius) - xs(0));
  const Vec3& p = o.position;
  switch (o.kind) {
    case ObstacleKind::sphere:
      svg.circle(xs(view.h(p)), ys(view.v(p)), r, kObstacle);
      break;
    case ObstacleKind::cylinder:
      if (view.side)
        svg.rect(xs(view.h(p) - o.radius), ys(p.z + o.height), 2 * r, ys(p.z) - ys(p.z + o.height), kObstacle);
      else
        svg.circle(xs(p.x), ys(p.y), r, kObstacle);
      break;
    case ObstacleKind::cone:
      if (view.side) {
        const double c = view.h(p);
        svg.polygon({{xs(c - o.radius), ys(p.z)}, {xs(c + o.radius), ys(p.z)}, {xs(c), ys(p.z + o.height)}}, kObstacle);
      } else {
        svg.circle(xs(p.x), ys(p.y), r, kObstacle);
        svg.circle(xs(p.x), ys(p.y), 1.5, R"(fill="#505050")");  // apex
      }
      break;
    case ObstacleKind::box: {
      const double a = o.yaw_deg * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
      const double hx = o.size.x / 2, hy = o.size.y / 2, hz = o.size.z / 2;
      if (view.side) {
        const double ex = view.along_y ? std::abs(s) * hx + std::abs(c) * hy : std::abs(c) * hx + std::abs(s) * hy;
        const double m = view.h(p);
        svg.rect(xs(m - ex), ys(p.z + hz), xs(m + ex) - xs(m - ex), ys(p.z - hz) - ys(p.z + hz), kObstacle);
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
        const auto across = [&view](const Vec2& v) { return view.along_y ? v.y : v.x; };
        double lo = across(o.rings.front().front()), hi = lo;
        for (const Vec2& v : o.rings.front()) lo = std::min(lo, across(v)), hi = std::max(hi, across(v));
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
  const auto [xs, ys] = equal_aspect_scales(view.h(world.bounds_min), view.h(world.bounds_max),
                                            view.v(world.bounds_min), view.v(world.bounds_max), area);
  draw_axes(svg, area, xs, ys, view.side && view.along_y ? "y (m)" : "x (m)",
            view.side ? (world.terrain ? "z, above sea level (m)" : "z, up (m)") : "y (m)");
  svg.text((area.left + area.right) / 2, area.top - 6,
           view.side ? (view.along_y ? "side view (y-z)" : "side view (x-z)") : "top view (x-y)",
           R"(text-anchor="middle" font-size="13")");
  if (world.terrain) {
    if (view.side) {
      draw_terrain_silhouette(svg, *world.terrain, view.along_y, xs, ys, world.bounds_min, world.bounds_max,
                              kGroundHighest);
      // The ground under the path, every half metre along it.
      std::vector<Point2> under;
      for (std::size_t i = 1; i < path.size(); ++i) {
        const Vec3 a = path[i - 1], b = path[i];
        const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / 0.5)));
        for (int k = i == 1 ? 0 : 1; k <= n; ++k) {
          const Vec3 q = a + (static_cast<double>(k) / n) * (b - a);
          const double z = world.terrain->height({q.x, q.y});
          if (std::isfinite(z)) under.push_back({xs(view.h(q)), ys(z)});
        }
      }
      if (under.size() > 1)
        svg.polyline(under, "fill=\"none\" stroke=\"" + kGroundColor + R"(" stroke-width="1.5")");
    } else {
      draw_terrain_contours(svg, *world.terrain, contour_interval(*world.terrain), xs, ys, world.bounds_min,
                            world.bounds_max, kGroundColor);
    }
  }
  svg.rect(xs(view.h(world.bounds_min)), ys(view.v(world.bounds_max)),
           xs(view.h(world.bounds_max)) - xs(view.h(world.bounds_min)),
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
  for (const auto& [a, b] : tree) svg.line(xs(view.h(a)), ys(view.v(a)), xs(view.h(b)), ys(view.v(b)), "");
  svg.end_group();
  std::vector<Point2> px;
  for (const Vec3& p : path) px.push_back({xs(view.h(p)), ys(view.v(p))});
  if (px.size() > 1)
    svg.polyline(px, "fill=\"none\" stroke=\"" + kPathColor + R"(" stroke-width="2.5" stroke-linejoin="round")");
  const double tol_px = std::abs(xs(goal_tolerance) - xs(0));
  svg.circle(xs(view.h(goal)), ys(view.v(goal)), tol_px, "fill=\"none\" stroke=\"" + kGoalColor + R"(" stroke-width="1")");
  svg.circle(xs(view.h(start)), ys(view.v(start)), 5, "fill=\"" + kStartColor + R"(" stroke="#333333")");
  svg.circle(xs(view.h(goal)), ys(view.v(goal)), 5, "fill=\"" + kGoalColor + R"(" stroke="#333333")");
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
  if (world.terrain) {
    legend.insert(legend.begin() + 1,
                  {{LegendEntry::Symbol::line,
                    "ground, contours every " + exact_number(contour_interval(*world.terrain)) + " m", kGroundColor},
                   {LegendEntry::Symbol::line, "ground under the path (side)", kGroundColor},
                   {LegendEntry::Symbol::box, "highest ground across (side)", kGroundHighest}});
  }
  const double legend_w = legend_width(legend), gap = 75;
  const double panel_w = (w - 60 - legend_w - gap - 10) / 2;
  const PlotArea top{60, top_y, 60 + panel_w, h - 50};
  const PlotArea side{top.right + gap, top_y, top.right + gap + panel_w, h - 50};
  const bool along_y = world.terrain && std::abs(t.goal.y - t.start.y) > std::abs(t.goal.x - t.start.x);
  draw_view(svg, top, View{false}, world, tree, path, t.start, t.goal, t.goal_tolerance_m);
  draw_view(svg, side, View{true, along_y}, world, tree, path, t.start, t.goal, t.goal_tolerance_m);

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
