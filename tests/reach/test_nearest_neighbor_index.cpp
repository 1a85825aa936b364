#include <catch2/catch.hpp>

#include <limits>
#include <vector>

#include "core/planners/nearest_neighbor_index.hpp"
#include "core/random/rng.hpp"

using namespace sarbench;

namespace {

std::size_t brute_force(const std::vector<Vec3>& pts, Vec3 q) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double d = dot(pts[i] - q, pts[i] - q);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

void check_against_brute_force(const std::vector<Vec3>& pts, Rng& rng, double lo, double hi) {
  NearestNeighborIndex index;
  std::vector<Vec3> inserted;
  for (const Vec3& p : pts) {
    REQUIRE(index.insert(p) == inserted.size());
    inserted.push_back(p);
    for (int k = 0; k < 3; ++k) {
      const Vec3 q{rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi)};
      REQUIRE(index.nearest(q) == brute_force(inserted, q));
    }
  }
}

}  // namespace

TEST_CASE("nearest neighbour index matches brute force on uniform points", "[reach][nn]") {
  Rng rng(1);
  std::vector<Vec3> pts;
  for (int i = 0; i < 3000; ++i) pts.push_back({rng.uniform(0, 100), rng.uniform(0, 100), rng.uniform(0, 100)});
  check_against_brute_force(pts, rng, -20, 120);
}

TEST_CASE("nearest neighbour index matches brute force on a random walk", "[reach][nn]") {
  // Points in spatial order, the case that unbalances incremental kd-trees.
  Rng rng(2);
  std::vector<Vec3> pts;
  Vec3 p{0, 0, 0};
  for (int i = 0; i < 3000; ++i) {
    p = p + Vec3{rng.uniform(-1, 3), rng.uniform(-2, 2), rng.uniform(-2, 2)};
    pts.push_back(p);
  }
  check_against_brute_force(pts, rng, -50, 3000);
}

TEST_CASE("nearest neighbour index breaks ties by the smallest id", "[reach][nn]") {
  NearestNeighborIndex index;
  // An integer lattice inserted twice over: every query at a lattice point
  // has two exact matches, and queries at cell centres have eight.
  for (int rep = 0; rep < 2; ++rep)
    for (int x = 0; x < 6; ++x)
      for (int y = 0; y < 6; ++y)
        for (int z = 0; z < 6; ++z) index.insert({double(x), double(y), double(z)});
  for (int x = 0; x < 6; ++x)
    for (int y = 0; y < 6; ++y)
      for (int z = 0; z < 6; ++z) {
        const std::size_t expected = static_cast<std::size_t>(x * 36 + y * 6 + z);
        REQUIRE(index.nearest({double(x), double(y), double(z)}) == expected);
      }
  // Centre of the first cell: nearest of its 8 corners by id is (0,0,0).
  CHECK(index.nearest({0.5, 0.5, 0.5}) == 0);
}
