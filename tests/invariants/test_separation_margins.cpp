// The pair loop's separation margins (rigid/separation_margins.h) pass over pairs proven apart, and
// never one that touches: a pair closing its gap by translation, and one closing it by a turn alone,
// are passed over on most steps before they meet and visited on the step they first touch, for
// every shape; and in sheared gases of spherocylinders and of glued rods, with spins of order v / d,
// the loop finds every touching pair (sub-contact) of the neighbour list at every step.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "bagnold/dem/contact/presets.h"
#include "bagnold/dem/random.h"
#include "bagnold/dem/rigid/rigid_body_simulation.h"
#include "bagnold/dem/rigid/rigid_packing.h"
#include "../support/glass.h"
#include "../support/moving_rigid_gas.h"

namespace {

using namespace bagnold::dem;
using Law = contact::Frictional<contact::HertzNormal>;

constexpr double d_eq = 1e-3, rho = 2500.0;

// Frictional glass beads (e = 0.9, mu = 0.5).
Law glass_law() {
  return std::get<Law>(contact::make_contact_law(contact::NormalModel::hertz, bagnold::test::glass(0.9, 0.5, rho), 0.0));
}

enum class Closing { translation, turn };

// Body 0 at the origin along x; body 1 a gap of 0.4 r beyond the capsules' contact, along z
// (crossed) and moving towards 0 at 1e-3 r per step, or along x (side by side) with body 0 turning
// about z by 1e-3 rad per step. The skin (2 r) keeps the pair a candidate until they touch.
template <class Shape>
void expect_visited_on_touching(const Shape& shape, Closing closing, const std::string& what) {
  const double r = shape.radius, dt = 1e-7;
  const double y1 = 2.0 * bounding_capsule(shape).radius + 0.4 * r;
  const Quaternion along_x = quaternion_from_axis_angle({0, 1, 0}, 0.5 * std::numbers::pi);
  RigidBodyStore s;
  s.inertia = shape.principal_inertia(rho);
  const double mass = rho * shape.volume();
  s.add_body({0, 0, 0}, along_x, mass, shape.bounding_radius());
  s.add_body({0, y1, 0}, closing == Closing::translation ? Quaternion{} : along_x, mass, shape.bounding_radius());
  if (closing == Closing::translation)
    s.bodies.velocity[1] = {0, -1e-3 * r / dt, 0};
  else
    s.set_angular_velocity(0, {0, 0, 1e-3 / dt});
  using Simulation = RigidBodySimulation<Shape, Law>;
  const double side = 40.0 * shape.bounding_radius();
  Simulation sim(std::move(s), shape, LeesEdwardsBox({side, side, side}, 0.0), glass_law(), dt, 2.0 * r,
                 1, Simulation::Order::keep);
  ASSERT_EQ(sim.capsule_candidates().pairs(), 1u) << what;
  int first_touch = -1, passed_over = 0;
  double limit_before = sim.separation_margins().state().limit[0];
  for (int step = 0; step < 2000 && (first_touch < 0 || step < first_touch + 20); ++step) {
    sim.step(true);
    const auto& b = sim.state();
    const bool touching = Shape::intersect(shape.posed(b.bodies.position[0], b.orientation[0]),
                                           shape.posed(b.bodies.position[1], b.orientation[1]));
    if (touching && first_touch < 0) first_touch = step;
    if (touching) EXPECT_GE(sim.contact_sums().contacts, 1u) << what << ": touching at step " << step << " but not seen";
    const double limit = sim.separation_margins().state().limit[0];
    if (first_touch < 0 && limit > 0.0 && limit == limit_before) ++passed_over;
    limit_before = limit;
  }
  ASSERT_GT(first_touch, 0) << what << ": the bodies never touched";
  EXPECT_GT(passed_over, first_touch / 2) << what << ": the margins passed over too few steps";
  ::testing::Test::RecordProperty(what + " steps to contact", first_touch);
  ::testing::Test::RecordProperty(what + " passed over", passed_over);
}

template <class Shape>
void expect_visited_on_touching(const Shape& shape, const std::string& what) {
  expect_visited_on_touching(shape, Closing::translation, what + " closing by translation");
  expect_visited_on_touching(shape, Closing::turn, what + " closing by a turn");
}

TEST(SeparationMargins, APairIsVisitedOnTheStepItTouches) {
  expect_visited_on_touching(SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0), "spherocylinders");
  expect_visited_on_touching(CylinderBody::from_equivalent_diameter(d_eq, 2.0), "cylinders");
  expect_visited_on_touching(GluedSphereRodBody::from_equivalent_diameter(d_eq, 3.0, 4), "glued rods");
  expect_visited_on_touching(SuperquadricBody::from_equivalent_diameter(d_eq, 2.0, 4.0), "superquadrics");
}

// 200 bodies at nu 0.3 sheared at 1000/s with random velocities (1 m/s) and spins (1 m/s / d):
// the contacts the loop finds at each step are those of the list's pairs that touch, counted by
// brute force (a glued pair's touching sphere pairs), while the margins hold for most candidates.
template <class Shape, class CountContacts>
void expect_every_contact_found(const Shape& shape, CountContacts&& count, const std::string& what) {
  RigidPacking p = bagnold::test::moving_rigid_gas(shape, rho, d_eq, 1.0, 5, 13);
  using Simulation = RigidBodySimulation<Shape, Law>;
  Simulation sim(std::move(p.bodies), shape, LeesEdwardsBox(p.box_lengths, 1000.0), glass_law(), 2e-7, 0.2 * d_eq,
                 1);
  std::size_t found = 0, held = 0, candidates = 0;
  for (int step = 0; step < 400; ++step) {
    sim.step(true);
    const auto& b = sim.state();
    const NeighborList& list = std::as_const(sim).neighbors();
    std::size_t touching = 0;
    for (std::uint32_t i = 0; i < list.rows(); ++i)
      for (std::uint32_t k = list.row_begin()[i]; k < list.row_begin()[i + 1]; ++k) {
        const std::uint32_t j = list.neighbor()[k];
        const Vec3 x_j = b.bodies.position[i] - sim.box().minimum_image(b.bodies.position[i], b.bodies.position[j]).dx;
        touching += count(shape.posed(b.bodies.position[i], b.orientation[i]), shape.posed(x_j, b.orientation[j]));
      }
    ASSERT_EQ(sim.contact_sums().contacts, touching) << what << ", step " << step;
    found += touching;
    for (double limit : sim.separation_margins().state().limit) held += limit > 0.0;
    candidates += sim.capsule_candidates().pairs();
  }
  EXPECT_GT(found, 400u) << what << ": too few contacts, nothing tested";
  EXPECT_GT(double(held), 0.5 * double(candidates)) << what << ": the margins hold for too few candidates";
}

TEST(SeparationMargins, EveryContactOfAShearedGasIsFound) {
  expect_every_contact_found(
      SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0),
      [](const shapes::Spherocylinder& i, const shapes::Spherocylinder& j) {
        return std::size_t(SpherocylinderBody::intersect(i, j));
      },
      "spherocylinders");
  expect_every_contact_found(
      GluedSphereRodBody::from_equivalent_diameter(d_eq, 3.0, 4),
      [](const shapes::SphereChain& i, const shapes::SphereChain& j) {
        std::size_t n = 0;
        shapes::for_each_sphere_contact(i, j, [&](int, int, const shapes::ShapeContact&) { ++n; });
        return n;
      },
      "glued rods");
}

}  // namespace
