// Where a rigid body touches a fixed sphere (walls/rigid_fixed_sphere_touches.h) against a
// brute-force reference on random poses: the body's surface sampled densely in its own frame
// (superquadric: its star parametrization x(d) = d / g(d) on a latitude-longitude grid; glued rod:
// every sphere), the sphere's overlap r - min |v - x| over the samples. Asserted, for a sphere of
// the body's smallest dimension at 0.3 to 1.2 of the reach from the body's surface point along a
// random direction: the contact's overlap is the sampled one within the sampling's error (1e-4 of
// the bounding radius; the samples lie on the body, so the narrow phase is never shallower by more
// than round-off), its normal points from the sphere's centre to the contact (the sphere's
// deepest point v + r n lies behind the body's by the overlap along n), and no contact is
// reported where the samples say the sphere is clear.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "../support/body_surface_samples.h"
#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/walls/rigid_fixed_sphere_touches.h"

namespace bagnold::dem {
namespace {

std::vector<Vec3> samples(const SuperquadricBody& s) { return test::superquadric_samples(s, 600); }

std::vector<Vec3> samples(const GluedSphereRodBody& s) {
  const shapes::SphereChain chain = s.posed({}, {});
  std::vector<Vec3> x;
  for (int k = 0; k < s.count; ++k) test::add_sphere_samples(x, chain.sphere_centre(k), s.radius, 300);
  return x;
}

template <class Shape>
void check_against_samples(const Shape& shape, std::uint64_t seed) {
  const std::vector<Vec3> body = samples(shape);
  const double R = shape.bounding_radius(), r = 0.5 * shape.smallest_dimension();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> u(0, 1);
  int touching = 0;
  for (int pose = 0; pose < 40; ++pose) {
    const Quaternion q = normalized(Quaternion{gauss(rng), gauss(rng), gauss(rng), gauss(rng)});
    Vec3 dir{gauss(rng), gauss(rng), gauss(rng)};
    dir = (1.0 / norm(dir)) * dir;
    // The body's surface point along dir (the sample farthest along it), the sphere beyond it.
    Vec3 tip;
    double far = -std::numeric_limits<double>::infinity();
    for (const Vec3& b : body)
      if (const double h = dot(rotate(q, b), dir); h > far) far = h, tip = rotate(q, b);
    const Vec3 v = tip + (r * (0.3 + 0.9 * u(rng))) * dir;
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec3& b : body) nearest = std::min(nearest, norm(v - rotate(q, b)));
    const double sampled = r - nearest;
    int found = 0;
    double overlap = 0.0;
    rigid_touches(shapes::Sphere{v, r}, shape.posed(Vec3{}, q), [&](int, const shapes::ShapeContact& c) {
      ++found;
      overlap = std::max(overlap, c.overlap);
      EXPECT_NEAR(norm(c.normal), 1.0, 1e-12);
      // The sphere's deepest point lies the overlap behind the body's surface point along n.
      const Vec3 sphere_point = v + r * c.normal, body_point = c.point - (0.5 * c.overlap) * c.normal;
      EXPECT_NEAR(dot(sphere_point - body_point, c.normal), c.overlap, 1e-9 * R) << "pose " << pose;
    });
    if (sampled < -1e-4 * R) {
      EXPECT_EQ(found, 0) << "pose " << pose;
      continue;
    }
    if (sampled < 1e-4 * R) continue;  // grazing: either is right
    ++touching;
    ASSERT_GE(found, 1) << "pose " << pose;
    EXPECT_GE(overlap, sampled - 1e-12 * R) << "pose " << pose;
    EXPECT_LE(overlap, sampled + 1e-4 * R) << "pose " << pose;
  }
  EXPECT_GT(touching, 10);  // not vacuous
}

TEST(RigidFixedSphereContacts, EllipsoidAgreesWithSampledSurface) {
  check_against_samples(SuperquadricBody::from_equivalent_diameter(1e-3, 2.0, 2.0), 1);
}
TEST(RigidFixedSphereContacts, BlockySuperquadricAgreesWithSampledSurface) {
  check_against_samples(SuperquadricBody::from_equivalent_diameter(1e-3, 1.5, 4.0), 2);
}
TEST(RigidFixedSphereContacts, GluedSphereRodAgreesWithSampledSurface) {
  check_against_samples(GluedSphereRodBody::from_equivalent_diameter(1e-3, 3.0, 4), 3);
}

}  // namespace
}  // namespace bagnold::dem
