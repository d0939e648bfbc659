// The pair loop's candidates (capsule_candidates.h) hold every touching pair, for rotation as well as
// translation: a rod spun about its centre, with the neighbour list never rebuilt, reaches its
// neighbour through candidates rebuilt on the turn of its axis alone; and in a sheared gas of rods
// with random spins every pair of the neighbour list that touches is a candidate at every step; and
// each shape's capsule contains it (its support points in 20,000 directions).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "bagnold/dem/contact/presets.h"
#include "bagnold/dem/random.h"
#include "bagnold/dem/rigid/rigid_body_simulation.h"
#include "bagnold/dem/rigid/rigid_packing.h"
#include "bagnold/dem/shapes/edge_contact.h"
#include "../support/moving_rigid_gas.h"

namespace {

using namespace bagnold::dem;
using Law = contact::Frictional<contact::HertzNormal>;

constexpr double d_eq = 1e-3, rho = 2500.0;

Law glass_law() {
  contact::Material glass;
  glass.density = rho;
  return std::get<Law>(contact::make_contact_law(contact::NormalModel::hertz, glass, 0.0));
}

// Whether the list's pair k of row i is a candidate of `sim`.
template <class Simulation>
bool is_candidate(const Simulation& sim, std::uint32_t i, std::uint32_t k) {
  const CapsuleCandidates& c = sim.capsule_candidates();
  return std::find(c.pair_data() + c.row_begin_data()[i], c.pair_data() + c.row_begin_data()[i + 1], k) !=
         c.pair_data() + c.row_begin_data()[i + 1];
}

// Every support point of the body, in 20,000 random directions, lies within the capsule's radius of
// its segment (to 1e-12 of it): rods, disks, glued rods, superquadrics from round to blocky (whose
// cross-section reaches r 2^(1/2 - 1/n) from the axis on its diagonal, beyond r for n > 2).
template <class Shape>
void expect_capsule_contains(const Shape& shape, const std::string& what) {
  const BoundingCapsule cap = bounding_capsule(shape);
  Random random(7);
  const Quaternion q = normalized(Quaternion{0.3, -0.5, 0.7, 0.2});
  const Vec3 centre{1e-3, -2e-3, 5e-4}, axis = rotate(q, Vec3{0, 0, 1});
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double z = random.uniform(-1.0, 1.0), phi = random.uniform(0.0, 2.0 * std::numbers::pi);
    const Vec3 u{std::sqrt(1.0 - z * z) * std::cos(phi), std::sqrt(1.0 - z * z) * std::sin(phi), z};
    const Vec3 x = shapes::support(shape.posed(centre, q), u).point - centre;
    const double s = std::clamp(dot(x, axis), -cap.half_length, cap.half_length);
    worst = std::max(worst, norm(x - s * axis) / cap.radius);
  }
  EXPECT_LE(worst, 1.0 + 1e-12) << what;
  EXPECT_GT(worst, 0.99) << what << ": the capsule is tight";
}

TEST(CapsuleCandidates, EachShapesCapsuleContainsIt) {
  expect_capsule_contains(SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0), "spherocylinder AR 3");
  expect_capsule_contains(CylinderBody::from_equivalent_diameter(d_eq, 2.0), "cylinder AR 2");
  expect_capsule_contains(CylinderBody::from_equivalent_diameter(d_eq, 0.5), "disk AR 0.5");
  expect_capsule_contains(GluedSphereRodBody::from_equivalent_diameter(d_eq, 3.0, 4), "glued rod of 4");
  for (double n : {2.0, 4.0, 10.0}) {
    expect_capsule_contains(SuperquadricBody::from_equivalent_diameter(d_eq, 3.0, n), "superquadric AR 3 n " + std::to_string(n));
    expect_capsule_contains(SuperquadricBody::from_equivalent_diameter(d_eq, 0.5, n), "superquadric AR 0.5 n " + std::to_string(n));
  }
}

// Rods of AR 6 (h = 5 r) side by side along x, axes 4 r apart in y: a gap of 2 r, beyond the skin
// of r/2, but the bounding spheres (R = 6 r) overlap, so the pair is in the neighbour list and not
// a candidate. Rod 0 spins about z and its tip reaches rod 1 when 5 r sin(theta) = 2 r, theta = 0.41,
// after about 400 steps; nothing translates before, so the neighbour list is not rebuilt and only
// the axis term of the bound, h |a - a^0|, can bring the pair in.
TEST(CapsuleCandidates, SpinningRodReachesItsNeighbour) {
  const auto shape = SpherocylinderBody::from_equivalent_diameter(d_eq, 6.0);
  const double r = shape.radius, h = shape.half_length;
  ASSERT_NEAR(h, 5.0 * r, 1e-12 * r);
  const Quaternion along_x = quaternion_from_axis_angle({0, 1, 0}, 0.5 * std::numbers::pi);
  RigidBodyStore s;
  s.inertia = shape.principal_inertia(rho);
  s.add_body({0, 0, 0}, along_x, rho * shape.volume(), shape.bounding_radius());
  s.add_body({0, 4.0 * r, 0}, along_x, rho * shape.volume(), shape.bounding_radius());
  const double dt = 1e-7, omega = 0.41 / (400.0 * dt);
  s.set_angular_velocity(0, {0, 0, omega});
  using Simulation = RigidBodySimulation<SpherocylinderBody, Law>;
  Simulation sim(std::move(s), shape, LeesEdwardsBox({40 * r, 40 * r, 40 * r}, 0.0), glass_law(), dt, 0.5 * r, 1,
                 Simulation::Order::keep);
  ASSERT_EQ(std::as_const(sim).neighbors().pairs(), 1u);
  EXPECT_EQ(sim.capsule_candidates().pairs(), 0u);
  int touching_steps = 0;
  std::size_t list_builds_at_contact = 0;
  for (int step = 0; step < 600; ++step) {
    sim.step(true);
    const auto& b = sim.state();
    const bool touching = SpherocylinderBody::intersect(shape.posed(b.bodies.position[0], b.orientation[0]),
                                                        shape.posed(b.bodies.position[1], b.orientation[1]));
    if (touching) {
      if (touching_steps++ == 0) list_builds_at_contact = std::as_const(sim).neighbors().builds();
      ASSERT_TRUE(is_candidate(sim, 0, 0)) << "step " << step << ": a touching pair is not visited";
      EXPECT_EQ(sim.contact_sums().contacts, 1u) << "step " << step;
    }
  }
  EXPECT_GT(touching_steps, 0) << "the rods never touched: nothing tested";
  EXPECT_EQ(list_builds_at_contact, 1u) << "the list was rebuilt: the axis term was not tested";
}

// A sheared gas of rods (AR 3, nu 0.3) with spins of order v / d: every pair of the list whose rods
// overlap is a candidate after every step, and the candidates are fewer than the list's pairs.
TEST(CapsuleCandidates, EveryTouchingPairOfAShearedGasIsACandidate) {
  const auto shape = SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0);
  RigidPacking p = bagnold::test::moving_rigid_gas(shape, rho, d_eq, 1.0, 3, 11);
  const double dt = 2e-7;
  using Simulation = RigidBodySimulation<SpherocylinderBody, Law>;
  Simulation sim(std::move(p.bodies), shape, LeesEdwardsBox(p.box_lengths, 1000.0), glass_law(), dt,
                 0.2 * d_eq, 1);
  std::size_t touching = 0, candidates = 0, listed = 0;
  for (int step = 0; step < 500; ++step) {
    sim.step();
    const auto& b = sim.state();
    const NeighborList& list = std::as_const(sim).neighbors();
    for (std::uint32_t i = 0; i < list.rows(); ++i)
      for (std::uint32_t k = list.row_begin()[i]; k < list.row_begin()[i + 1]; ++k) {
        const std::uint32_t j = list.neighbor()[k];
        const Vec3 x_j = b.bodies.position[i] - sim.box().minimum_image(b.bodies.position[i], b.bodies.position[j]).dx;
        if (!SpherocylinderBody::intersect(shape.posed(b.bodies.position[i], b.orientation[i]),
                                           shape.posed(x_j, b.orientation[j])))
          continue;
        ++touching;
        ASSERT_TRUE(is_candidate(sim, i, k)) << "step " << step << ": touching pair (" << i << ", " << j
                                             << ") is not visited";
      }
    candidates += sim.capsule_candidates().pairs();
    listed += list.pairs();
  }
  RecordProperty("candidates_per_listed_pair", std::to_string(double(candidates) / double(listed)));
  EXPECT_GT(touching, 100u) << "too few contacts: nothing tested";
  EXPECT_GT(sim.capsule_candidates().builds(), std::as_const(sim).neighbors().builds()) << "no rebuild on the bound alone";
  EXPECT_LT(double(candidates), 0.7 * double(listed));
}

}  // namespace
