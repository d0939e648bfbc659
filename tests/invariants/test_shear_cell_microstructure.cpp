// The microstructure a shear-cell run records. (1) Contacts sampled by re-evaluating the
// neighbour list (engine_contact_samples.h) carry exactly the forces the step applies: for sheared
// frictional spheres and spherocylinders their stress equals the pair loop's virial to round-off,
// and sampling changes nothing in the run. (2) A small sheared sphere run and a small
// spherocylinder run write every microstructure dataset to results.h5 with values inside their
// mathematical bounds: 0 <= Z <= 12 for spheres (the kissing number), rattler fraction in [0, 1],
// fabric traces 1, a_c = 2 |<exp(2 i theta)>| <= 2, polar and orientation densities integrating to
// 1, g >= 0, S in [0, 1] and a unit director for rods. Contact samples gathered on 3 threads are
// those of 1 thread, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "../support/hdf5_reading.h"
#include "bagnold/dem/contact/presets.h"
#include "bagnold/dem/packing.h"
#include "bagnold/dem/rigid/rigid_body_simulation.h"
#include "bagnold/dem/rigid/rigid_packing.h"
#include "bagnold/dem/sphere_simulation.h"
#include "bagnold/dem/time_step.h"
#include "bagnold/homogenization/engine_contact_samples.h"
#include "bagnold/homogenization/snapshot_stress.h"
#include "shear_cell.h"
#include "shear_cell_output.h"

namespace {

using namespace bagnold;
namespace hom = bagnold::homogenization;

constexpr double diameter = 1e-3, shear_rate = 200.0;

// A frictional, damped Hertz law (mu = 0.5, e = 0.7): tangential history and velocity-dependent
// forces, which a sampler that saw other velocities or an advanced spring would get wrong.
dem::contact::PresetLaw frictional_law() {
  dem::contact::Material m;
  m.friction = 0.5;
  m.restitution = 0.7;
  return dem::contact::make_contact_law(dem::contact::NormalModel::hertz, m, 0.0);
}

// 1/50 of the Hertz contact time at the shear speed across a diameter, on the given m* and R*.
double time_step(double m_eff, double r_eff) {
  return 0.02 * dem::hertz_contact_time(m_eff, r_eff, dem::contact::effective_modulus(dem::contact::Material{}),
                                        shear_rate * diameter);
}

bool same_bits(const std::vector<dem::Vec3>& a, const std::vector<dem::Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(dem::Vec3)) == 0;
}

// Shears `sim` and a copy side by side until a step has at least `enough` contacts (sampled every
// 10th step and thrown away before that), and returns the contacts sampled at that step. The copy
// steps without sampling and must stay bitwise equal.
template <class Simulation, class Sampler>
std::vector<hom::ContactSample> sheared_contacts(Simulation& sim, std::size_t enough, Sampler sample) {
  Simulation unsampled = sim;
  std::vector<hom::ContactSample> contacts;
  for (int k = 1; k <= 50000 && contacts.size() < enough; ++k) {
    const bool sampling = k % 10 == 0;
    unsampled.step(sampling);
    if (sampling)
      sim.step(true, [&](const Simulation& s) { contacts = sample(s); });
    else
      sim.step();
  }
  EXPECT_TRUE(same_bits(sim.particles().position, unsampled.particles().position));
  EXPECT_TRUE(same_bits(sim.particles().velocity, unsampled.particles().velocity));
  EXPECT_EQ(sim.neighbors().history(), unsampled.neighbors().history());
  return contacts;
}

// Sampling on 3 threads gives the samples of 1 thread, in the same order, bit for bit.
void expect_same_samples(const std::vector<hom::ContactSample>& one, const std::vector<hom::ContactSample>& three) {
  ASSERT_EQ(one.size(), three.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    EXPECT_EQ(one[k].i, three[k].i);
    EXPECT_EQ(one[k].j, three[k].j);
    const dem::Vec3 a[] = {one[k].point, one[k].normal, one[k].force, one[k].branch_i, one[k].branch_j, one[k].branch};
    const dem::Vec3 b[] = {three[k].point, three[k].normal, three[k].force, three[k].branch_i, three[k].branch_j,
                           three[k].branch};
    EXPECT_EQ(std::memcmp(a, b, sizeof a), 0) << "sample " << k;
  }
}

// The samples' stress equals the virial of the step's pair loop, component by component, to
// round-off of the largest component; and some contacts slide or stick with a tangential force.
void expect_virial(const std::vector<hom::ContactSample>& contacts, const dem::ContactSums& sums) {
  EXPECT_EQ(contacts.size(), sums.contacts);
  const Eigen::Matrix3d stress = hom::interaction_stress(contacts, 1.0, hom::InteractionKind::contact);
  double scale = 0.0;
  for (const auto& row : sums.virial.a)
    for (double v : row) scale = std::max(scale, std::abs(v));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(stress(i, j), sums.virial.a[i][j], 1e-12 * scale) << i << j;
  std::size_t tangential = 0;
  for (const hom::ContactSample& c : contacts)
    if (dem::norm(c.force - dem::dot(c.force, c.normal) * c.normal) > 1e-6 * dem::norm(c.force)) ++tangential;
  EXPECT_GT(tangential, contacts.size() / 2);
}

TEST(ContactSamples, SpheresCarryTheForcesOfTheStep) {
  dem::PackingRequest q;
  q.number = 300;
  q.diameter = diameter;
  q.solid_fraction = 0.58;
  dem::Packing packing = dem::generate_packing(q);
  for (std::size_t k = 0; k < packing.particles.size(); ++k)
    packing.particles.velocity[k].x = shear_rate * (packing.particles.position[k].y - 0.5 * packing.box_lengths.y);
  const double m = packing.particles.mass[0];
  std::visit(
      [&](const auto& law) {
        dem::SphereSimulation sim(packing.particles, dem::LeesEdwardsBox(packing.box_lengths, shear_rate), law,
                                  time_step(0.5 * m, 0.25 * diameter), 0.2 * diameter, 2);
        const auto contacts = sheared_contacts(sim, 200, [](const auto& s) {
          auto one = hom::sphere_contact_samples(s.particles(), s.box(), s.neighbors(), s.law(), s.time_step(), 1);
          expect_same_samples(
              one, hom::sphere_contact_samples(s.particles(), s.box(), s.neighbors(), s.law(), s.time_step(), 3));
          return one;
        });
        expect_virial(contacts, sim.contact_sums());
      },
      frictional_law());
}

TEST(ContactSamples, SpherocylindersCarryTheForcesOfTheStep) {
  const auto shape = dem::SpherocylinderBody::from_equivalent_diameter(diameter, 2.0);
  dem::RigidPackingRequest q;
  q.number = 200;
  q.solid_fraction = 0.3;
  dem::RigidPacking packing = dem::generate_rigid_packing(shape, q);
  dem::RigidBodyStore& bodies = packing.bodies;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    bodies.bodies.velocity[k].x = shear_rate * (bodies.bodies.position[k].y - 0.5 * packing.box_lengths.y);
    bodies.set_angular_velocity(k, {0.0, 0.0, -0.5 * shear_rate});
  }
  std::visit(
      [&](const auto& law) {
        dem::RigidBodySimulation sim(bodies, shape, dem::LeesEdwardsBox(packing.box_lengths, shear_rate), law,
                                     time_step(0.1 * q.density * shape.volume(), shape.radius), 0.2 * diameter, 2);
        const auto contacts = sheared_contacts(sim, 20, [](const auto& s) {
          auto one = hom::rigid_contact_samples(s.state(), s.shape(), s.box(), s.neighbors(), s.law(), s.time_step(), 1);
          expect_same_samples(
              one, hom::rigid_contact_samples(s.state(), s.shape(), s.box(), s.neighbors(), s.law(), s.time_step(), 3));
          return one;
        });
        expect_virial(contacts, sim.contact_sums());
        // The contact point lies between the centres' reach: |branch_i| <= the bounding radius.
        for (const hom::ContactSample& c : contacts) EXPECT_LE(dem::norm(c.branch_i), shape.bounding_radius());
      },
      frictional_law());
}

// ---- a run's results.h5 ----

app::ShearCellSettings small_run(app::ParticleShape shape) {
  app::ShearCellSettings s;
  s.shape = shape;
  s.aspect_ratio = shape == app::ParticleShape::sphere ? 1.0 : 2.0;
  const bool sphere = shape == app::ParticleShape::sphere;
  s.number = sphere ? 200 : 100;
  s.solid_fraction = sphere ? 0.55 : 0.3;
  s.max_strain = sphere ? 2.0 : 1.0;
  s.sample_strain = sphere ? 0.01 : 0.005;  // 200 samples, enough for MSER-5 to judge the transient
  s.min_steady_strain = 0.5;
  s.target_relative_error = 0.001;  // runs to max_strain
  s.time_step_factor = 0.04;
  s.threads = 2;
  return s;
}

struct WrittenRun {
  app::ShearCellResult result;
  test::TemporaryFile file{".h5"};
  hid_t h5 = -1;
  explicit WrittenRun(const app::ShearCellSettings& s) : result(app::run_shear_cell(s)) {
    app::write_shear_cell_results(file.path.string(), result, {});
    h5 = H5Fopen(file.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  }
  ~WrittenRun() { H5Fclose(h5); }
  double scalar(const std::string& path) const { return test::read_doubles(h5, path).at(0); }
  std::vector<double> values(const std::string& path) const { return test::read_doubles(h5, path); }
};

// Checks shared by every shape; returns nothing, fails in place.
void expect_sane_microstructure(const WrittenRun& run) {
  const double z = run.scalar("/summary/coordination_number");
  EXPECT_GT(z, 0.0);
  EXPECT_GE(run.scalar("/summary/coordination_number_stderr"), 0.0);
  EXPECT_EQ(test::read_text_attribute(run.h5, "/summary/coordination_number", "unit"), "1");
  const double rattlers = run.scalar("/summary/rattler_fraction");
  EXPECT_GE(rattlers, 0.0);
  EXPECT_LE(rattlers, 1.0);
  for (const char* fabric : {"/summary/fabric", "/summary/branch_fabric"}) {
    const std::vector<double> f = run.values(fabric);
    ASSERT_EQ(f.size(), 9u);
    EXPECT_NEAR(f[0] + f[4] + f[8], 1.0, 1e-12) << fabric;
    EXPECT_EQ(run.values(std::string(fabric) + "_stderr").size(), 9u);
  }
  const std::vector<double> a = run.values("/summary/anisotropies"), da = run.values("/summary/anisotropy_directions");
  ASSERT_EQ(a.size(), 5u);
  EXPECT_LE(a[0], 2.0);  // a_c = 2 |<exp(2 i theta)>|
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_GE(a[k], 0.0);
    EXPECT_LT(a[k], 2.0) << k;
    EXPECT_GE(da[k], -0.5 * std::numbers::pi);
    EXPECT_LT(da[k], 0.5 * std::numbers::pi);
  }
  EXPECT_EQ(run.values("/summary/anisotropies_stderr").size(), 5u);
  EXPECT_GT(run.scalar("/summary/granular_temperature"), 0.0);
  EXPECT_GT(run.scalar("/summary/rotational_temperature"), 0.0);
  const std::vector<double> window = run.values("/summary/averaging_window");
  EXPECT_EQ(window[1], double(run.result.series.strain.size()));
  EXPECT_EQ(window[0], double(run.result.first_steady_sample));
  EXPECT_GT(test::read_text_attribute(run.h5, "/summary/coordination_number", "definition").size(), 10u);

  // Polar distribution of the contact normals: a density over [0, pi).
  const std::vector<double> density = run.values("/distributions/contacts/contact_density");
  double integral = 0.0;
  for (const double p : density) integral += p * std::numbers::pi / double(density.size());
  EXPECT_NEAR(integral, 1.0, 1e-12);
  const std::vector<double> normal_force = run.values("/distributions/contacts/mean_normal_force");
  ASSERT_EQ(normal_force.size(), density.size());
  double mean_normal_force = 0.0;  // repulsive contacts: f_n >= 0 in every bin, > 0 on average
  for (std::size_t k = 0; k < density.size(); ++k) {
    EXPECT_GE(normal_force[k], 0.0);
    mean_normal_force += density[k] * normal_force[k];
  }
  EXPECT_GT(mean_normal_force, 0.0);
  // Homogeneous shear: the window-averaged profile follows the imposed rate (a run this short still
  // carries noise of a few per cent of gamma L_y per bin).
  const double fitted = run.result.microstructure.velocity_profile.fitted_shear_rate;
  EXPECT_NEAR(fitted, run.result.shear_rate, 0.2 * run.result.shear_rate);
  EXPECT_EQ(run.values("/distributions/velocity_profile/y").size(), app::velocity_profile_bins);
  EXPECT_EQ(run.values("/summary/shear_banded").size(), 1u);
  for (const double g : run.values("/distributions/radial/g")) EXPECT_GE(g, 0.0);
}

TEST(ShearCellMicrostructure, SphereRunWritesEveryDataset) {
  const WrittenRun run(small_run(app::ParticleShape::sphere));
  expect_sane_microstructure(run);
  EXPECT_LE(run.scalar("/summary/coordination_number"), 12.0);
  EXPECT_TRUE(std::isnan(run.scalar("/summary/order_parameter")));  // a sphere has no axis
  EXPECT_EQ(run.scalar("/summary/A_eff"), 1.0);
  // Dense spheres pile up at contact: g there well above the ideal gas's 1.
  EXPECT_GT(run.scalar("/summary/contact_radial_distribution"), 1.0);
  ::testing::Test::RecordProperty("coordination_number", std::to_string(run.scalar("/summary/coordination_number")));
  ::testing::Test::RecordProperty("a_c", std::to_string(run.values("/summary/anisotropies")[0]));
}

TEST(ShearCellMicrostructure, SpherocylinderRunWritesEveryDataset) {
  const WrittenRun run(small_run(app::ParticleShape::spherocylinder));
  expect_sane_microstructure(run);
  const double s = run.scalar("/summary/order_parameter");
  EXPECT_GT(s, 0.0);
  EXPECT_LE(s, 1.0);
  const std::vector<double> director = run.values("/summary/director");
  EXPECT_NEAR(director[0] * director[0] + director[1] * director[1] + director[2] * director[2], 1.0, 1e-12);
  EXPECT_GT(run.scalar("/summary/A_eff"), 1.0);  // rods cast a larger shadow than the equal-volume sphere
  EXPECT_TRUE(std::isnan(run.scalar("/summary/contact_radial_distribution")));
  for (const char* d : {"flow_plane_angle", "flow_polar_angle"}) {
    const std::vector<double> angle = run.values(std::string("/distributions/orientation/") + d + "/angle");
    const std::vector<double> density = run.values(std::string("/distributions/orientation/") + d + "/density");
    double integral = 0.0;
    for (const double p : density) integral += p * (angle[1] - angle[0]);
    EXPECT_NEAR(integral, 1.0, 1e-12) << d;
  }
  EXPECT_EQ(run.values("/timeseries/order_parameter").size(), run.result.series.strain.size());
}

}  // namespace
