// One snapshot's microstructure, and its steady-state average over a synthetic run.
#include "bagnold/homogenization/microstructure_summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "../support/cubic_lattice.h"

namespace bagnold::homogenization {
namespace {

TEST(MicrostructureSummary, LatticeSnapshot) {
  // Spheres on a cubic lattice: A_eff = 1, Z = 6, isotropic fabric, and no orientation (a
  // sphere's axis is arbitrary).
  test::CubicLattice lattice = test::cubic_lattice(3, 1.0, 1.0, 1.0);
  const MicrostructureSnapshot s = measure_microstructure(lattice.particles, lattice.contacts, frictional_rattler_threshold);
  EXPECT_EQ(s.oriented_particles, 0u);
  EXPECT_EQ(s.order.order_parameter, 0.0);
  EXPECT_NEAR(s.effective_projected_area, 1.0, 1e-14);
  EXPECT_EQ(s.coordination.mean_contacts, 6.0);
  EXPECT_LT((s.contact_fabric - Eigen::Matrix3d::Identity() / 3).norm(), 1e-15);
  EXPECT_LT(s.anisotropies.contact.magnitude, 1e-15);
  // The same sites holding rods, axes all along z: S = 1.
  for (ParticleSample& p : lattice.particles) {
    p.shape = ShapeKind::spherocylinder;
    p.diameter = 0.5;
    p.length = 1.0;
  }
  const MicrostructureSnapshot rods = measure_microstructure(lattice.particles, lattice.contacts, frictional_rattler_threshold);
  EXPECT_EQ(rods.oriented_particles, lattice.particles.size());
  EXPECT_NEAR(rods.order.order_parameter, 1.0, 1e-14);
}

TEST(MicrostructureSummary, AveragesTheSteadyPartWithBlockingErrors) {
  // 1000 snapshots: S relaxes from 0.9 to 0.5 over the first ~100 (time constant 20) and then
  // fluctuates with white noise 0.01; Z carries white noise 0.05 about 6; the fabric is constant.
  std::mt19937_64 generator(21);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<MicrostructureSnapshot> series(1000);
  for (std::size_t k = 0; k < series.size(); ++k) {
    series[k].oriented_particles = 100;
    series[k].order.order_parameter = 0.5 + 0.4 * std::exp(-double(k) / 20.0) + 0.01 * gauss(generator);
    series[k].coordination.mean_contacts = 6.0 + 0.05 * gauss(generator);
    series[k].contacts = double(300 + k % 7);  // pooled with these weights, the constant fabric stays exact
    series[k].contact_fabric = Eigen::Vector3d(0.5, 0.3, 0.2).asDiagonal();
    series[k].order.order_tensor = Eigen::Vector3d(0.5, -0.2, -0.3).asDiagonal();
  }
  const MicrostructureSummary m = summarize_microstructure(series, detect_microstructure_steady_state(series));
  EXPECT_TRUE(m.steady);
  // The transient (0.4 exp(-k/20) above the noise 0.01 until k ~ 75) is cut, not much more.
  EXPECT_GT(m.first_steady_snapshot, 40u);
  EXPECT_LT(m.first_steady_snapshot, 200u);
  const double n = double(m.snapshots - m.first_steady_snapshot);
  EXPECT_NEAR(m.order_parameter.mean, 0.5, 4 * 0.01 / std::sqrt(n));
  // White noise: standard error sigma / sqrt(n) and every snapshot independent, within the
  // blocking estimate's own uncertainty (a few tens of per cent at the plateau level).
  EXPECT_NEAR(m.coordination_number.standard_error, 0.05 / std::sqrt(n), 0.3 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(m.coordination_number.effective_samples, n, 0.5 * n);
  EXPECT_LT((m.contact_fabric.mean - Eigen::Matrix3d(Eigen::Vector3d(0.5, 0.3, 0.2).asDiagonal())).norm(), 1e-15);
  EXPECT_EQ(m.contact_fabric.standard_error.norm(), 0.0);
  EXPECT_NEAR(std::abs(m.director.x()), 1.0, 1e-15);
}

}  // namespace
}  // namespace bagnold::homogenization
