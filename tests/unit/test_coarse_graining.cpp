// Coarse-grained fields on 1D, 2D and 3D grids with both kernels: a uniform lattice gives the bulk
// values, the fields of a random snapshot integrate to its totals, a two-body contact to its
// Love-Weber tensor, the contact stress balances the contact forces, and Lees-Edwards images are
// the sheared copies of the particles.
#include "bagnold/homogenization/coarse_graining.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "bagnold/homogenization/snapshot_stress.h"
#include "../support/cubic_lattice.h"

namespace bagnold::homogenization {
namespace {

// Node values are cell averages, so node sums are integrals and a periodic pattern averaged over
// whole periods is exactly uniform: what is left is rounding in sums of a few thousand terms.
constexpr double rounding = 1e-12;

const KernelShape shapes[] = {KernelShape::gaussian, KernelShape::lucy};

// A grid along y, in the x-y plane, and in space over the periodic cube [0, length)^3.
std::vector<CoarseGraining> grids(double length, std::size_t points, KernelShape shape, double width) {
  const auto axis = [&](int a) { return GridAxis{.axis = a, .lower = 0, .upper = length, .points = points}; };
  const CoarseGrainingKernel kernel(shape, width);
  return {{.grid = {.axes = {axis(1)}, .extent = length * length}, .kernel = kernel},
          {.grid = {.axes = {axis(0), axis(1)}, .extent = length}, .kernel = kernel},
          {.grid = {.axes = {axis(0), axis(1), axis(2)}, .extent = 1.0}, .kernel = kernel}};
}

std::string describe(const CoarseGraining& cg) {
  return std::to_string(cg.grid.axes.size()) + "D grid, " + std::string(cg.kernel.name()) + " kernel of width " +
         std::to_string(cg.kernel.width());
}

TEST(CoarseGraining, UniformLatticeGivesTheBulkValues) {
  // 6^3 spheres of mass 2 at unit spacing moving with U = 0.5 e_x, faster or slower by
  // delta = 0.2 in a checkerboard, pressed by contact forces of 3 N. Cells of two lattice spacings
  // hold whole periods of the pattern: rho = 2, V = U, sigma^k = rho delta^2 e_x e_x about the local
  // velocity and rho (U^2 + delta^2) e_x e_x about a fluid at rest, sigma^c = 3 I, for any kernel.
  const int cells = 6;
  test::CubicLattice lattice = test::cubic_lattice(cells, 1.0, 2.0, 3.0);
  for (std::size_t p = 0; p < lattice.particles.size(); ++p) {
    const std::size_t parity = (p / (cells * cells) + p / cells + p) % 2;
    lattice.particles[p].velocity = {parity == 0 ? 0.7 : 0.3, 0.0, 0.0};
  }
  Eigen::Matrix3d about_local = Eigen::Matrix3d::Zero(), about_rest = Eigen::Matrix3d::Zero();
  about_local(0, 0) = 2.0 * 0.2 * 0.2;
  about_rest(0, 0) = 2.0 * (0.25 + 0.04);
  for (const KernelShape shape : shapes)
    for (const double width : {0.4, 1.5})
      for (CoarseGraining cg : grids(cells, 3, shape, width)) {
        SCOPED_TRACE(describe(cg));
        const CoarseGrainedFields f = coarse_grain(lattice.particles, lattice.contacts, cg);
        cg.mean_flow = SimpleShearFlow{};
        const CoarseGrainedFields rest = coarse_grain(lattice.particles, lattice.contacts, cg);
        for (std::size_t k = 0; k < cg.grid.nodes(); ++k) {
          EXPECT_NEAR(f.density[k], 2.0, rounding);
          EXPECT_LT((f.velocity[k] - Eigen::Vector3d(0.5, 0, 0)).norm(), rounding);
          EXPECT_LT((f.kinetic_stress[k] - about_local).norm(), rounding);
          EXPECT_LT((rest.kinetic_stress[k] - about_rest).norm(), rounding);
          EXPECT_LT((f.contact_stress[k] - 3.0 * Eigen::Matrix3d::Identity()).norm(), rounding);
        }
      }
}

TEST(CoarseGraining, NodesAreNumberedFirstAxisFastest) {
  const std::vector<CoarseGraining> g = grids(4.0, 4, KernelShape::gaussian, 0.5);
  const CoarseGrainedFields plane = coarse_grain({}, {}, g[1]);
  EXPECT_EQ(plane.position[1], Eigen::Vector3d(1.5, 0.5, 0.0));
  EXPECT_EQ(plane.position[4], Eigen::Vector3d(0.5, 1.5, 0.0));
  EXPECT_EQ(g[1].grid.cell_volume(), 4.0);
  EXPECT_EQ(g[2].grid.node_position(1 + 4 * (2 + 4 * 3)), Eigen::Vector3d(1.5, 2.5, 3.5));
  EXPECT_EQ(g[2].grid.cell_volume(), 1.0);
}

TEST(CoarseGraining, RejectsGridsItCannotNumber) {
  CoarseGraining cg;
  cg.grid.axes = {{.axis = 1}, {.axis = 0}};
  EXPECT_THROW(coarse_grain_sample({}, {}, cg), std::invalid_argument);
  cg.grid.axes = {};
  EXPECT_THROW(coarse_grain_sample({}, {}, cg), std::invalid_argument);
  cg.grid.axes = {{.axis = 2, .points = 0}};
  EXPECT_THROW(coarse_grain_sample({}, {}, cg), std::invalid_argument);
}

// 400 particles at random in a periodic 4^3 box with random velocities and masses, and 300 random
// pairs with random forces, their contact points off the line of centres as between
// non-spherical bodies (x_j + branch_j = x_i + branch_i, x_i - x_j the nearest-image branch).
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
      c.branch_j = uniform(generator) * l + 0.3 * Vec3{uniform(generator) - 0.5, uniform(generator) - 0.5, 0.2};
      c.branch_i = c.branch_j - l;
      c.force = {uniform(generator) - 0.5, uniform(generator) - 0.5, uniform(generator) - 0.5};
    }
  }
};

struct Totals {
  double mass = 0.0;
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d kinetic = Eigen::Matrix3d::Zero(), contact = Eigen::Matrix3d::Zero();
};

// Node sums times the cell volume.
Totals integrals(const CoarseGrainedFields& f, const CoarseGrainingGrid& grid) {
  Totals t;
  for (std::size_t k = 0; k < grid.nodes(); ++k) {
    t.mass += grid.cell_volume() * f.density[k];
    t.momentum += grid.cell_volume() * f.momentum_density[k];
    t.kinetic += grid.cell_volume() * f.kinetic_stress[k];
    t.contact += grid.cell_volume() * f.contact_stress[k];
  }
  return t;
}

TEST(CoarseGraining, FieldsIntegrateToTheTotals) {
  // Over the periodic box, with or without Lees-Edwards images (these change the momentum near
  // the sheared boundary, not the mass, the virial or the fluctuations about the mean flow).
  const RandomSnapshot snapshot;
  const double volume = std::pow(RandomSnapshot::length, 3);
  const SimpleShearFlow flow{0.3, 2.0};
  Totals exact;
  for (const ParticleSample& p : snapshot.particles) {
    exact.mass += p.mass;
    exact.momentum += p.mass * to_eigen(p.velocity);
  }
  exact.kinetic = volume * kinetic_stress(snapshot.particles, volume, flow);
  exact.contact = volume * interaction_stress(snapshot.contacts, volume, InteractionKind::contact);
  for (const KernelShape shape : shapes)
    for (CoarseGraining cg : grids(RandomSnapshot::length, 16, shape, 0.3))
      for (const bool sheared : {false, true}) {
        SCOPED_TRACE(describe(cg) + (sheared ? ", Lees-Edwards images" : ""));
        cg.mean_flow = flow;
        if (sheared) cg.sheared_images = {1.3, flow.shear_rate * RandomSnapshot::length};
        const Totals t = integrals(coarse_grain(snapshot.particles, snapshot.contacts, cg), cg.grid);
        EXPECT_NEAR(t.mass, exact.mass, rounding * exact.mass);
        if (!sheared) EXPECT_LT((t.momentum - exact.momentum).norm(), rounding * exact.momentum.norm());
        EXPECT_LT((t.kinetic - exact.kinetic).norm(), rounding * exact.kinetic.norm());
        EXPECT_LT((t.contact - exact.contact).norm(), rounding * exact.contact.norm());
      }
}

TEST(CoarseGraining, TwoBodyContactIntegratesToItsLoveWeberTensor) {
  // Two bodies touching at a point off their line of centres (a rod's side on a sphere): the
  // contact stress spread along x_j -> x_c -> x_i integrates to f (x) (branch_j - branch_i) on
  // bounded grids that hold its support; the kinetic stress to sum m v' v'.
  std::vector<ParticleSample> bodies(2);
  bodies[0].position = {1.1, 0.2, -0.3};
  bodies[1].position = {0.4, -0.5, 0.1};
  bodies[0].velocity = {0.3, -0.2, 0.5};
  bodies[1].velocity = {-0.1, 0.4, 0.2};
  bodies[0].mass = 2.0;
  bodies[1].mass = 3.0;
  ContactSample c;
  c.i = 0;
  c.j = 1;
  c.point = {0.9, -0.1, 0.0};
  c.branch_i = c.point - bodies[0].position;
  c.branch_j = c.point - bodies[1].position;
  c.branch = bodies[0].position - bodies[1].position;
  c.force = {0.7, 1.9, -0.4};
  const std::vector<ContactSample> contacts{c};
  const Eigen::Matrix3d love_weber = to_eigen(c.force) * to_eigen(c.branch_j - c.branch_i).transpose();
  const SimpleShearFlow flow{0.5, 0.0};
  const Eigen::Matrix3d kinetic = kinetic_stress(bodies, 1.0, flow);
  for (const KernelShape shape : shapes)
    for (CoarseGraining cg : grids(4.0, 20, shape, 0.25)) {
      SCOPED_TRACE(describe(cg));
      for (GridAxis& a : cg.grid.axes) a = {.axis = a.axis, .lower = -2, .upper = 2, .points = 20, .periodic = false};
      cg.mean_flow = flow;
      const Totals t = integrals(coarse_grain(bodies, contacts, cg), cg.grid);
      EXPECT_LT((t.contact - love_weber).norm(), rounding * love_weber.norm());
      EXPECT_LT((t.kinetic - kinetic).norm(), rounding * kinetic.norm());
      EXPECT_NEAR(t.mass, 5.0, rounding);
    }
}

TEST(CoarseGraining, LegAlongAGridAxisMatchesTheClosedForm) {
  // A contact whose leg runs along x, on the x-y grid, deposits the product of its exact 1D line
  // integral along x and the kernel's cell average along y: the 1D grids' closed forms. The
  // quadrature, split at every kink the cut Gaussian's cell averages have (|x - edge| = 3w) and
  // Lucy's (also x = edge), meets them to 1e-13 of the largest node value (measured: 1.1e-14
  // Gaussian, 3.9e-15 Lucy); the same rules without the splits miss by 1.9e-5 and 2.6e-2.
  std::vector<ParticleSample> bodies(2);
  bodies[0].position = {2.9, 1.3, 0.5};
  bodies[1].position = {0.2, 1.3, 0.5};
  bodies[0].mass = bodies[1].mass = 1.0;
  ContactSample c;
  c.i = 0;
  c.j = 1;
  c.branch = c.branch_j = bodies[0].position - bodies[1].position;
  c.force = {1.0, 0.0, 0.0};
  const std::vector<ContactSample> contacts{c};
  for (const KernelShape shape : shapes) {
    const std::vector<CoarseGraining> cg = grids(RandomSnapshot::length, 24, shape, 0.3);
    SCOPED_TRACE(describe(cg[1]));
    CoarseGraining along_x = cg[0];
    along_x.grid.axes[0].axis = 0;
    const CoarseGrainedSample x = coarse_grain_sample(bodies, contacts, along_x);
    const CoarseGrainedSample y = coarse_grain_sample(bodies, contacts, cg[0]);
    const CoarseGrainedSample plane = coarse_grain_sample(bodies, contacts, cg[1]);
    // sigma_xx = f_x l_x I_x(k_x) A_y(k_y) / L_z on the plane; on the 1D grids over L^2 each.
    const double l = c.branch.x, area = RandomSnapshot::length * RandomSnapshot::length;
    double largest = 0.0, worst = 0.0;
    for (std::size_t kx = 0; kx < 24; ++kx)
      for (std::size_t ky = 0; ky < 24; ++ky) {
        const double expected = x.contact_stress[kx](0, 0) * y.contact_stress[ky](0, 0) * area * area /
                                (l * RandomSnapshot::length);
        largest = std::max(largest, std::abs(expected));
        worst = std::max(worst, std::abs(plane.contact_stress[kx + 24 * ky](0, 0) - expected));
      }
    EXPECT_LT(worst, 1e-13 * largest);
  }
}

TEST(CoarseGraining, ThreadsShareTheWorkAndRepeatBitwise) {
  // Blocks of particles and contacts deposit into their own node buffers, summed in block order:
  // a given thread count gives the same bits every time, and any count the one-thread fields up
  // to the rounding of the reordered sums.
  const RandomSnapshot snapshot;
  for (CoarseGraining cg : grids(RandomSnapshot::length, 12, KernelShape::gaussian, 0.3)) {
    SCOPED_TRACE(describe(cg));
    cg.sheared_images = {1.3, 0.4};
    const CoarseGrainedSample one = coarse_grain_sample(snapshot.particles, snapshot.contacts, cg);
    for (const int threads : {2, 3}) {
      cg.threads = threads;
      const CoarseGrainedSample a = coarse_grain_sample(snapshot.particles, snapshot.contacts, cg);
      const CoarseGrainedSample b = coarse_grain_sample(snapshot.particles, snapshot.contacts, cg);
      double largest = 0.0, worst = 0.0;
      for (std::size_t k = 0; k < cg.grid.nodes(); ++k) {
        EXPECT_EQ(a.density[k], b.density[k]);
        EXPECT_EQ(a.momentum_flux[k], b.momentum_flux[k]);
        EXPECT_EQ(a.contact_stress[k], b.contact_stress[k]);
        largest = std::max(largest, one.contact_stress[k].norm());
        worst = std::max({worst, std::abs(a.density[k] - one.density[k]),
                          (a.momentum_density[k] - one.momentum_density[k]).norm(),
                          (a.contact_stress[k] - one.contact_stress[k]).norm()});
      }
      EXPECT_LT(worst, rounding * largest);
    }
  }
}

TEST(CoarseGraining, ShearFlowOfALatticeIsLinearThroughTheLeesEdwardsImages) {
  // A 6^3 lattice in the mean flow u = gamma (y - 3) e_x, nodes on its planes: the momentum the
  // images across y = 0 and y = 6 bring moves faster or slower by gamma L_y, so V(y) = u(y) at
  // every node, and the kinetic stress about u vanishes.
  const int cells = 6;
  const double gamma = 0.8;
  test::CubicLattice lattice = test::cubic_lattice(cells, 1.0, 2.0, 0.0);
  const SimpleShearFlow flow{gamma, 3.0};
  for (ParticleSample& p : lattice.particles) p.velocity = flow.velocity(p.position);
  for (const KernelShape shape : shapes) {
    CoarseGraining cg = grids(cells, cells, shape, 1.2)[0];
    SCOPED_TRACE(describe(cg));
    cg.sheared_images = {0.37, gamma * cells};
    cg.mean_flow = flow;
    const CoarseGrainedFields f = coarse_grain(lattice.particles, {}, cg);
    for (std::size_t k = 0; k < cg.grid.nodes(); ++k) {
      EXPECT_LT((f.velocity[k] - Eigen::Vector3d(gamma * (f.position[k].y() - 3.0), 0, 0)).norm(), rounding);
      EXPECT_LT(f.kinetic_stress[k].norm(), rounding);
    }
  }
}

TEST(CoarseGraining, LeesEdwardsImagesAreTheShearedCopies) {
  // The same fields from the explicit copies of the snapshot one and two periods up and down
  // (shifted along x by the offset, faster along x by the velocity jump) on a grid not periodic in y.
  const RandomSnapshot snapshot;
  const double L = RandomSnapshot::length;
  const ShearedImages images{1.3, 0.9};
  std::vector<ParticleSample> copies;
  std::vector<ContactSample> copied_contacts;
  for (int m = -2; m <= 2; ++m) {
    const std::size_t first = copies.size();
    for (ParticleSample p : snapshot.particles) {
      p.position += Vec3{m * images.offset, m * L, 0.0};
      p.velocity.x += m * images.velocity;
      copies.push_back(p);
    }
    for (ContactSample c : snapshot.contacts) {
      c.i += first;
      c.j += first;
      copied_contacts.push_back(c);
    }
  }
  for (const KernelShape shape : shapes)
    for (const CoarseGraining& periodic : grids(L, 16, shape, 0.6)) {
      if (periodic.grid.axes.size() == 3) continue;  // 3D: the same images as in 2D, at 16x the cost
      SCOPED_TRACE(describe(periodic));
      CoarseGraining sheared = periodic, copied = periodic;
      sheared.sheared_images = images;
      for (GridAxis& a : copied.grid.axes) a.periodic = a.axis != 1;
      const CoarseGrainedSample a = coarse_grain_sample(snapshot.particles, snapshot.contacts, sheared);
      const CoarseGrainedSample b = coarse_grain_sample(copies, copied_contacts, copied);
      double worst = 0.0;
      for (std::size_t k = 0; k < periodic.grid.nodes(); ++k)
        worst = std::max({worst, std::abs(a.density[k] - b.density[k]),
                          (a.momentum_density[k] - b.momentum_density[k]).norm(),
                          (a.momentum_flux[k] - b.momentum_flux[k]).norm(),
                          (a.contact_stress[k] - b.contact_stress[k]).norm()});
      EXPECT_LT(worst, rounding);
    }
}

TEST(CoarseGraining, ContactStressDivergenceBalancesTheContactForces) {
  // Momentum balance of the line-integral definition: -div sigma^c equals the coarse-grained
  // density of the contact forces on the particles, b(r) = sum_p F_p phi(r - r_p), node by node
  // (cell averages commute with derivatives). b is the momentum density of the particles given
  // unit mass and velocity F_p. Each derivative is the fourth-order central difference over
  // +-delta, +-2 delta (grids shifted along the axis). On the 1D grid the line integrals are
  // closed forms; on 2D and 3D grids Gauss-Legendre sums over the leg's smooth pieces, which
  // leave ~1e-13 (LegAlongAGridAxisMatchesTheClosedForm), so what the check sees is its own
  // floor. Lucy's fields are smooth in the shift: delta = 1e-3 w, measured 2.6e-12 (1D),
  // 1.4e-11 (2D), 1.5e-11 (3D) of the largest force density, rounding (it grows like 1/delta).
  // The cut Gaussian's fields have kinks wherever a particle sits 3w from a cell edge, and a
  // stencil that straddles one fails (at delta = 1e-3 w: 2e-9 even on the exact 1D grid, 1.6e-7
  // on the 3D one), so delta = 1e-5 w, where rounding leaves 2.0e-10 (1D), 8.7e-10 (2D),
  // 1.6e-9 (3D). Before the legs were split at the kinks the Gaussian balanced to 8.2e-4 only.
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
  for (const KernelShape shape : shapes)
    for (const CoarseGraining& cg : grids(RandomSnapshot::length, 12, shape, 0.3)) {
      SCOPED_TRACE(describe(cg));
      const bool lucy = shape == KernelShape::lucy;
      const double delta = (lucy ? 1e-3 : 1e-5) * cg.kernel.width();
      std::vector<Eigen::Vector3d> divergence(cg.grid.nodes(), Eigen::Vector3d::Zero());
      for (std::size_t a = 0; a < cg.grid.axes.size(); ++a) {
        const auto shifted = [&](double by) {
          CoarseGraining moved = cg;
          moved.grid.axes[a].lower += by;
          moved.grid.axes[a].upper += by;
          return coarse_grain_sample(snapshot.particles, snapshot.contacts, moved);
        };
        const CoarseGrainedSample up2 = shifted(2 * delta), up = shifted(delta), down = shifted(-delta),
                                  down2 = shifted(-2 * delta);
        const int axis = cg.grid.axes[a].axis;
        for (std::size_t k = 0; k < cg.grid.nodes(); ++k)
          divergence[k] += (8 * (up.contact_stress[k].col(axis) - down.contact_stress[k].col(axis)) -
                            (up2.contact_stress[k].col(axis) - down2.contact_stress[k].col(axis))) /
                           (12 * delta);
      }
      const CoarseGrainedSample force_density = coarse_grain_sample(forces, {}, cg);
      double largest = 0.0, worst = 0.0;
      for (std::size_t k = 0; k < cg.grid.nodes(); ++k) {
        worst = std::max(worst, (divergence[k] + force_density.momentum_density[k]).norm());
        largest = std::max(largest, force_density.momentum_density[k].norm());
      }
      EXPECT_LT(worst, (lucy ? 5e-11 : 5e-9) * largest);
    }
}

}  // namespace
}  // namespace bagnold::homogenization
