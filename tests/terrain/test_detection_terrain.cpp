// Detection over terrain (core/search/detection.hpp, area_detection.hpp,
// segment_sensing.hpp): the inverse-cube exposure at the true height above
// the ground against an independent quadrature, occlusion behind a ridge,
// and over random terrains the bounds occlusion must keep.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <numbers>

#include "core/coverage/pattern_registry.hpp"
#include "core/random/rng.hpp"
#include "core/search/area_detection.hpp"
#include "core/search/detection.hpp"
#include "core/terrain/terrain_grid.hpp"
#include "support/random_areas.hpp"
#include "support/random_terrain.hpp"

using namespace sarbench;

namespace {

// Flown at 1 m/s, the heights kept (above the ground at `ground_ref`).
TimedPath timed(const std::vector<Vec3>& w, double ground_ref) {
  TimedPath p;
  p.ground_ref_m = ground_ref;
  p.xy.push_back(xy(w[0]));
  p.z.push_back(w[0].z);
  p.s.push_back(0.0);
  p.t.push_back(0.0);
  for (std::size_t i = 1; i < w.size(); ++i) {
    const double len = norm(xy(w[i]) - p.xy.back());
    if (!(len > 1e-12)) continue;
    SegmentTiming g;
    g.length = len;
    g.v_in = g.peak = g.v_out = 1.0;
    g.time_s = len;
    p.seg.push_back(g);
    p.xy.push_back(xy(w[i]));
    p.z.push_back(w[i].z);
    p.s.push_back(p.s.back() + len);
    p.t.push_back(p.t.back() + len);
  }
  return p;
}

ProbabilityGrid uniform_grid(Vec2 origin, double cell, std::size_t cols, std::size_t rows) {
  ProbabilityGrid g;
  g.origin = origin;
  g.cell_m = cell;
  g.cols = cols, g.rows = rows;
  g.mass.assign(cols * rows, 1.0 / static_cast<double>(cols * rows));
  return g;
}

// Koopman's exposure of p from a straight leg a -> b at the rate
// W^2 / (8 pi) x agl(v) / nominal / r^3 (r the horizontal range), agl from
// the plane itself. With v = u + |x| tan(theta) the integrand is
// agl(v) / nominal x cos(theta) / x^2, smooth: Gauss-Legendre, 5 points on
// each of 400 panels in theta.
double quadrature_exposure(Vec3 a, Vec3 b, Vec2 p, double W, double nominal, double ref,
                           const std::function<double(Vec2)>& plane) {
  const Vec2 ab = xy(b) - xy(a);
  const double L = norm(ab);
  const Vec2 d = (1.0 / L) * ab, n{-d.y, d.x};
  const double u = dot(p - xy(a), d), x = std::fabs(dot(p - xy(a), n));
  const double th0 = std::atan(-u / x), th1 = std::atan((L - u) / x);
  static const double gx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  static const double gw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                               0.2369268850561891};
  const int panels = 400;
  double sum = 0.0;
  for (int k = 0; k < panels; ++k) {
    const double lo = th0 + (th1 - th0) * k / panels, hi = th0 + (th1 - th0) * (k + 1) / panels;
    for (int j = 0; j < 5; ++j) {
      const double th = 0.5 * (lo + hi) + 0.5 * (hi - lo) * gx[j];
      const double v = u + x * std::tan(th);
      const Vec2 q = xy(a) + v * d;
      const double z = a.z + (b.z - a.z) * v / L;
      const double agl = z + ref - plane(q);
      sum += 0.5 * (hi - lo) * gw[j] * (agl / nominal) * std::cos(th) / (x * x);
    }
  }
  return W * W / (8.0 * std::numbers::pi) * sum;
}

// Level ground at 500 m with a ridge of height H along y at x = xr
// (triangular, half-width 5 m, on a 1 m grid: the bilinear model is the
// triangle). From Z above the level ground at x = 0 the ground is hidden
// for xr < x < x* = Z xr / (Z - H).
TerrainGrid ridge(double xr, double H) {
  const std::size_t cols = 200, rows = 100;
  std::vector<double> h(rows * cols);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) {
      const double x = -50.0 + static_cast<double>(c);
      h[r * cols + c] = 500.0 + H * std::max(0.0, 1.0 - std::abs(x - xr) / 5.0);
    }
  return TerrainGrid::north_up(rows, cols, std::move(h), {-50.0, -40.0}, 1.0);
}

}  // namespace

TEST_CASE("inverse cube over tilted planes: Koopman's rate at the true height against a quadrature",
          "[terrain][detection]") {
  Rng rng(2917);
  for (int n = 0; n < 8; ++n) {
    const double ga = rng.uniform(-0.25, 0.25), gb = rng.uniform(-0.25, 0.25), gc = rng.uniform(300.0, 2500.0);
    auto plane = [=](Vec2 p) { return gc + ga * p.x + gb * p.y; };
    const TerrainGrid grid = test::north_up_grid(150.0, rng.uniform(4.0, 12.0), plane);
    const double W = rng.uniform(18.0, 30.0), nominal = rng.uniform(50.0, 90.0);
    // Three legs inside a 40 m box, at constant heights above the first point's ground.
    std::vector<Vec3> w;
    for (int i = 0; i < 4; ++i) w.push_back({rng.uniform(-20.0, 20.0), rng.uniform(-20.0, 20.0), nominal + rng.uniform(-5.0, 5.0)});
    const double ref = plane(xy(w[0]));
    const TimedPath path = timed(w, ref);
    const ProbabilityGrid prior = uniform_grid({-20.0, -20.0}, 5.0, 8, 8);
    DetectionModel m;
    m.kind = DetectionModel::Kind::inverse_cube;
    m.width_m = W;
    m.terrain = &grid;
    m.nominal_agl_m = nominal;
    // Every cell within the reach (5 W x sqrt(the smallest scale)) of every leg's rectangle.
    double kmin = 1e9;
    for (const Vec3& q : w) kmin = std::min(kmin, (q.z + ref - plane(xy(q))) / nominal);
    REQUIRE(kmin > 0.5);
    double want = 0.0;
    for (std::size_t r = 0; r < prior.rows; ++r)
      for (std::size_t c = 0; c < prior.cols; ++c) {
        const Vec2 p = prior.centre(r, c);
        double e = 0.0;
        for (std::size_t i = 0; i + 1 < w.size(); ++i) {
          REQUIRE(norm(p - xy(w[i])) + norm(xy(w[i + 1]) - xy(w[i])) < 5.0 * W * std::sqrt(kmin));
          e += quadrature_exposure(w[i], w[i + 1], p, W, nominal, ref, plane);
        }
        want += prior.at(r, c) * (1.0 - std::exp(-e));
      }
    const double got = evaluate_search(prior, path, m, 1.0).pos;
    DetectionModel nominal_model = m;
    nominal_model.terrain = nullptr;
    const double at_nominal = evaluate_search(prior, path, nominal_model, 1.0).pos;
    INFO("plane " << ga << " " << gb << " W " << W << " nominal " << nominal << " pos " << got << " quadrature " << want
                  << " at the nominal height " << at_nominal);
    CHECK(std::fabs(got - want) <= 1e-6 * want);
    CHECK(std::fabs(at_nominal - want) > 1e-4 * want);  // the height matters here
    // The targets' threshold crossing: the same exposure, so a target found
    // over the plane is found at the quadrature's share (many targets).
    std::vector<Vec2> targets;
    Rng draw(77 + n);
    for (int i = 0; i < 4000; ++i) targets.push_back({draw.uniform(-20.0, 20.0), draw.uniform(-20.0, 20.0)});
    Rng pick(5);
    const TargetFigures tf = find_targets(targets, path, m, pick);
    CHECK(static_cast<double>(tf.found) / 4000.0 == Approx(want).margin(0.03));
  }
}

TEST_CASE("occlusion behind a ridge: the detection models see what the sight lines leave", "[terrain][detection]") {
  const double xr = 30.0, H = 12.5, L = 100.0;
  const TerrainGrid grid = ridge(xr, H);
  const ProbabilityGrid prior = uniform_grid({0.0, 0.0}, 1.0, 100, 20);
  // The area evaluation judges 25 points a cell: coarser cells.
  const ProbabilityGrid coarse = uniform_grid({0.0, 0.0}, 2.5, 40, 8);
  for (double Z : {25.0, 37.5, 60.0}) {
    const TimedPath path = timed({{0.0, 0.0, Z}, {0.0, 20.0, Z}}, 500.0);
    const double x_star = Z * xr / (Z - H);
    const double want = 1.0 - (std::min(x_star, L) - xr) / L;
    for (const auto kind : {DetectionModel::Kind::footprint, DetectionModel::Kind::disc}) {
      DetectionModel m;
      m.kind = kind;
      m.width_m = 2.1 * L;
      m.radius_m = 1.5 * L;
      m.terrain = &grid;
      m.nominal_agl_m = Z;
      const double seen = evaluate_search(prior, path, m, 1.0).pos;
      const double seen_area = evaluate_search_area(coarse, {&path}, m, 1.0).pos;
      m.occlusion = true;
      const double hidden = evaluate_search(prior, path, m, 1.0).pos;
      const double hidden_area = evaluate_search_area(coarse, {&path}, m, 1.0).pos;
      INFO("Z " << Z << " x* " << x_star << " kind " << static_cast<int>(kind));
      CHECK(seen == Approx(1.0).epsilon(1e-12));
      CHECK(seen_area == Approx(1.0).epsilon(1e-9));
      CHECK(hidden == Approx(want).margin(1.0 / L));
      CHECK(hidden_area == Approx(want).margin(0.5 * 2.5 / L));
      CHECK(hidden <= seen);
      CHECK(hidden_area <= seen_area + 1e-12);
      // A target just behind the crest is never found, one beyond x* always.
      Rng rng(1);
      const TargetFigures tf = find_targets({{xr + 1.5, 10.0}, {std::min(x_star, L) + 1.5, 10.0}}, path, m, rng);
      CHECK(tf.found == 1u);
    }
    // Inverse cube: the exposure of the hidden cells drops out.
    DetectionModel m;
    m.kind = DetectionModel::Kind::inverse_cube;
    m.width_m = 30.0;
    m.terrain = &grid;
    m.nominal_agl_m = Z;
    const double seen = evaluate_search(prior, path, m, 1.0).pos;
    m.occlusion = true;
    const double hidden = evaluate_search(prior, path, m, 1.0).pos;
    ProbabilityGrid behind = prior;  // only the hidden band
    for (std::size_t r = 0; r < behind.rows; ++r)
      for (std::size_t c = 0; c < behind.cols; ++c) {
        const double x = behind.centre(r, c).x;
        if (!(x > xr + 1.0 && x < x_star - 1.0)) behind.mass[r * behind.cols + c] = 0.0;
      }
    INFO("inverse cube Z " << Z << " seen " << seen << " hidden " << hidden);
    CHECK(hidden < seen);
    CHECK(evaluate_search(behind, path, m, 1.0).pos == 0.0);
  }
}

TEST_CASE("occlusion over random terrains: pos <= poa and never above the unoccluded", "[terrain][detection][property]") {
  Rng rng(7291);
  for (int n = 0; n < 8; ++n) {
    const auto [area, r0] = test::random_area(rng, n % 2 == 0, false);
    const double a = rng.uniform(-0.2, 0.2), b = rng.uniform(-0.2, 0.2);
    std::vector<std::array<double, 4>> hills;
    for (int i = 0, k = 2 + static_cast<int>(rng.below(4)); i < k; ++i)
      hills.push_back({rng.uniform(-r0, r0), rng.uniform(-r0, r0), rng.uniform(20.0, 120.0), rng.uniform(0.1, 0.3) * r0});
    auto f = [=](Vec2 p) {
      double z = 1000.0 + a * p.x + b * p.y;
      for (const auto& q : hills) z += q[2] * std::exp(-((p.x - q[0]) * (p.x - q[0]) + (p.y - q[1]) * (p.y - q[1])) / (q[3] * q[3]));
      return z;
    };
    const TerrainGrid grid = test::north_up_grid(1.6 * r0, r0 / 15.0, f);
    const double sweep = rng.uniform(0.12, 0.25) * r0, height = rng.uniform(60.0, 150.0);
    Waypoints w = generate_pattern("parallel_line", CoverageRequest{area, sweep, height, std::nullopt, std::nullopt});
    for (Vec3& q : w) q.z = height + 150.0;  // above every hill: a constant height over the takeoff point
    const double ref = grid.height(xy(w.front()));
    const TimedPath path = timed(std::vector<Vec3>(w.begin(), w.end()), ref);
    const Box2 box = area.bounds();
    const double cell = r0 / 12.0;
    ProbabilityGrid prior;
    prior.origin = box.min;
    prior.cell_m = cell;
    prior.cols = static_cast<std::size_t>(std::ceil(box.width() / cell));
    prior.rows = static_cast<std::size_t>(std::ceil(box.height() / cell));
    prior.mass.resize(prior.cols * prior.rows);
    double total = 0.0;
    for (double& m : prior.mass) total += (m = rng.uniform(0.0, 1.0));
    std::vector<char> counted(prior.mass.size());
    double poa = 0.0;
    for (std::size_t k = 0; k < prior.mass.size(); ++k) {
      prior.mass[k] /= total;
      counted[k] = rng.uniform() < 0.8;
      if (counted[k]) poa += prior.mass[k];
    }
    std::vector<Vec2> targets;
    for (int i = 0; i < 150; ++i) targets.push_back({rng.uniform(box.min.x, box.max.x), rng.uniform(box.min.y, box.max.y)});
    for (const auto kind : {DetectionModel::Kind::footprint, DetectionModel::Kind::disc, DetectionModel::Kind::inverse_cube}) {
      DetectionModel m;
      m.kind = kind;
      m.pd = rng.uniform() < 0.5 ? 1.0 : rng.uniform(0.3, 0.95);
      m.width_m = sweep;
      m.radius_m = 0.5 * sweep;
      m.terrain = &grid;
      m.nominal_agl_m = height;
      const SearchFigures open = evaluate_search(prior, {&path}, m, poa, 0, &counted);
      Rng r1(n);
      const TargetFigures found_open = find_targets(targets, path, m, r1);
      m.occlusion = true;
      const SearchFigures hidden = evaluate_search(prior, {&path}, m, poa, 0, &counted);
      Rng r2(n);
      const TargetFigures found_hidden = find_targets(targets, path, m, r2);
      INFO("case " << n << " kind " << static_cast<int>(kind) << " pd " << m.pd << " poa " << poa << " pos " << open.pos
                   << " occluded " << hidden.pos);
      CHECK(hidden.pos <= poa + 1e-12);
      CHECK(hidden.pos <= open.pos + 1e-12);
      CHECK(hidden.pos_outside <= open.pos_outside + 1e-12);
      CHECK(found_hidden.found <= found_open.found);
      if (kind == DetectionModel::Kind::inverse_cube) continue;
      m.occlusion = false;
      const SearchFigures area_open = evaluate_search_area(prior, {&path}, m, poa, 0, &counted);
      m.occlusion = true;
      const SearchFigures area_hidden = evaluate_search_area(prior, {&path}, m, poa, 0, &counted);
      INFO("area " << area_open.pos << " occluded " << area_hidden.pos);
      CHECK(area_open.pos <= poa + 1e-9);
      CHECK(area_hidden.pos <= area_open.pos + 1e-12);
      CHECK(area_hidden.pos >= 0.0);
    }
  }
}
