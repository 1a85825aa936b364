#include "experiments/kinds/coverage_work.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sarbench {

namespace {

std::string count(double n) {
  std::ostringstream s;
  if (n >= 1e7) {
    s.precision(2);
    s << std::scientific << n;
  } else {
    s << static_cast<long long>(std::llround(n));
  }
  return s.str();
}

std::string metres(double m) {
  std::ostringstream s;
  s.precision(m < 10 ? 3 : 6);
  s << m;
  return s.str();
}

}  // namespace

WorkLimits read_work_limits(const JsonReader& e) {
  WorkLimits l;
  if (auto o = e.find("limits")) {
    o->expect_object();
    o->allow_keys({"max_path_km", "max_tracks", "max_lattice_points", "max_prior_cells"});
    if (auto v = o->find("max_path_km")) l.max_path_km = v->as_positive();
    if (auto v = o->find("max_tracks")) l.max_tracks = v->as_positive();
    if (auto v = o->find("max_lattice_points")) l.max_lattice_points = v->as_positive();
    if (auto v = o->find("max_prior_cells")) l.max_prior_cells = v->as_positive();
  }
  return l;
}

void check_sweep_work(const JsonReader& at, const std::string& what, const std::string& slip, double sw,
                      const CoverageRegion& region, bool prior_aware, const WorkLimits& limits) {
  const Box2 b = region.area.region.bounds();
  const double across = std::max(b.width(), b.height());
  const double tracks = std::ceil(across / sw);
  const double area = region.area.searchable_area_m2;
  const double path_km = area / sw / 1000.0;
  if (path_km > limits.max_path_km) {
    std::ostringstream s;
    s << what << " over region \"" << region.name << "\" (" << count(area) << " m^2) needs about " << count(path_km)
      << " km of path (" << count(tracks) << " tracks); the limit is " << count(limits.max_path_km)
      << " km per trial: raise it with limits.max_path_km (or is " << slip << ")";
    at.fail(s.str());
  }
  if (tracks > limits.max_tracks) {
    std::ostringstream s;
    s << what << " over region \"" << region.name << "\" (" << metres(across) << " m across, " << count(area)
      << " m^2) needs about " << count(tracks) << " tracks (" << count(2 * tracks) << " waypoints, "
      << metres(area / sw / 1000.0) << " km of path); the limit is " << count(limits.max_tracks)
      << " tracks per trial: raise it with limits.max_tracks (or is " << slip << ")";
    at.fail(s.str());
  }
  if (!prior_aware) return;
  const double points = area / (sw * sw);
  if (points > limits.max_lattice_points) {
    std::ostringstream s;
    s << what << " over region \"" << region.name << "\" (" << count(area) << " m^2): a prior-aware pattern plans on "
      << "a lattice of about " << count(points) << " points; the limit is " << count(limits.max_lattice_points)
      << ": raise it with limits.max_lattice_points (plan time grows with it, see docs/search.md)";
    at.fail(s.str());
  }
}

void check_prior_cells(const JsonReader& at, double grid_m, const CoverageRegion& region, const WorkLimits& limits) {
  const Box2 b = region.area.region.bounds();
  const double cells = std::max(1.0, std::ceil(b.width() / grid_m)) * std::max(1.0, std::ceil(b.height() / grid_m));
  if (cells <= limits.max_prior_cells) return;
  std::ostringstream s;
  s << "grid_m " << grid_m << " over region \"" << region.name << "\" (" << metres(b.width()) << " x "
    << metres(b.height()) << " m) makes a grid of " << count(cells) << " cells (" << count(cells * 8 / 1e6)
    << " MB); the limit is " << count(limits.max_prior_cells)
    << " cells: raise it with limits.max_prior_cells (or is grid_m in another unit?)";
  at.fail(s.str());
}

}  // namespace sarbench
