// Coarse-grained fields on 1D and 2D grids: a uniform lattice gives the bulk values; the fields of
// a random snapshot integrate to its totals and its contact stress balances the contact forces.
#include "bagnold/homogenization/coarse_graining.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "../support/cubic_lattice.h"

namespace bagnold::homogenization {
namespace {

// On a periodic grid the node sum of a Gaussian-smoothed field is its integral up to aliasing of
// order exp(-2 pi^2 w^2 / h^2), and a lattice of spacing h smoothed by w looks uniform to the same
// order: far below rounding for w = 1.5 lattice spacings or w = 1.8 node spacings; what is left
// is rounding in sums of a few thousand terms (measured: at most 7e-15 on the lattice, 2e-15
// relative in the integrals).
constexpr double rounding = 1e-12;

// A 1D grid along y and a 2D grid in the x-y plane over the periodic cube [0, length)^3.
std::vector<CoarseGrainingGrid> grids(double length, std::size_t points_1d, std::size_t points_2d, double width) {
  const GridAxis x{.axis = 0, .lower = 0, .upper = length, .points = points_2d};
  const GridAxis y{.axis = 1, .lower = 0, .upper = length, .points = points_2d};
  GridAxis y_alone = y;
  y_alone.points = points_1d;
  return {{.axes = {y_alone}, .extent = length * length, .kernel_width = width},
          {.axes = {x, y}, .extent = length, .kernel_width = width}};
}

TEST(CoarseGraining, UniformLatticeGivesTheBulkValues) {
  // 6^3 spheres of mass 2 at unit spacing moving with U = 0.5 e_x, every other plane in z faster
  // or slower by delta = 0.2 (z is averaged over), pressed by contact forces of 3 N: rho = 2,
  // V = U, sigma^k = rho delta^2 e_x e_x, sigma^c = 3 I.
  const int cells = 6;
  test::CubicLattice lattice = test::cubic_lattice(cells, 1.0, 2.0, 3.0);
  for (std::size_t p = 0; p < lattice.particles.size(); ++p)
    lattice.particles[p].velocity = {(p % cells) % 2 == 0 ? 0.7 : 0.3, 0.0, 0.0};
  Eigen::Matrix3d kinetic = Eigen::Matrix3d::Zero();
  kinetic(0, 0) = 2.0 * 0.2 * 0.2;
  for (const CoarseGrainingGrid& grid : grids(cells, 24, 12, 1.5)) {
    SCOPED_TRACE(std::to_string(grid.axes.size()) + "D grid");
    const CoarseGrainedFields f = coarse_grain(lattice.particles, lattice.contacts, grid);
    for (std::size_t k = 0; k < grid.nodes(); ++k) {
      EXPECT_NEAR(f.density[k], 2.0, rounding);
      EXPECT_LT((f.velocity[k] - Eigen::Vector3d(0.5, 0, 0)).norm(), rounding);
      EXPECT_LT((f.kinetic_stress[k] - kinetic).norm(), rounding);
      EXPECT_LT((f.contact_stress[k] - 3.0 * Eigen::Matrix3d::Identity()).norm(), rounding);
    }
  }
}

TEST(CoarseGraining, NodesAreNumberedFirstAxisFastest) {
  const CoarseGrainingGrid grid = grids(4.0, 8, 4, 0.5)[1];
  const CoarseGrainedFields f = coarse_grain({}, {}, grid);
  EXPECT_EQ(f.position[1], Eigen::Vector3d(1.5, 0.5, 0.0));
  EXPECT_EQ(f.position[4], Eigen::Vector3d(0.5, 1.5, 0.0));
  EXPECT_EQ(grid.cell_volume(), 4.0);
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
  static std::vector<CoarseGrainingGrid> grids() { return homogenization::grids(length, 64, 24, 0.3); }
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
  for (const CoarseGrainingGrid& grid : RandomSnapshot::grids()) {
    SCOPED_TRACE(std::to_string(grid.axes.size()) + "D grid");
    const CoarseGrainedFields f = coarse_grain(snapshot.particles, snapshot.contacts, grid);
    double mass_integral = 0.0;
    Eigen::Vector3d momentum_integral = Eigen::Vector3d::Zero();
    Eigen::Matrix3d contact_integral = Eigen::Matrix3d::Zero();
    for (std::size_t k = 0; k < grid.nodes(); ++k) {
      mass_integral += grid.cell_volume() * f.density[k];
      momentum_integral += grid.cell_volume() * f.momentum_density[k];
      contact_integral += grid.cell_volume() * f.contact_stress[k];
    }
    EXPECT_NEAR(mass_integral, mass, rounding * mass);
    EXPECT_LT((momentum_integral - momentum).norm(), rounding * momentum.norm());
    EXPECT_LT((contact_integral - virial).norm(), rounding * virial.norm());
  }
}

TEST(CoarseGraining, ContactStressDivergenceBalancesTheContactForces) {
  // Momentum balance of the line-integral definition: -div sigma^c equals the coarse-grained
  // density of the contact forces on the particles, b(r) = sum_p F_p phi(r - r_p), pointwise.
  // b is the momentum density of the particles given unit mass and velocity F_p. Each derivative
  // is a central difference over +-delta = 1e-4 w (grids shifted along the axis): truncation
  // ~ (delta/w)^2 = 1e-8 relative, rounding ~ 1e-16 / 1e-4 (measured: 2.1e-9 and 3.3e-9 of the
  // largest force density on the 1D and 2D grids).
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
  for (const CoarseGrainingGrid& grid : RandomSnapshot::grids()) {
    SCOPED_TRACE(std::to_string(grid.axes.size()) + "D grid");
    const double delta = 1e-4 * grid.kernel_width;
    std::vector<Eigen::Vector3d> divergence(grid.nodes(), Eigen::Vector3d::Zero());
    for (std::size_t a = 0; a < grid.axes.size(); ++a) {
      CoarseGrainingGrid above = grid, below = grid;
      for (const double shift : {delta, -delta}) {
        CoarseGrainingGrid& shifted = shift > 0 ? above : below;
        shifted.axes[a].lower += shift;
        shifted.axes[a].upper += shift;
      }
      const CoarseGrainedFields up = coarse_grain(snapshot.particles, snapshot.contacts, above);
      const CoarseGrainedFields down = coarse_grain(snapshot.particles, snapshot.contacts, below);
      const int axis = grid.axes[a].axis;
      for (std::size_t k = 0; k < grid.nodes(); ++k)
        divergence[k] += (up.contact_stress[k].col(axis) - down.contact_stress[k].col(axis)) / (2 * delta);
    }
    const CoarseGrainedFields force_density = coarse_grain(forces, {}, grid);
    double largest = 0.0, worst = 0.0;
    for (std::size_t k = 0; k < grid.nodes(); ++k) {
      worst = std::max(worst, (divergence[k] + force_density.momentum_density[k]).norm());
      largest = std::max(largest, force_density.momentum_density[k].norm());
    }
    EXPECT_LT(worst, 1e-7 * largest);
  }
}

}  // namespace
}  // namespace bagnold::homogenization
