#include "analysis/plot/terrain_layer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/number_format.hpp"
#include "analysis/svg/png_image.hpp"
#include "core/terrain/contour_lines.hpp"
#include "core/terrain/hillshade.hpp"

namespace sarbench {

namespace {

const std::string kContourColor = "#7a5230";

// Local metres of the plot area's corners (the scales are linear).
std::pair<Vec2, Vec2> area_box(const AxisScale& xs, const AxisScale& ys, const PlotArea& a) {
  const auto invert = [](const AxisScale& s, double px) {
    const double p0 = s(s.lo()), p1 = s(s.hi());
    return s.lo() + (px - p0) / (p1 - p0) * (s.hi() - s.lo());
  };
  const double x0 = invert(xs, a.left), x1 = invert(xs, a.right);
  const double y0 = invert(ys, a.bottom), y1 = invert(ys, a.top);
  return {{std::min(x0, x1), std::min(y0, y1)}, {std::max(x0, x1), std::max(y0, y1)}};
}

std::string g6(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", v);
  return buf;
}

std::string clip_open(const PlotArea& a) {
  return "<clipPath id=\"terrain-clip\"><rect x=\"" + SvgDocument::num(a.left) + "\" y=\"" + SvgDocument::num(a.top) +
         "\" width=\"" + SvgDocument::num(a.width()) + "\" height=\"" + SvgDocument::num(a.height()) +
         "\"/></clipPath>";
}

}  // namespace

TerrainLayer draw_hillshade(SvgDocument& svg, const TerrainGrid& grid, const AxisScale& xs, const AxisScale& ys,
                            const PlotArea& area) {
  TerrainLayer layer;
  const auto [lo, hi] = area_box(xs, ys, area);
  const CellWindow w = cells_within(grid, lo, hi, 2);
  if (w.row0 >= w.row1() || w.col0 >= w.col1()) return layer;
  // Blocks of k x k cells when a cell is under a pixel.
  const double px_per_m = std::abs(xs(1.0) - xs(0.0));
  const double cell_px = grid.resolution_m() * px_per_m;
  const std::size_t k = cell_px >= 1.0 ? 1 : static_cast<std::size_t>(std::ceil(1.0 / cell_px));
  layer.block_cells = k;
  const std::size_t W = (w.col1() - w.col0 + k - 1) / k, H = (w.row1() - w.row0 + k - 1) / k;
  std::vector<std::uint8_t> px(2 * W * H, 0);
  double zlo = INFINITY, zhi = -INFINITY;
  const Sun sun;
  for (std::size_t j = 0; j < H; ++j)
    for (std::size_t i = 0; i < W; ++i) {
      double sum = 0.0;
      std::size_t n = 0;
      for (std::size_t r = w.row0 + j * k; r < std::min(w.row1(), w.row0 + (j + 1) * k); ++r)
        for (std::size_t c = w.col0 + i * k; c < std::min(w.col1(), w.col0 + (i + 1) * k); ++c) {
          const Vec2 g = cell_gradient(grid, r, c);
          if (std::isnan(g.x)) continue;
          sum += hillshade(g, sun), ++n;
          const double z = grid.at(r, c);
          // The heights within the map, for the contour interval.
          const Vec2 p = grid.placement().local(static_cast<double>(c), static_cast<double>(r));
          if (p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y) zlo = std::min(zlo, z), zhi = std::max(zhi, z);
        }
      if (n == 0) continue;
      px[2 * (j * W + i)] = static_cast<std::uint8_t>(std::lround(255.0 * sum / static_cast<double>(n)));
      px[2 * (j * W + i) + 1] = 255;
    }
  if (!(zhi >= zlo)) return layer;
  layer.drawn = true, layer.lo_m = zlo, layer.hi_m = zhi;
  // Image pixel (u, v) -> cell index (col0 - 1/2 + k u, row0 - 1/2 + k v)
  // -> local metres -> SVG pixels: one affine map.
  const GridPlacement& p = grid.placement();
  const Vec2 o = p.local(0, 0), lc = p.local(1, 0) - o, lr = p.local(0, 1) - o;
  const double bx = xs(1.0) - xs(0.0), ax = xs(0.0), by = ys(1.0) - ys(0.0), ay = ys(0.0);
  const double kk = static_cast<double>(k);
  const double c_at = static_cast<double>(w.col0) - 0.5, r_at = static_cast<double>(w.row0) - 0.5;
  const double a = bx * lc.x * kk, c = bx * lr.x * kk, e = ax + bx * (o.x + lc.x * c_at + lr.x * r_at);
  const double b = by * lc.y * kk, d = by * lr.y * kk, f = ay + by * (o.y + lc.y * c_at + lr.y * r_at);
  svg.raw("<defs>" + clip_open(area) + "</defs>");
  svg.raw("<g clip-path=\"url(#terrain-clip)\"><image id=\"hillshade\" x=\"0\" y=\"0\" width=\"" + std::to_string(W) +
          "\" height=\"" + std::to_string(H) + "\" preserveAspectRatio=\"none\" opacity=\"0.55\" transform=\"matrix(" +
          g6(a) + " " + g6(b) + " " + g6(c) + " " + g6(d) + " " + g6(e) + " " + g6(f) + ")\" href=\"" +
          png_data_uri(px, W, H) + "\"/></g>\n");
  return layer;
}

void draw_contours(SvgDocument& svg, const TerrainGrid& grid, const AxisScale& xs, const AxisScale& ys,
                   const PlotArea& area, TerrainLayer& layer) {
  if (!layer.drawn) return;
  const auto [lo, hi] = area_box(xs, ys, area);
  const CellWindow w = cells_within(grid, lo, hi, 2);
  const double interval = contour_interval(layer.lo_m, layer.hi_m, 10);
  layer.interval_m = interval;
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> labels;
  const int decimals = interval >= 1.0 && std::floor(interval) == interval ? 0 : 1;
  std::string label_markup;
  svg.raw("<g id=\"contours\" clip-path=\"url(#terrain-clip)\" fill=\"none\" stroke=\"" + kContourColor +
          "\" stroke-opacity=\"0.75\" stroke-width=\"0.8\" stroke-linejoin=\"round\">\n");
  for (double level = std::ceil(layer.lo_m / interval) * interval; level <= layer.hi_m; level += interval) {
    std::string d;
    for (const std::vector<Vec2>& line : contour_lines(grid, level, w)) {
      // Pixels, points closer than half a pixel to the last one dropped.
      std::vector<Point2> pts;
      for (const Vec2& q : line) {
        const Point2 s{xs(q.x), ys(q.y)};
        if (pts.empty() || std::hypot(s.first - pts.back().first, s.second - pts.back().second) >= 0.5 ||
            &q == &line.back())
          pts.push_back(s);
      }
      if (pts.size() < 2) continue;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        d.push_back(i ? 'L' : 'M');
        d.append(SvgDocument::num(pts[i].first)).push_back(' ');
        d.append(SvgDocument::num(pts[i].second));
      }
      // A label at the middle of a line long enough, where it clears the
      // frame and the labels placed before it.
      double length = 0.0;
      for (std::size_t i = 1; i < pts.size(); ++i)
        length += std::hypot(pts[i].first - pts[i - 1].first, pts[i].second - pts[i - 1].second);
      if (length < 150.0) continue;
      double walked = 0.0;
      std::size_t m = 1;
      for (; m < pts.size(); ++m) {
        const double s = std::hypot(pts[m].first - pts[m - 1].first, pts[m].second - pts[m - 1].second);
        if (walked + s >= length / 2) break;
        walked += s;
      }
      m = std::min(m, pts.size() - 1);
      const std::size_t a = m > 3 ? m - 3 : 0, b = std::min(pts.size() - 1, m + 3);
      double angle = std::atan2(pts[b].second - pts[a].second, pts[b].first - pts[a].first) * 180.0 / M_PI;
      if (angle > 90.0) angle -= 180.0;
      if (angle < -90.0) angle += 180.0;
      const double x = pts[m].first, y = pts[m].second;
      const std::string text = fixed_number(level, decimals);
      const double tw = text_width(text, 10) + 4, th = 12;
      const double ca = std::abs(std::cos(angle * M_PI / 180.0)), sa = std::abs(std::sin(angle * M_PI / 180.0));
      const double hw = (tw * ca + th * sa) / 2, hh = (tw * sa + th * ca) / 2;
      const Box box{x - hw, y - hh, x + hw, y + hh};
      if (box.x0 < area.left + 4 || box.x1 > area.right - 4 || box.y0 < area.top + 4 || box.y1 > area.bottom - 4) continue;
      bool clear = true;
      for (const Box& o : labels)
        if (box.x0 < o.x1 + 6 && o.x0 < box.x1 + 6 && box.y0 < o.y1 + 6 && o.y0 < box.y1 + 6) clear = false;
      if (!clear) continue;
      labels.push_back(box);
      // The baseline 3.5 px below the line, across it.
      const double bx = x - std::sin(angle * M_PI / 180.0) * 3.5, by = y + std::cos(angle * M_PI / 180.0) * 3.5;
      label_markup += "<text x=\"" + SvgDocument::num(bx) + "\" y=\"" + SvgDocument::num(by) +
                      "\" transform=\"rotate(" + SvgDocument::num(angle) + " " + SvgDocument::num(bx) + " " +
                      SvgDocument::num(by) + ")\" text-anchor=\"middle\" font-size=\"10\" fill=\"" +
                      kContourColor + "\" stroke=\"#ffffff\" stroke-width=\"3\" stroke-opacity=\"0.9\" "
                      "paint-order=\"stroke\">" + text + "</text>\n";
    }
    if (!d.empty()) svg.raw("<path d=\"" + d + "\"/>\n");
  }
  svg.raw("</g>\n");
  layer.labels = label_markup;
}

void draw_contour_labels(SvgDocument& svg, const TerrainLayer& layer) {
  if (!layer.labels.empty()) svg.raw("<g id=\"contour-labels\">\n" + layer.labels + "</g>\n");
}

}  // namespace sarbench
