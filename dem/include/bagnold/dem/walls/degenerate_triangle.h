#pragma once
// Whether a triangle's corners are collinear to round-off (the STL reader refuses such triangles,
// MeshWall does not take them).
#include "bagnold/dem/vec3.h"

namespace bagnold::dem {

// |(b - a) x (c - a)| = |b - a| |c - a| sin(angle) below 1e-12 |b - a| |c - a|. An exact zero test
// fails when the compiler fuses the cross product's multiply-subtracts (FMA): cross(u, u) then comes
// out at the rounding error of one product, not 0, and a triangle with two equal corners passes.
inline bool is_degenerate(const Vec3& a, const Vec3& b, const Vec3& c) {
  return !(norm(cross(b - a, c - a)) > 1e-12 * norm(b - a) * norm(c - a));
}

}  // namespace bagnold::dem
