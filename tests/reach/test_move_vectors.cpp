#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/planners/move_vectors.hpp"

using namespace sarbench;

TEST_CASE("thesis move vectors: 46 distinct unit vectors including the six axes", "[reach][move_vectors]") {
  const auto& v = thesis_move_vectors();
  REQUIRE(v.size() == 46);
  for (const Vec3& a : v) CHECK(norm(a) == Approx(1.0).margin(1e-12));
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = i + 1; j < v.size(); ++j) CHECK(distance(v[i], v[j]) > 0.1);

  const Vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int k = 0; k < 6; ++k) CHECK(v[40 + k] == axes[k]);
}

TEST_CASE("thesis move vectors: face normals of a 10 x 4 sphere mesh", "[reach][move_vectors]") {
  const auto& v = thesis_move_vectors();
  Vec3 sum{};
  for (int i = 0; i < 40; ++i) sum = sum + v[i];
  CHECK(norm(sum) < 1e-9);  // the mesh is symmetric
  // Bands from the north pole: two above the equator, two below, 10 each.
  for (int i = 0; i < 10; ++i) {
    CHECK(v[i].z > v[10 + i].z);
    CHECK(v[10 + i].z > 0.0);
    CHECK(v[20 + i].z == Approx(-v[10 + i].z));
    CHECK(v[30 + i].z == Approx(-v[i].z));
    // Each normal points at the middle longitude of its face.
    const double lon = std::atan2(v[i].y, v[i].x);
    const double expected = std::remainder(2 * std::numbers::pi * (i + 0.5) / 10, 2 * std::numbers::pi);
    CHECK(lon == Approx(expected).margin(1e-12));
  }
}
