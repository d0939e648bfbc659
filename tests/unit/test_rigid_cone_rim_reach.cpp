// A rod hanging through the orifice of a conical silo's bottom (issue 7: cli.dem_rigid_hopper's
// cone_silo, seed 7): the cone's lower rim cuts into it 13 degrees of rim away from the meridian
// under its centre. The rim's contact is that of the rim's tangent line at the rim point under the
// body's nearest point (walls/rigid_cone_touches.h); the tangent line under the centre lies outside
// the circle and misses the rod, and the search for that point stopped there: the rim's contact
// went undetected while it grew to 15% of the rod's diameter, then switched on at full depth in one
// step (a wall force 2e4 times the rod's weight on a rod at rest).
//  * At the pose of the step before the kick the cone holds the rod at least as deep as the rim
//    point deepest inside it (a rigid bound: every rim point inside the rod must leave it), 12% of
//    its diameter.
//  * Slid out from clear of the rim through that pose in steps of 0.5 um, the rod's deepest contact with
//    the cone never changes by more than the step (the overlap is 1-Lipschitz in a translation).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/walls/rigid_cone_touches.h"

namespace {

using namespace bagnold::dem;
constexpr double pi = std::numbers::pi;

// The conical silo's bottom as the hopper scene builds it (dem_hopper.cpp, d = 1 mm, width 10 d,
// orifice 7 d, half-angle 30 degrees, 0.5 d overhang): the orifice's rim of radius 3.5 mm at y = 6 mm.
const Vec3 axis_base{7e-3, 6e-3, 7e-3};
const ConeWall cone{axis_base, {0, 1, 0}, 0.0, 3.5e-3, 2e-3 * std::sqrt(3.0), 5.5e-3, ConeWall::Side::inside};
const CylinderBody rod = CylinderBody::from_equivalent_diameter(1e-3, 3.0);

// The pose of the step before the kick (the run's trace, to 4 digits).
const Vec3 centre{0.00884, 0.00596, 0.00454};
Quaternion orientation() {
  const Quaternion q{0.6936, 0.3155, 0.2107, 0.6123};
  const double s = 1.0 / std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {s * q.w, s * q.x, s * q.y, s * q.z};
}

double deepest_contact(const Vec3& c) {
  double deepest = 0.0;
  rigid_touches(cone, rod.posed(c, orientation()), rod.bounding_radius(), [&](int, const shapes::ShapeContact& k) {
    if (k.touching) deepest = std::max(deepest, k.overlap);
  });
  return deepest;
}

TEST(RigidConeRimReach, TheRimCuttingIntoARodAwayFromItsCentresMeridianHoldsIt) {
  const shapes::Cylinder body = rod.posed(centre, orientation());
  double rim_depth = 0.0;  // of the rim point deepest inside the rod
  for (int k = 0; k < 36000; ++k) {
    const double phi = 2 * pi * k / 36000;
    const Vec3 r = axis_base + Vec3{cone.r0 * std::cos(phi), 0, cone.r0 * std::sin(phi)} - centre;
    const double z = dot(r, body.axis);
    rim_depth = std::max(rim_depth, std::min(body.radius - norm(r - z * body.axis), body.half_length - std::abs(z)));
  }
  ASSERT_GT(rim_depth, 0.2 * body.radius);
  EXPECT_GE(deepest_contact(centre), rim_depth);
}

TEST(RigidConeRimReach, ARodSlidOntoTheRimIsHeldContinuously) {
  // Through the pose, from 0.2 mm nearer the axis, where the rod is clear of the rim, to 0.1 mm past it.
  const Vec3 inwards = (-1.0 / std::hypot(centre.x - axis_base.x, centre.z - axis_base.z)) *
                       Vec3{centre.x - axis_base.x, 0, centre.z - axis_base.z};
  const int steps = 400;
  const double step = 0.2e-3 / steps;
  double previous = deepest_contact(centre + (steps * step) * inwards);
  EXPECT_EQ(previous, 0.0);
  for (int k = steps - 1; k >= -steps / 2; --k) {
    const double now = deepest_contact(centre + (k * step) * inwards);
    EXPECT_LE(std::abs(now - previous), step) << "at " << k * step << " m from the pose";
    previous = now;
  }
}

}  // namespace
