// A rigid body that reaches over a rectangle's face around its edge, rather than through the face,
// touches the sheet no deeper than the edge's least separation (rigid_wall_touches.h), and so does
// it on the same rectangle as a mesh of two triangles (its free edges cap its faces): two
// consecutive poses of rods of the sized-spread slot hopper (cli.dem_sized_rod_hopper's spread
// case) at an orifice edge of the bottom, the walls as dem_hopper.cpp builds them (d = 1 mm, W 12 d,
// orifice 7 d, depth 5.5 d, the unit rod d_v = 0.9 mm of aspect ratio 3, scaled by the body's scale).
// Between the two poses the rod moves by under 0.1 um and turns by under 1e-5 rad, so its deepest
// contact may change by far less than 0.1% of its diameter; before the cap a face contact switched
// on at the depth of the rim point behind the face's plane (3.8% and 36% of the diameter; on the
// mesh until its free edges capped it too).
#include <gtest/gtest.h>

#include <algorithm>

#include "../support/rectangle_as_mesh.h"
#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/walls/rigid_wall_touches.h"

namespace {

using namespace bagnold::dem;

const RectangleWall left_bottom{{3e-3, 6e-3, 2.75e-3}, {-1.5e-3, 0, 0}, {0, 0, 5.5e-3}};
const RectangleWall right_bottom{{13e-3, 6e-3, 2.75e-3}, {1.5e-3, 0, 0}, {0, 0, 5.5e-3}};
const CylinderBody unit_rod = CylinderBody::from_equivalent_diameter(0.9e-3, 3.0);

// The deepest contact of the rod with the wall, in diameters: the rectangle, or with `as_mesh` the
// rectangle as two triangles (its edges free, as the rectangle's).
double deepest(const RectangleWall& w, double scale, const Vec3& x, const Quaternion& q, bool as_mesh = false) {
  const CylinderBody rod = unit_rod.scaled(scale);
  double d = 0.0;
  const auto deeper = [&](auto, const shapes::ShapeContact& c) { d = std::max(d, c.overlap); };
  if (as_mesh) rigid_touches(bagnold::test::rectangle_as_mesh(w, rod.bounding_radius()), rod.posed(x, q), rod.bounding_radius(), deeper);
  else rigid_touches(w, rod.posed(x, q), rod.bounding_radius(), deeper);
  return d / (2 * rod.radius);
}

// Seed 5, body tag 7, steps 55212 -> 55213: the rod's end face against the edge from the
// orifice's side (least separation horizontal, 0.06% of the diameter) while an end rim point slides
// past the edge line 0.012 mm above the plane, seen from below (the centre is below the plane).
TEST(RigidSheetEdgeCrossing, RodEndAgainstTheEdgeFromTheOrifice) {
  const double s = 0x1.232c2601448cap+0;
  for (const bool mesh : {false, true}) {
    const double before = deepest(right_bottom, s, {0x1.58b9f50e4f32dp-7, 0x1.889064f6018cep-8, 0x1.00f8ac705f96ep-8},
                                  {0x1.2bd3bbed03148p-2, 0x1.01cc16f0dd7p-1, 0x1.556054801d2f1p-2, 0x1.7b92d3fa654c1p-1}, mesh);
    const double after = deepest(right_bottom, s, {0x1.58ba173cb3bap-7, 0x1.888fdf3d1f7b8p-8, 0x1.00f847d2643e8p-8},
                                 {0x1.2bdc5b00fd80dp-2, 0x1.01cbbb046ee7ep-1, 0x1.55645514bb6fbp-2, 0x1.7b907828a9e23p-1}, mesh);
    EXPECT_LT(before, 0.01) << (mesh ? "mesh" : "rectangle");
    EXPECT_NEAR(after, before, 1e-3) << (mesh ? "mesh" : "rectangle");
  }
}

// An experimental run, body tag 60: a rod standing beside the left edge over the orifice, its side
// against the edge (0.75% of the diameter), its lower end rim reaching under the face.
TEST(RigidSheetEdgeCrossing, RodStandingBesideTheEdge) {
  const double s = 0x1.359ff987a2667p+0;
  for (const bool mesh : {false, true}) {
    const double before = deepest(left_bottom, s, {0x1.3cf26b3515636p-8, 0x1.b9cc8fbdafad8p-8, 0x1.515dd8a2e7138p-8},
                                  {0x1.3dc8af7cc4be6p-7, -0x1.7f8aa3274eb45p-10, -0x1.60a3ca8749871p-1, 0x1.732a68d9fd4adp-1}, mesh);
    const double after = deepest(left_bottom, s, {0x1.3cf769bc8dec7p-8, 0x1.b9cc3305ef699p-8, 0x1.515ea3040f45dp-8},
                                 {0x1.4183f71f5d605p-7, -0x1.ae59868f58028p-10, -0x1.60a64380794b1p-1, 0x1.7327cf34b0b83p-1}, mesh);
    EXPECT_LT(before, 0.01) << (mesh ? "mesh" : "rectangle");
    EXPECT_NEAR(after, before, 1e-3) << (mesh ? "mesh" : "rectangle");
  }
}

}  // namespace
