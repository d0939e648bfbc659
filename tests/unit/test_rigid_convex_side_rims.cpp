// Rods on the convex side of a cone wall where it ends (walls/rigid_convex_side_touches.h): past a
// rim there is no wall, so a rod's contacts there are those of the part of its axis over the face.
//  * A rod lying along the top of a horizontal pillar, 1% of its radius deep, with one end past the
//    pillar's end rim or with both past its two rims (a pillar shorter than the rod, under its centre
//    or under neither its centre nor its ends), is held as on
//    the tangent plane: two contacts 1% deep, their Hertz load (sum of delta^(3/2) n) that of the
//    rod on the plane, at the ends of the part over the face (at the rims' crossings), with the
//    plane's moment about the rod's centre for those two points. (Before, an end past the rim
//    dropped out with its share still taken off the tent: one contact, or none at all.)
//  * A rod lying obliquely across the pillar (10 degrees off its axis) slid along it from lying
//    wholly on the face to half past the end rim in 600 steps: no step changes the Hertz load by
//    more than a continuous load can, as an end and then the deepest point cross the rim. The bound
//    (check_continuous_across_the_rim) is 0.22% (cylinder) and 0.12% (spherocylinder) of the load
//    on the face; measured 0.053% and 0.031%. It fails the old code's jumps (48% as an end crossed
//    the rim, 1.3-3.1% as the deepest point did) and a tent over the body's chord in place of the
//    face's (1.1% and 0.45%, where the former bound of 2% let both through).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/walls/rigid_cone_touches.h"

namespace {

using namespace bagnold::dem;
constexpr double pi = std::numbers::pi;

struct Load {
  Vec3 force, moment;  // sum of delta^(3/2) n and its moment about the centre
  int contacts = 0;
};

template <class Shape>
Load hertz_load(const ConeWall& w, const Shape& shape, const Vec3& centre, const Quaternion& q) {
  Load l;
  rigid_touches(w, shape.posed(centre, q), shape.bounding_radius(), [&](int, const shapes::ShapeContact& c) {
    if (!c.touching) return;
    const Vec3 f = std::pow(c.overlap, 1.5) * c.normal;
    l.force += f;
    l.moment += cross(c.point - centre, f);
    ++l.contacts;
  });
  return l;
}

// The rod's axis (body z) turned onto the horizontal direction at angle phi from x.
Quaternion lying_at(double phi) {
  return quaternion_from_axis_angle({-std::sin(phi), std::cos(phi), 0}, 0.5 * pi);
}

template <class Shape>
void check_held_past_the_rims(const Shape& rod) {
  const double R = 4.0 * rod.bounding_radius(), h = rod.half_length, delta = 0.01 * rod.radius;
  const double z = R + rod.radius - delta;  // the top generator of the pillar is y = 0, z = R
  const Quaternion along = lying_at(0.0);
  const Vec3 down{0, 0, 1};
  const double one = std::pow(delta, 1.5);
  // One end past the end rim at a = L (the centre 0.6 h short of it), and both past the rims of a
  // pillar of length h centred under the rod.
  const ConeWall long_pillar = cylinder_wall({-4 * h, 0, 0}, {1, 0, 0}, R, 4.6 * h, ConeWall::Side::outside);
  const ConeWall short_pillar = cylinder_wall({-0.5 * h, 0, 0}, {1, 0, 0}, R, h, ConeWall::Side::outside);
  // A pillar of length 0.5 h under neither the rod's centre nor its ends (from 0.2 h to 0.7 h).
  const ConeWall off_centre = cylinder_wall({0.2 * h, 0, 0}, {1, 0, 0}, R, 0.5 * h, ConeWall::Side::outside);
  const struct {
    const ConeWall& wall;
    double lo, hi;  // the part of the axis over the face
  } cases[3] = {{long_pillar, -h, 0.6 * h}, {short_pillar, -0.5 * h, 0.5 * h}, {off_centre, 0.2 * h, 0.7 * h}};
  for (const auto& c : cases) {
    const Vec3 centre{0, 0, z};
    const Load l = hertz_load(c.wall, rod, centre, along);
    EXPECT_EQ(l.contacts, 2) << Shape::name;
    EXPECT_NEAR(l.force.z, 2.0 * one, 1e-9 * one) << Shape::name;
    EXPECT_LT(norm(l.force - dot(l.force, down) * down), 1e-9 * one) << Shape::name;
    // The plane's moment for contacts at the ends of [lo, hi] on the axis: about y, -x F.
    EXPECT_NEAR(l.moment.y, -(c.lo + c.hi) * one, 1e-6 * h * one) << Shape::name;
  }
}

TEST(RigidConvexSideRims, RodAlongAPillarPastItsRimsIsHeldAsOnThePlane) {
  check_held_past_the_rims(CylinderBody::from_equivalent_diameter(1e-3, 4.0));
  check_held_past_the_rims(SpherocylinderBody::from_equivalent_diameter(1e-3, 4.0));
}

// The bound on a continuous load's change per step. The pillar is the same under a translation
// along its axis, so sliding the rod along it changes no contact but those at the rim's crossing of
// the rod's axis, s_c, which moves along the axis by ds = 1.7 h / 600 per step. The depth of the
// rod's slice at s, D(s) = D(0) - (s sin phi)^2 / (2 rho), rho >= z the axis point's distance from
// the pillar's axis, has the slope |D'| <= h sin^2 phi / z: the crossing end's depth changes by at
// most |D'| ds per step, the tent's (D(s*) less the chord, one end of which moves) by at most
// 2 |D'| ds, and the crossing end's normal turns by ds sin phi / z. Every depth is at most that
// under the centre, delta_max = 0.1 r, so sum delta^(3/2) n changes by at most
//   B = (3/2) delta_max^(1/2) 3 |D'| ds + delta_max^(3/2) ds sin phi / z
// per step (the bound takes every contact at the deepest depth and the steepest slope: the measured
// change stays a factor 4 below it). A contact lost or gained, or one of wrong depth, jumps by more.
template <class Shape>
double continuous_change_bound(const Shape& rod, double z, double phi, double steps) {
  const double h = rod.half_length, ds = 1.7 * h / steps, delta_max = 0.1 * rod.radius;
  const double slope = h * std::sin(phi) * std::sin(phi) / z;
  return 1.5 * std::sqrt(delta_max) * 3.0 * slope * ds + std::pow(delta_max, 1.5) * ds * std::sin(phi) / z;
}

template <class Shape>
void check_continuous_across_the_rim(const Shape& rod) {
  const double R = 4.0 * rod.bounding_radius(), h = rod.half_length, phi = 10.0 * pi / 180.0;
  const double z = R + rod.radius - 0.1 * rod.radius;
  const ConeWall pillar = cylinder_wall({-4 * h, 0, 0}, {1, 0, 0}, R, 4 * h, ConeWall::Side::outside);
  const Quaternion q = lying_at(phi);
  // The centre at x = -c: from wholly over the face (c > h cos phi) to half past the rim.
  const auto at = [&](int k) {
    const double c = 1.2 * h * std::cos(phi) - 1.7 * h * std::cos(phi) * k / 600.0;
    return hertz_load(pillar, rod, {-c, 0, z}, q);
  };
  const Load on_face = at(0);
  ASSERT_EQ(on_face.contacts, 3) << Shape::name << ": two ends and the tent";
  double worst = 0.0;
  Load last = on_face;
  for (int k = 1; k <= 600; ++k) {
    const Load l = at(k);
    ASSERT_GT(l.contacts, 0) << Shape::name << " step " << k;
    worst = std::max(worst, norm(l.force - last.force) / norm(on_face.force));
    last = l;
  }
  const double bound = continuous_change_bound(rod, z, phi, 600.0) / norm(on_face.force);
  std::printf("%s: largest change of the load in a step %.2e of the load on the face (bound %.2e)\n", Shape::name,
              worst, bound);
  EXPECT_LT(worst, bound) << Shape::name;
}

TEST(RigidConvexSideRims, RodSlidingAcrossTheRimKeepsItsLoadContinuous) {
  check_continuous_across_the_rim(CylinderBody::from_equivalent_diameter(1e-3, 4.0));
  check_continuous_across_the_rim(SpherocylinderBody::from_equivalent_diameter(1e-3, 4.0));
}

}  // namespace
