#pragma once
// The thesis UAV's 46 directions of travel (chapter 6.3.1, Appendix C Uav):
// the outward face normals of a UV-sphere mesh with 10 longitude divisions
// and 4 latitude bands (40 faces: 10 + 10 triangles at the poles, 20 quads),
// followed by +x, -x, +y, -y, +z, -z. No face normal is axis-aligned, so all
// six axis vectors are kept. Unit length.
#include <array>

#include "core/geometry/vec.hpp"

namespace sarbench {

inline constexpr int kMoveVectorCount = 46;

// Computed once; the order is fixed (faces by band from the north pole, then
// by longitude from +x counter-clockwise, then the axes).
const std::array<Vec3, kMoveVectorCount>& thesis_move_vectors();

}  // namespace sarbench
