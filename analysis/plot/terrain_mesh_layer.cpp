#include "analysis/plot/terrain_mesh_layer.hpp"

#include "core/terrain/contour_lines.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sarbench {

namespace {

// Liang-Barsky: clips a -> b to the box; false when nothing is left.
bool clip(Vec2& a, Vec2& b, Vec2 lo, Vec2 hi) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - lo.x, hi.x - a.x, a.y - lo.y, hi.y - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const Vec2 a0 = a;
  a = a0 + t0 * d;
  b = a0 + t1 * d;
  return true;
}

}  // namespace

double contour_interval(const TerrainMesh& mesh) {
  return contour_interval(mesh.min_height(), mesh.max_height(), 10);
}

void draw_terrain_contours(SvgDocument& svg, const TerrainMesh& mesh, double interval, const AxisScale& xs,
                           const AxisScale& ys, Vec3 lo, Vec3 hi, const std::string& colour) {
  std::ostringstream minor, major;
  minor.precision(6);
  major.precision(6);
  const auto& v = mesh.vertices();
  for (const auto& t : mesh.triangles()) {
    const Vec3 p[3] = {v[t[0]], v[t[1]], v[t[2]]};
    const double zmin = std::min({p[0].z, p[1].z, p[2].z}), zmax = std::max({p[0].z, p[1].z, p[2].z});
    for (double level = std::ceil(zmin / interval) * interval; level < zmax; level += interval) {
      // The two edges the level crosses (a vertex exactly on it counts once).
      Vec2 ends[2];
      int n = 0;
      for (int i = 0; i < 3 && n < 2; ++i) {
        const Vec3 a = p[i], b = p[(i + 1) % 3];
        if ((a.z < level) == (b.z < level)) continue;
        const double f = (level - a.z) / (b.z - a.z);
        ends[n++] = {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
      }
      if (n < 2 || !clip(ends[0], ends[1], {lo.x, lo.y}, {hi.x, hi.y})) continue;
      const bool bold = std::fmod(std::abs(std::round(level / interval)), 5.0) == 0.0;
      (bold ? major : minor) << 'M' << xs(ends[0].x) << ' ' << ys(ends[0].y) << 'L' << xs(ends[1].x) << ' '
                             << ys(ends[1].y);
    }
  }
  svg.raw("<path d=\"" + minor.str() + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"0.7\"/>\n");
  svg.raw("<path d=\"" + major.str() + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.6\"/>\n");
}

void draw_terrain_silhouette(SvgDocument& svg, const TerrainMesh& mesh, bool along_y, const AxisScale& hs,
                             const AxisScale& zs, Vec3 lo, Vec3 hi, const std::string& colour) {
  const double h0 = along_y ? lo.y : lo.x, h1 = along_y ? hi.y : hi.x;
  const double d0 = along_y ? lo.x : lo.y, d1 = along_y ? hi.x : hi.y;
  const Vec3 a = mesh.vertex(0, 0), b = mesh.vertex(0, 1);
  const double step = std::max(0.5 * std::hypot(b.x - a.x, b.y - a.y), 1e-3);
  const int across = std::clamp(static_cast<int>(std::ceil((h1 - h0) / step)), 2, 2000);
  const int deep = std::clamp(static_cast<int>(std::ceil((d1 - d0) / step)), 2, 2000);
  std::vector<Point2> outline{{hs(h0), zs(lo.z)}};
  for (int i = 0; i <= across; ++i) {
    const double h = h0 + (h1 - h0) * i / across;
    double top = lo.z;
    for (int k = 0; k <= deep; ++k) {
      const double d = d0 + (d1 - d0) * k / deep;
      const double z = along_y ? mesh.height({d, h}) : mesh.height({h, d});
      if (std::isfinite(z)) top = std::max(top, z);
    }
    outline.push_back({hs(h), zs(top)});
  }
  outline.push_back({hs(h1), zs(lo.z)});
  svg.polygon(outline, "fill=\"" + colour + "\" stroke=\"none\"");
}

}  // namespace sarbench
