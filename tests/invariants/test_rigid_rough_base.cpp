// Rigid bodies on a bed of fixed spheres (walls/rigid_fixed_sphere_contacts.h), the rough base of
// the chute, against closed forms: a rod (a cylinder, a spherocylinder, a rod of glued spheres)
// laid in the groove between two rows of a square lattice of fixed spheres, across the lattice's
// periodic boundary, settles from a small tilt and then stays put: the base carries the weight,
// N = m g, with no drift and no rocking; and the contacts of the last evaluation carry the same
// total force.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "../support/glass.h"
#include "bagnold/dem/contact/presets.h"
#include "bagnold/dem/gravity.h"
#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/rigid/rigid_body_simulation.h"
#include "bagnold/dem/time_step.h"
#include "bagnold/dem/walls/rigid_fixed_sphere_contacts.h"

namespace {

using namespace bagnold::dem;
using namespace bagnold::dem::contact;

constexpr double pi = std::numbers::pi;
constexpr double d = 1e-3, rho = 2500.0, g = 9.81;
constexpr int cells = 12;       // lattice spheres along x and z: the period is 12 d
constexpr double L = cells * d;
constexpr double base_y = 2 * d;  // centre height of the lattice spheres
constexpr Vec3 ex{1, 0, 0}, ey{0, 1, 0};

struct Bed {
  std::vector<Vec3> centres;
  std::vector<double> radii;
};

Bed square_lattice() {
  Bed b;
  for (int i = 0; i < cells; ++i)
    for (int k = 0; k < cells; ++k) b.centres.push_back({(i + 0.5) * d, base_y, (k + 0.5) * d}), b.radii.push_back(0.5 * d);
  return b;
}

struct Rest {
  double normal_load_over_weight, contacts_load_over_weight, drift, speed, tilt_end;
  std::size_t contacts;
};

// The rod along x, centred over the periodic boundary x = 0 in the groove z = 6 d between the rows
// at 5.5 d and 6.5 d, tilted by 1e-3 rad about z, just clear of the spheres; 150 periods of the
// normal oscillation to settle, 150 more watched.
template <class Shape>
Rest settle_in_groove(const Shape& shape) {
  const Material mat = bagnold::test::glass(0.3, 0.5, rho);
  const auto law = std::get<Frictional<HertzNormal>>(make_contact_law(NormalModel::hertz, mat, 0));
  const double m = rho * shape.volume();
  // Four Hertz contacts of R* ~ the rod radius share the weight.
  const double e_star = effective_modulus(mat), load = m * g / 4;
  const double delta = std::pow(3.0 * load / (4.0 * e_star * std::sqrt(shape.radius)), 2.0 / 3.0);
  const double period = 2 * pi * std::sqrt(m / (4 * 2.0 * e_star * std::sqrt(shape.radius * delta))), dt = period / 50;
  const double rise = std::sqrt(std::pow(0.5 * d + shape.radius, 2) - std::pow(0.5 * d, 2));
  const double tilt = 1e-3;
  RigidBodyStore s;
  s.inertia = shape.principal_inertia(rho);
  s.add_body({0.0, base_y + rise + tilt * shape.bounding_radius(), 6 * d},
             quaternion_from_axis_angle({0, 0, 1}, tilt) * quaternion_from_axis_angle(ey, 0.5 * pi), m,
             shape.bounding_radius());
  RigidBodySimulation<Shape, decltype(law)> sim(std::move(s), shape, LeesEdwardsBox({L, L, L}, 0.0), law, dt,
                                                0.1 * shape.smallest_dimension(), 1);
  Bed bed = square_lattice();
  auto base = std::make_shared<RigidFixedSphereContacts<Shape, decltype(law)>>(bed.centres, bed.radii, Vec3{L, L, L},
                                                                               shape, law);
  sim.add_external_force([base, dt](RigidBodyStore& b, double) {
    base->apply(b, dt);
    Gravity{{0, -g, 0}}.apply(b.bodies);
  });
  Vec3 settled;
  for (int k = 1; k <= 300 * 50; ++k) {
    sim.step();
    if (k == 150 * 50) settled = sim.state().bodies.position[0];
  }
  const RigidBodyStore& st = sim.state();
  Vec3 total{};
  std::size_t n = 0;
  base->for_each_contact([&](const auto& c) { total += c.force, ++n; });
  const Vec3 a = body_axis(st.orientation[0]);
  const Vec3 drift = st.bodies.position[0] - settled;
  return {base->loads().force[0].y / (-m * g), total.y / (m * g), std::hypot(drift.x, drift.z) / d,
          norm(st.bodies.velocity[0]), std::abs(a.y), n};
}

// `tilt_limit`: the largest tilt left, of the start's 1e-3.
void expect_at_rest(const Rest& r, double tilt_limit = 1e-6) {
  EXPECT_NEAR(r.normal_load_over_weight, 1.0, 1e-9);
  EXPECT_NEAR(r.contacts_load_over_weight, 1.0, 1e-9);
  EXPECT_LT(r.drift, 1e-9);
  EXPECT_LT(r.speed, 1e-9);
  EXPECT_LT(r.tilt_end, tilt_limit);  // no rocking
  EXPECT_GE(r.contacts, 4u);     // two spheres of each row
}

TEST(RigidBodyOnFixedSpheres, CylinderRestsInAGrooveAcrossThePeriodicBoundary) {
  expect_at_rest(settle_in_groove(CylinderBody::from_equivalent_diameter(d, 3.0)));
}

TEST(RigidBodyOnFixedSpheres, SpherocylinderRestsInAGroove) {
  expect_at_rest(settle_in_groove(SpherocylinderBody::from_equivalent_diameter(d, 3.0)));
}

// Its spheres sit on the bed's spheres at points that move along the rod as it tilts, and friction
// holds it at rest with part of its tilt (2.3e-4 of 1e-3): at rest all the same, not rocking.
TEST(RigidBodyOnFixedSpheres, GluedSphereRodRestsInAGroove) {
  expect_at_rest(settle_in_groove(GluedSphereRodBody::from_equivalent_diameter(d, 3.0, 4)), 0.5e-3);
}

}  // namespace
