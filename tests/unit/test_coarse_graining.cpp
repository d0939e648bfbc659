// Coarse-grained fields of a uniform lattice equal the bulk values; those of a random snapshot
// integrate to its totals.
#include "bagnold/homogenization/coarse_graining.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "../support/cubic_lattice.h"

namespace bagnold::homogenization {
namespace {

// On a periodic grid the node sum h sum_k F(y_k) of a Gaussian-smoothed field is its integral up to
// aliasing of order exp(-2 pi^2 w^2 / h^2), far below rounding for w = 1.5 lattice spacings or
// w = 4.8 node spacings; what is left is rounding in sums of a few thousand terms (measured: at
// most 7e-15 on the lattice).
constexpr double rounding = 1e-12;

TEST(CoarseGraining, UniformLatticeGivesTheBulkValues) {
  // 6^3 spheres of mass 2 at unit spacing moving with U = 0.5 e_x, every other plane in x faster
  // or slower by delta = 0.2, pressed by contact forces of 3 N: rho = 2, V = U,
  // sigma^k = rho delta^2 e_x e_x, sigma^c = 3 I.
  const int cells = 6;
  test::CubicLattice lattice = test::cubic_lattice(cells, 1.0, 2.0, 3.0);
  for (std::size_t p = 0; p < lattice.particles.size(); ++p)
    lattice.particles[p].velocity = {(p / (cells * cells)) % 2 == 0 ? 0.7 : 0.3, 0.0, 0.0};
  const CoarseGrainingGrid grid{.axis = 1, .lower = 0, .upper = 6, .points = 24, .cross_section = 36, .kernel_width = 1.5};
  const CoarseGrainedFields f = coarse_grain(lattice.particles, lattice.contacts, grid);
  Eigen::Matrix3d kinetic = Eigen::Matrix3d::Zero();
  kinetic(0, 0) = 2.0 * 0.2 * 0.2;
  for (std::size_t k = 0; k < grid.points; ++k) {
    EXPECT_NEAR(f.density[k], 2.0, rounding);
    EXPECT_LT((f.velocity[k] - Eigen::Vector3d(0.5, 0, 0)).norm(), rounding);
    EXPECT_LT((f.kinetic_stress[k] - kinetic).norm(), rounding);
    EXPECT_LT((f.contact_stress[k] - 3.0 * Eigen::Matrix3d::Identity()).norm(), rounding);
  }
}

// 400 particles at random in a periodic 4^3 box with random velocities and masses, and 300 random
// pairs with random forces along their nearest-image branches.
struct RandomSnapshot {
  static constexpr double length = 4.0;
  std::vector<ParticleSample> particles{400};
  std::vector<ContactSample> contacts{300};
  RandomSnapshot() {
    std::mt19937_64 generator(9);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (ParticleSample& p : particles) {
      p.position = {length * uniform(generator), length * uniform(generator), length * uniform(generator)};
      p.velocity = {uniform(generator) - 0.5, uniform(generator) - 0.3, uniform(generator)};
      p.mass = 1.0 + uniform(generator);
    }
    for (ContactSample& c : contacts) {
      c.i = std::size_t(uniform(generator) * 400);
      c.j = (c.i + 1 + std::size_t(uniform(generator) * 399)) % 400;
      Vec3 l = particles[c.i].position - particles[c.j].position;
      l.x -= length * std::nearbyint(l.x / length);
      l.y -= length * std::nearbyint(l.y / length);
      l.z -= length * std::nearbyint(l.z / length);
      c.branch = l;
      c.force = {uniform(generator) - 0.5, uniform(generator) - 0.5, uniform(generator) - 0.5};
    }
  }
  CoarseGrainingGrid grid(double lower = 0.0) const {
    return {.axis = 1, .lower = lower, .upper = lower + length, .points = 64, .cross_section = length * length,
            .kernel_width = 0.3};
  }
};

TEST(CoarseGraining, FieldsIntegrateToTheTotals) {
  const RandomSnapshot snapshot;
  double mass = 0.0;
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  for (const ParticleSample& p : snapshot.particles) {
    mass += p.mass;
    momentum += p.mass * to_eigen(p.velocity);
  }
  Eigen::Matrix3d virial = Eigen::Matrix3d::Zero();
  for (const ContactSample& c : snapshot.contacts) virial += to_eigen(c.force) * to_eigen(c.branch).transpose();
  const CoarseGrainingGrid grid = snapshot.grid();
  const CoarseGrainedFields f = coarse_grain(snapshot.particles, snapshot.contacts, grid);
  const double cell = grid.spacing() * grid.cross_section;
  double mass_integral = 0.0;
  Eigen::Vector3d momentum_integral = Eigen::Vector3d::Zero();
  Eigen::Matrix3d contact_integral = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < grid.points; ++k) {
    mass_integral += cell * f.density[k];
    momentum_integral += cell * f.momentum_density[k];
    contact_integral += cell * f.contact_stress[k];
  }
  EXPECT_NEAR(mass_integral, mass, rounding * mass);
  EXPECT_LT((momentum_integral - momentum).norm(), rounding * momentum.norm());
  EXPECT_LT((contact_integral - virial).norm(), rounding * virial.norm());
}

TEST(CoarseGraining, ContactStressDivergenceBalancesTheContactForces) {
  // Momentum balance of the line-integral definition: -d sigma^c_ay / dy equals the coarse-grained
  // density of the contact forces on the particles, b_a(y) = sum_p F_p,a phi(y - y_p), pointwise.
  // b is the momentum density of the particles given unit mass and velocity F_p. The derivative is
  // a central difference over +-delta = 1e-4 w: truncation ~ (delta/w)^2 = 1e-8 relative, rounding
  // ~ 1e-16 / 1e-4 (measured: 2e-9 of the largest force density).
  const RandomSnapshot snapshot;
  std::vector<ParticleSample> forces(snapshot.particles.size());
  for (std::size_t p = 0; p < forces.size(); ++p) {
    forces[p].position = snapshot.particles[p].position;
    forces[p].mass = 1.0;
  }
  for (const ContactSample& c : snapshot.contacts) {
    forces[c.i].velocity += c.force;
    forces[c.j].velocity -= c.force;
  }
  const double delta = 1e-4 * snapshot.grid().kernel_width;
  const std::vector<ContactSample> no_contacts;
  const CoarseGrainedFields above = coarse_grain(snapshot.particles, snapshot.contacts, snapshot.grid(delta));
  const CoarseGrainedFields below = coarse_grain(snapshot.particles, snapshot.contacts, snapshot.grid(-delta));
  const CoarseGrainedFields force_density = coarse_grain(forces, no_contacts, snapshot.grid());
  double largest = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < snapshot.grid().points; ++k) {
    const Eigen::Vector3d divergence = (above.contact_stress[k].col(1) - below.contact_stress[k].col(1)) / (2 * delta);
    worst = std::max(worst, (divergence + force_density.momentum_density[k]).norm());
    largest = std::max(largest, force_density.momentum_density[k].norm());
  }
  EXPECT_LT(worst, 1e-7 * largest);
}

}  // namespace
}  // namespace bagnold::homogenization
