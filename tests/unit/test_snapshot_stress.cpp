// Stress of a snapshot: exact tensors for hand-built contacts, and the kinetic stress of a
// Maxwellian gas against n m T I.
#include "bagnold/homogenization/snapshot_stress.h"

#include <gtest/gtest.h>

#include <cstring>

#include <cmath>
#include <random>
#include <vector>

#include "../support/gas.h"
#include "bagnold/homogenization/engine_particle_samples.h"

namespace bagnold::homogenization {
namespace {

// Two rods crossing at an off-centre contact: the force on i is not along x_i - x_j, so the
// contact stress is not symmetric and the pair exerts a net torque on the two bodies.
struct CrossedRods {
  std::vector<ParticleSample> particles;
  std::vector<ContactSample> contacts;
  double volume = 8.0;  // m^3
  CrossedRods() {
    ParticleSample i, j;
    i.position = {0.0, 0.0, 0.0};
    j.position = {0.3, 1.0, 0.0};
    i.axis = {1, 0, 0};
    j.axis = {0, 0, 1};
    particles = {i, j};
    ContactSample c;
    c.i = 0;
    c.j = 1;
    c.point = {0.5, 0.5, 0.1};
    c.normal = {0.0, -1.0, 0.0};
    c.force = {0.2, -3.0, 0.5};
    c.branch_i = c.point - i.position;
    c.branch_j = c.point - j.position;
    c.branch = i.position - j.position;
    contacts = {c};
  }
};

TEST(SnapshotStress, TwoBodiesGiveTheExactContactTensor) {
  const CrossedRods rods;
  const SnapshotStress s = snapshot_stress(rods.particles, rods.contacts, rods.volume, {});
  // f (x) l / V with f = (0.2, -3, 0.5), l = (-0.3, -1, 0), V = 8.
  Eigen::Matrix3d expected;
  expected << -0.06, -0.2, 0.0,  //
      0.9, 3.0, 0.0,             //
      -0.15, -0.5, 0.0;
  expected /= 8.0;
  EXPECT_LT((s.contact - expected).norm(), 1e-15);
  EXPECT_EQ(s.kinetic.norm(), 0.0);  // massless bodies at rest
  EXPECT_LT((s.total() - expected).norm(), 1e-15);
}

TEST(SnapshotStress, CentreToCentreEqualsMomentsAboutEachCentre) {
  // sum_p sum_c (x_c - x_p) (x) F on p, written as the compressive-positive tensor: for one pair
  // -(f (x) branch_i + (-f) (x) branch_j), transposed to the f (x) l index order.
  const CrossedRods rods;
  const ContactSample& c = rods.contacts[0];
  const Eigen::Matrix3d moments =
      -(to_eigen(c.force) * (to_eigen(c.branch_i) - to_eigen(c.branch_j)).transpose()) / rods.volume;
  EXPECT_LT((interaction_stress(rods.contacts, rods.volume, InteractionKind::contact) - moments).norm(), 1e-15);
}

TEST(SnapshotStress, AntisymmetricPartIsTheTotalContactTorque) {
  const CrossedRods rods;
  const ContactSample& c = rods.contacts[0];
  const SnapshotStress s = snapshot_stress(rods.particles, rods.contacts, rods.volume, {});
  // Torques about the centres: branch_i x f on i, branch_j x (-f) on j.
  const Eigen::Vector3d torque = to_eigen(dem::cross(c.branch_i, c.force) - dem::cross(c.branch_j, c.force));
  const Eigen::Matrix3d sigma = s.total();
  const Eigen::Vector3d axial{sigma(1, 2) - sigma(2, 1), sigma(2, 0) - sigma(0, 2), sigma(0, 1) - sigma(1, 0)};
  EXPECT_LT((axial - torque / rods.volume).norm(), 1e-15);
  EXPECT_NEAR(s.antisymmetric_norm(), torque.norm() / (std::sqrt(2.0) * rods.volume), 1e-15);
  EXPECT_EQ((s.symmetric() - s.symmetric().transpose()).norm(), 0.0);
}

TEST(SnapshotStress, EachInteractionKindFillsItsOwnSlot) {
  CrossedRods rods;
  rods.contacts.push_back(rods.contacts[0]);
  rods.contacts[1].kind = InteractionKind::bond;
  rods.contacts.push_back(rods.contacts[0]);
  rods.contacts[2].kind = InteractionKind::cohesion;
  const SnapshotStress s = snapshot_stress(rods.particles, rods.contacts, rods.volume, {});
  EXPECT_EQ((s.bond - s.contact).norm(), 0.0);
  EXPECT_EQ((s.cohesion - s.contact).norm(), 0.0);
  EXPECT_LT((s.total() - 3.0 * s.contact).norm(), 1e-15);
}

// N bodies with Maxwellian velocities of temperature T about a simple shear flow, with spins of
// rotational temperature T_rot about the mean spin.
std::vector<ParticleSample> maxwellian_gas(std::size_t n, double mass, double temperature,
                                           const SimpleShearFlow& flow, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> where(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<ParticleSample> gas(n);
  for (ParticleSample& p : gas) {
    p.mass = mass;
    p.axial_inertia = 2.0 * mass;  // I_a / m = 2 m^2 and I_t / m = 0.5 m^2: rotational T below
    p.transverse_inertia = 0.5 * mass;
    p.axis = {0, 0, 1};
    p.position = {where(generator), where(generator), where(generator)};
    const double s = std::sqrt(temperature);
    p.velocity = flow.velocity(p.position) + Vec3{s * gauss(generator), s * gauss(generator), s * gauss(generator)};
    // Equipartition: each principal rotation has variance T / (I/m).
    p.angular_velocity = flow.spin() + Vec3{s / std::sqrt(0.5) * gauss(generator), s / std::sqrt(0.5) * gauss(generator),
                                            s / std::sqrt(2.0) * gauss(generator)};
  }
  return gas;
}

TEST(SnapshotStress, MaxwellianGasGivesNmTIdentity) {
  const std::size_t n = 200000;
  const double mass = 3.0, temperature = 0.7, volume = 50.0;
  const SimpleShearFlow flow{2.0, 0.5};
  const std::vector<ParticleSample> gas = maxwellian_gas(n, mass, temperature, flow, 11);
  const Eigen::Matrix3d s = kinetic_stress(gas, volume, flow);
  const double nmT = double(n) / volume * mass * temperature;
  // Sample estimates: a diagonal entry has relative standard deviation sqrt(2/N) = 0.32%, an
  // off-diagonal one sqrt(1/N); allow 5 of them.
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      EXPECT_NEAR(s(a, b), a == b ? nmT : 0.0, 5.0 * nmT * std::sqrt((a == b ? 2.0 : 1.0) / double(n)));
  EXPECT_NEAR(translational_temperature(gas, flow), temperature, 5.0 * temperature * std::sqrt(2.0 / (3.0 * n)));
  EXPECT_NEAR(rotational_temperature(gas, flow), temperature, 5.0 * temperature * std::sqrt(2.0 / (3.0 * n)));
}

TEST(SnapshotStress, EngineSpheresGiveTheirSamples) {
  // A sheared sphere gas from the engine's ParticleStore: the samples carry its masses, inertias,
  // sizes and velocities, so the temperatures about the Lees-Edwards mean flow u_x = shear_rate
  // (y - L_y/2) are the engine's sums.
  dem::Packing gas = test::random_gas(300, 0.2, 1e-3, 0.1, 8);
  const dem::LeesEdwardsBox box(gas.box_lengths, 40.0);
  dem::ParticleStore& p = gas.particles;
  double twice_translational = 0.0, twice_rotational = 0.0, mass = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.velocity[k].x += box.mean_velocity_x(p.position[k].y);
    p.angular_velocity[k] = {0.0, 3.0 * double(k % 7), -20.0};
    const Vec3 v{p.velocity[k].x - box.mean_velocity_x(p.position[k].y), p.velocity[k].y, p.velocity[k].z};
    twice_translational += p.mass[k] * dem::norm2(v);
    twice_rotational += p.inertia[k] * dem::norm2(p.angular_velocity[k] - Vec3{0.0, 0.0, -20.0});
    mass += p.mass[k];
  }
  const std::vector<ParticleSample> samples = particle_samples(p);
  ASSERT_EQ(samples.size(), p.size());
  EXPECT_EQ(samples[5].diameter, 2.0 * p.radius[5]);
  const std::vector<ParticleSample> threaded = particle_samples(p, 3);  // the same samples, in the same order
  ASSERT_EQ(threaded.size(), samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Vec3 a[] = {samples[k].position, samples[k].velocity, samples[k].angular_velocity};
    const Vec3 b[] = {threaded[k].position, threaded[k].velocity, threaded[k].angular_velocity};
    EXPECT_EQ(std::memcmp(a, b, sizeof a), 0) << k;
    EXPECT_EQ(threaded[k].mass, samples[k].mass);
    EXPECT_EQ(threaded[k].diameter, samples[k].diameter);
  }
  const SimpleShearFlow flow{box.shear_rate(), 0.5 * gas.box_lengths.y};
  const double t = twice_translational / (3.0 * mass), t_rot = twice_rotational / (3.0 * mass);
  EXPECT_NEAR(translational_temperature(samples, flow), t, 1e-12 * t);
  EXPECT_NEAR(rotational_temperature(samples, flow), t_rot, 1e-12 * t_rot);
}

}  // namespace
}  // namespace bagnold::homogenization
