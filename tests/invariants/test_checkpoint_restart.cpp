// Checkpoint and restart: a shear-cell run taken out at a checkpoint, written to checkpoint.h5,
// read back and resumed in a fresh simulation continues bitwise as the uninterrupted run (positions,
// velocities, spins, forces, contact history, time series, averages and the microstructure, whose
// averages take in the samples before the checkpoint), for frictional spheres
// under the pressure servo and for cylinders (whose contact history also carries the narrow
// phase's tracked direction; at one thread, as rods are slow), the spheres at two threads; and for
// cylinders of a size spread, whose scales the checkpoint keeps.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <vector>

#include "checkpoint.h"
#include "shear_cell.h"
#include "shear_cell_state.h"

namespace {

using namespace bagnold::app;

ShearCellSettings small_cell(ParticleShape shape) {
  ShearCellSettings s;
  s.shape = shape;
  s.aspect_ratio = shape == ParticleShape::sphere ? 1.0 : 2.0;
  s.number = 200;
  s.solid_fraction = 0.3;
  s.control = ShearControl::fixed_pressure;
  s.pressure = 500;
  s.max_strain = 0.4;
  s.min_steady_strain = 0.1;
  s.time_step_factor = 0.04;
  s.threads = 2;
  s.checkpoint_interval_steps = 200;
  if (shape != ParticleShape::sphere) {
    s.max_strain = 0.15;
    s.min_steady_strain = 0.05;
    s.threads = 1;
    s.checkpoint_interval_steps = 100;
  }
  return s;
}

struct Recorded {
  std::vector<ShearCellState> checkpoints;
  ShearCellState last_snapshot;  // the end of the run
};

ShearCellResult run(const ShearCellSettings& s, Recorded& out, const ShearCellState* resume = nullptr) {
  ShearCellHooks hooks;
  hooks.checkpoint = [&](const ShearCellState& st) { out.checkpoints.push_back(st); };
  hooks.snapshot = [&](const ShearCellState& st) { out.last_snapshot = st; };
  return run_shear_cell(s, hooks, resume);
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// NaN included (the orientation statistics of spheres, g at contact of rods).
bool bitwise_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_microstructure(const ShearCellMicrostructure& a, const ShearCellMicrostructure& b) {
  EXPECT_EQ(a.summary.first_steady_snapshot, b.summary.first_steady_snapshot);
  EXPECT_EQ(a.summary.snapshots, b.summary.snapshots);
  EXPECT_TRUE(bitwise_equal(a.summary.coordination_number.mean, b.summary.coordination_number.mean));
  EXPECT_TRUE(bitwise_equal(a.summary.rattler_fraction.standard_error, b.summary.rattler_fraction.standard_error));
  EXPECT_TRUE(bitwise_equal(a.summary.order_parameter.mean, b.summary.order_parameter.mean));
  EXPECT_TRUE(bitwise_equal(a.summary.contact_fabric.mean(0, 1), b.summary.contact_fabric.mean(0, 1)));
  for (std::size_t k = 0; k < a.summary.anisotropies.size(); ++k)
    EXPECT_TRUE(bitwise_equal(a.summary.anisotropies[k].magnitude.mean, b.summary.anisotropies[k].magnitude.mean));
  EXPECT_TRUE(bitwise_equal(a.rotational_temperature.mean, b.rotational_temperature.mean));
  EXPECT_TRUE(bitwise_equal(a.contact_radial_distribution.mean, b.contact_radial_distribution.mean));
  EXPECT_TRUE(bitwise_equal(a.contacts.contact_density, b.contacts.contact_density));
  EXPECT_TRUE(bitwise_equal(a.contacts.mean_tangential_force, b.contacts.mean_tangential_force));
  EXPECT_TRUE(bitwise_equal(a.velocity_profile.mean_velocity_x, b.velocity_profile.mean_velocity_x));
  EXPECT_TRUE(bitwise_equal(a.radial_distribution.g, b.radial_distribution.g));
  EXPECT_TRUE(bitwise_equal(a.flow_plane_angle.density, b.flow_plane_angle.density));
  EXPECT_TRUE(bitwise_equal(a.flow_polar_angle.density, b.flow_polar_angle.density));
}

void expect_same_particles(const ShearCellState& a, const ShearCellState& b) {
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_TRUE(bitwise_equal(a.particles.position, b.particles.position));
  EXPECT_TRUE(bitwise_equal(a.particles.velocity, b.particles.velocity));
  EXPECT_TRUE(bitwise_equal(a.particles.angular_velocity, b.particles.angular_velocity));
  EXPECT_TRUE(bitwise_equal(a.particles.force, b.particles.force));
  EXPECT_TRUE(bitwise_equal(a.particles.torque, b.particles.torque));
  EXPECT_TRUE(bitwise_equal(a.particles.tag, b.particles.tag));
  EXPECT_TRUE(bitwise_equal(a.orientation, b.orientation));
  EXPECT_TRUE(bitwise_equal(a.angular_momentum, b.angular_momentum));
  EXPECT_TRUE(bitwise_equal(a.scale, b.scale));
  EXPECT_EQ(a.box_lengths.y, b.box_lengths.y);
  EXPECT_EQ(a.box_offset, b.box_offset);
}

void expect_resume_is_bitwise(ParticleShape shape, double size_spread = 0.0) {
  ShearCellSettings s = small_cell(shape);
  s.size_spread = size_spread;
  Recorded straight;
  const ShearCellResult r0 = run(s, straight);
  ASSERT_GE(straight.checkpoints.size(), 3u);
  EXPECT_EQ(straight.checkpoints[1].scale.size(), size_spread > 0.0 ? s.number : 0u);

  // Resume from the second checkpoint, through the file.
  const ShearCellState& middle = straight.checkpoints[1];
  const bool has_history = std::any_of(middle.neighbors.history.begin(), middle.neighbors.history.end(),
                                       [](double h) { return h != 0.0; });
  EXPECT_TRUE(has_history) << "a frictional run should carry tangential history at the checkpoint";
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("bagnold_checkpoint_test_" + std::to_string(::getpid()) + ".h5");
  Provenance prov;
  prov.parameters = "set Seed = 1\n";
  prov.start_time = "2026-01-01T00:00:00Z";
  write_checkpoint(file, middle, prov);
  const Checkpoint loaded = read_checkpoint(file);
  std::filesystem::remove(file);
  EXPECT_EQ(loaded.parameters, prov.parameters);
  EXPECT_EQ(loaded.start_time, prov.start_time);
  EXPECT_TRUE(bitwise_equal(loaded.state.neighbors.history, middle.neighbors.history));
  EXPECT_TRUE(bitwise_equal(loaded.state.scale, middle.scale));
  const MicrostructureRecords &saved = middle.microstructure, &read = loaded.state.microstructure;
  ASSERT_EQ(read.snapshots.size(), saved.snapshots.size());
  EXPECT_EQ(read.snapshots.back().oriented_particles, saved.snapshots.back().oriented_particles);
  EXPECT_TRUE(bitwise_equal(read.snapshots.back().harmonics.contact_moment.imag(),
                            saved.snapshots.back().harmonics.contact_moment.imag()));
  EXPECT_TRUE(bitwise_equal(read.rotational_temperature, saved.rotational_temperature));
  EXPECT_TRUE(bitwise_equal(read.radial_g.back(), saved.radial_g.back()));
  EXPECT_TRUE(bitwise_equal(read.polar.back().normal_force, saved.polar.back().normal_force));

  Recorded resumed;
  const ShearCellResult r1 = run(s, resumed, &loaded.state);
  EXPECT_GT(r1.neighbor_builds, middle.neighbors.builds) << "the resumed part should rebuild the list";
  expect_same_particles(straight.last_snapshot, resumed.last_snapshot);
  // Same checkpoint steps after the resume, with the same lists and histories.
  ASSERT_EQ(resumed.checkpoints.size(), straight.checkpoints.size() - 2);
  const ShearCellState &a = straight.checkpoints.back(), &b = resumed.checkpoints.back();
  expect_same_particles(a, b);
  EXPECT_TRUE(bitwise_equal(a.neighbors.row_begin, b.neighbors.row_begin));
  EXPECT_TRUE(bitwise_equal(a.neighbors.neighbor, b.neighbors.neighbor));
  EXPECT_TRUE(bitwise_equal(a.neighbors.history, b.neighbors.history));
  EXPECT_TRUE(bitwise_equal(a.neighbors.displacement, b.neighbors.displacement));
  EXPECT_EQ(a.neighbors.builds, b.neighbors.builds);

  EXPECT_TRUE(bitwise_equal(r0.series.pressure, r1.series.pressure));
  EXPECT_TRUE(bitwise_equal(r0.series.shear_stress, r1.series.shear_stress));
  EXPECT_TRUE(bitwise_equal(r0.series.box_height, r1.series.box_height));
  EXPECT_TRUE(bitwise_equal(r0.series.order_parameter, r1.series.order_parameter));
  EXPECT_TRUE(bitwise_equal(r0.series.rotational_temperature, r1.series.rotational_temperature));
  EXPECT_TRUE(bitwise_equal(r0.series.rattler_fraction, r1.series.rattler_fraction));
  expect_same_microstructure(r0.microstructure, r1.microstructure);
  EXPECT_EQ(r0.steps, r1.steps);
  EXPECT_EQ(r0.neighbor_builds, r1.neighbor_builds);
  EXPECT_EQ(r0.pressure.mean, r1.pressure.mean);
  EXPECT_EQ(r0.pressure.standard_error, r1.pressure.standard_error);
  EXPECT_EQ(r0.friction_coefficient.mean, r1.friction_coefficient.mean);
  EXPECT_EQ(r0.stress.a[0][1], r1.stress.a[0][1]);
  EXPECT_EQ(r0.max_overlap, r1.max_overlap);
  EXPECT_EQ(r0.time_step, r1.time_step);
}

TEST(CheckpointRestart, FrictionalSpheresUnderThePressureServoResumeBitwise) {
  expect_resume_is_bitwise(ParticleShape::sphere);
}

TEST(CheckpointRestart, CylindersResumeBitwise) { expect_resume_is_bitwise(ParticleShape::cylinder); }

// Superquadrics warm-start their midway point, and the capsule candidates decide which pairs refresh
// it: the checkpoint keeps the candidates, so the resumed run refreshes the same ones.
TEST(CheckpointRestart, SuperquadricsResumeBitwise) { expect_resume_is_bitwise(ParticleShape::superquadric); }

// Cylinders of sizes d (1 +- 0.2): each body the shape scaled, the scales kept by the checkpoint.
TEST(CheckpointRestart, SizedCylindersResumeBitwise) { expect_resume_is_bitwise(ParticleShape::cylinder, 0.2); }

TEST(CheckpointRestart, ResumingSpheresAsRodsIsRefused) {
  Recorded straight;
  ShearCellSettings s = small_cell(ParticleShape::sphere);
  s.max_strain = 0.1;
  s.min_steady_strain = 0.05;
  run(s, straight);
  ASSERT_FALSE(straight.checkpoints.empty());
  Recorded other;
  EXPECT_THROW(run(small_cell(ParticleShape::cylinder), other, &straight.checkpoints[0]), std::invalid_argument);
}

}  // namespace
