#pragma once
// A rectangle wall as a mesh of two triangles (its four edges free, its diagonal a flat crease):
// the wall tests' check that a mesh touches a body as the rectangle does.
#include "bagnold/dem/walls/mesh_wall.h"
#include "bagnold/dem/walls/rectangle_wall.h"
#include "bagnold/dem/walls/triangle_mesh.h"

namespace bagnold::test {

inline dem::MeshWall rectangle_as_mesh(const dem::RectangleWall& w, double reach) {
  const dem::Vec3 &c = w.centre, &a = w.half_edge_a, &b = w.half_edge_b;
  const dem::Vec3 k[4] = {c - a - b, c + a - b, c + a + b, c - a + b};
  return dem::MeshWall(dem::weld({{k[0], k[1], k[2]}, {k[0], k[2], k[3]}}), reach);
}

}  // namespace bagnold::test
