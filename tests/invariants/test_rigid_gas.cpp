// A gas of rigid rods (spherocylinders, cylinders, glued-sphere rods, superquadrics) in a periodic box: an elastic frictionless gas conserves its energy, and runs
// are deterministic (the same seed gives the same run bitwise; 1 and 2 threads, and the spatial and the
// caller's order of the bodies, agree to round-off).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "bagnold/dem/contact/presets.h"
#include "bagnold/dem/random.h"
#include "bagnold/dem/rigid/rigid_body_simulation.h"
#include "bagnold/dem/rigid/rigid_packing.h"
#include "bagnold/dem/time_step.h"

namespace {

using namespace bagnold::dem;

constexpr double d_eq = 1e-3, rho = 2500.0, speed = 1.0;

// A random packing with random velocities (zero total momentum) and spins of order speed/d_eq.
template <class Shape>
RigidPacking random_rod_gas(const Shape& shape, std::size_t n, double nu, std::uint64_t seed) {
  RigidPackingRequest q;
  q.number = n;
  q.density = rho;
  q.solid_fraction = nu;
  q.seed = seed;
  RigidPacking p = generate_rigid_packing(shape, q);
  Random rng(seed + 17);
  Vec3 mean{};
  for (Vec3& v : p.bodies.bodies.velocity) {
    v = speed * Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    mean += (1.0 / double(n)) * v;
  }
  for (std::size_t k = 0; k < n; ++k) {
    p.bodies.bodies.velocity[k] -= mean;
    p.bodies.set_angular_velocity(k, (speed / d_eq) * Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
  }
  return p;
}

// Hertz contact time of the fastest likely impact: relative speed 4 v at a rod's tip, where the
// effective mass is about m/8, on the capped radius r.
template <class Shape>
double shortest_contact_time(const Shape& shape) {
  return hertz_contact_time(rho * shape.volume() / 8.0, shape.radius, contact::effective_modulus(contact::Material{}),
                            4.0 * speed);
}

// Rods of aspect ratio 2; glued-sphere rods of 3 spheres (their sub-contacts add up);
// superquadrics of blockiness 4.
template <class Shape>
Shape rod() {
  if constexpr (std::is_same_v<Shape, GluedSphereRodBody>)
    return Shape::from_equivalent_diameter(d_eq, 2.0, 3);
  else if constexpr (std::is_same_v<Shape, SuperquadricBody>)
    return Shape::from_equivalent_diameter(d_eq, 2.0, 4.0);
  else
    return Shape::from_equivalent_diameter(d_eq, 2.0);
}

template <class Shape>
class RigidGas : public ::testing::Test {
 protected:
  const Shape shape = rod<Shape>();
};
using Shapes = ::testing::Types<SpherocylinderBody, CylinderBody, GluedSphereRodBody, SuperquadricBody>;
TYPED_TEST_SUITE(RigidGas, Shapes);

// e = 1, mu = 0: the kinetic energy (translational plus rotational) at instants without any contact
// equals the initial one up to the integrator's O(dt^2) error per collision; with 50 steps per
// shortest contact that is below 1e-4 of the energy after some hundred collisions.
TYPED_TEST(RigidGas, ElasticFrictionlessGasConservesEnergy) {
  contact::Material elastic;
  elastic.restitution = 1.0;
  elastic.friction = 0.0;
  elastic.density = rho;
  using Law = contact::Frictionless<contact::HertzNormal>;
  const Law law = std::get<Law>(contact::make_contact_law(contact::NormalModel::hertz, elastic, 0.0));
  RigidPacking p = random_rod_gas(this->shape, 64, 0.2, 3);
  const double e0 = kinetic_energy(p.bodies);
  const double dt = shortest_contact_time(this->shape) / 50.0;
  RigidBodySimulation<TypeParam, Law> sim(std::move(p.bodies), this->shape, LeesEdwardsBox(p.box_lengths, 0.0), law, dt,
                                          0.2 * d_eq, 1);
  double worst = 0.0;
  int contact_free_samples = 0;
  std::size_t contacts_seen = 0, unresolved = 0;
  for (int step = 0; step < 6000; ++step) {
    sim.step(true);
    contacts_seen += sim.contact_sums().contacts;
    unresolved += sim.contact_sums().unresolved_contacts;
    if (sim.contact_sums().contacts == 0) {
      ++contact_free_samples;
      worst = std::max(worst, std::abs(kinetic_energy(sim.state()) / e0 - 1.0));
    }
  }
  this->RecordProperty("worst_relative_energy_error", std::to_string(worst));
  this->RecordProperty("contact_steps", std::to_string(contacts_seen));
  EXPECT_GT(contact_free_samples, 100);
  EXPECT_GT(contacts_seen, 1000u);  // some tens of collisions of 50+ steps each
  EXPECT_LT(worst, 1e-4);
  EXPECT_EQ(unresolved, 0u);  // every narrow phase converged (superquadrics iterate)
}

// Dissipative frictional gas of 32 rods, 400 steps: positions, velocities and spins of two runs with the
// same seed are bitwise equal; with 2 threads the order of the force sums changes, so they agree
// to round-off amplified by the collisions (measured ~1e-13, bound 1e-9).
TYPED_TEST(RigidGas, RunsAreDeterministic) {
  contact::Material glass;
  glass.density = rho;
  using Law = contact::Frictional<contact::HertzNormal>;
  const Law law = std::get<Law>(contact::make_contact_law(contact::NormalModel::hertz, glass, 0.0));
  const double dt = shortest_contact_time(this->shape) / 50.0;
  const auto run = [&](int threads) {
    RigidPacking p = random_rod_gas(this->shape, 32, 0.25, 5);
    RigidBodySimulation<TypeParam, Law> sim(std::move(p.bodies), this->shape, LeesEdwardsBox(p.box_lengths, 1000.0),
                                            law, dt, 0.2 * d_eq, threads);
    for (int step = 0; step < 400; ++step) sim.step();
    return sim.state();
  };
  const RigidBodyStore a = run(1), b = run(1), c = run(2);
  double difference = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a.bodies.position[k].x, b.bodies.position[k].x);
    EXPECT_EQ(a.bodies.velocity[k].y, b.bodies.velocity[k].y);
    EXPECT_EQ(a.angular_momentum[k].z, b.angular_momentum[k].z);
    EXPECT_EQ(a.orientation[k].w, b.orientation[k].w);
    difference = std::max({difference, norm(a.bodies.position[k] - c.bodies.position[k]) / d_eq,
                           norm(a.bodies.velocity[k] - c.bodies.velocity[k]) / speed});
  }
  this->RecordProperty("one_vs_two_threads", std::to_string(difference));
  EXPECT_LT(difference, 1e-9);
}

// The same gas with the bodies re-sorted in space at every neighbour-list rebuild (the default) and
// in the caller's order: only the order of the force sums differs, so the bodies, followed by tag,
// agree to round-off amplified by the collisions (bound as for two threads). A sort that left the
// orientation or the angular momentum behind, or the pair histories, would be off at once.
TYPED_TEST(RigidGas, SpatialOrderChangesOnlyTheOrderOfSums) {
  contact::Material glass;
  glass.density = rho;
  using Law = contact::Frictional<contact::HertzNormal>;
  using Simulation = RigidBodySimulation<TypeParam, Law>;
  const Law law = std::get<Law>(contact::make_contact_law(contact::NormalModel::hertz, glass, 0.0));
  const double dt = shortest_contact_time(this->shape) / 50.0;
  const auto run = [&](typename Simulation::Order order) {
    RigidPacking p = random_rod_gas(this->shape, 32, 0.25, 5);
    Simulation sim(std::move(p.bodies), this->shape, LeesEdwardsBox(p.box_lengths, 1000.0), law, dt, 0.2 * d_eq, 1,
                   order);
    for (int step = 0; step < 400; ++step) sim.step();
    return sim.state();
  };
  const RigidBodyStore kept = run(Simulation::Order::keep), sorted = run(Simulation::Order::spatial);
  std::vector<std::size_t> index_of_tag(sorted.size());
  bool permuted = false;
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    index_of_tag[sorted.bodies.tag[k]] = k;
    permuted = permuted || sorted.bodies.tag[k] != kept.bodies.tag[k];
  }
  EXPECT_TRUE(permuted) << "the gas was in spatial order already: nothing tested";
  const double spin_scale = kept.inertia.moments.x * speed / d_eq;
  double difference = 0.0;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const std::size_t s = index_of_tag[kept.bodies.tag[k]];
    const Quaternion &a = kept.orientation[k], &b = sorted.orientation[s];
    difference = std::max({difference, norm(kept.bodies.position[k] - sorted.bodies.position[s]) / d_eq,
                           norm(kept.bodies.velocity[k] - sorted.bodies.velocity[s]) / speed,
                           norm(kept.angular_momentum[k] - sorted.angular_momentum[s]) / spin_scale,
                           std::abs(a.w - b.w) + std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z)});
  }
  this->RecordProperty("spatial_vs_kept_order", std::to_string(difference));
  EXPECT_LT(difference, 1e-9);
}

}  // namespace
