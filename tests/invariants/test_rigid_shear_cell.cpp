// Smoke runs of rigid rods in the shear cell (200 bodies, aspect ratio 2, nu = 0.3, e = 0.95,
// mu = 0.5, 3 strain units) beside spheres at the same solid fraction: the runs finish, the pressure
// and shear stress are positive, the collisional stress from the centre-to-contact-point branch
// vectors dominates at this density, and the normalised shear stress -sigma_xy / (rho d_eq^2
// gamma^2) is of the order of the spheres' (the review's Figs 4-5 put rods of AR 2 within a factor of
// a few of spheres at nu = 0.3; the numbers are recorded).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "shear_cell.h"

namespace {

using namespace bagnold;

app::ShearCellSettings smoke_cell(app::ParticleShape shape) {
  app::ShearCellSettings s;
  s.shape = shape;
  s.aspect_ratio = shape == app::ParticleShape::sphere ? 1.0 : 2.0;
  s.number = 200;
  s.solid_fraction = 0.3;
  s.max_strain = 3;
  s.min_steady_strain = 1;
  s.target_relative_error = 0.01;
  s.threads = 2;
  return s;
}

double sphere_normalized_shear_stress() {
  static const double value = app::run_shear_cell(smoke_cell(app::ParticleShape::sphere)).normalized_shear_stress.mean;
  return value;
}

void expect_plausible_rod_shear(app::ParticleShape shape, const char* name) {
  const app::ShearCellResult r = app::run_shear_cell(smoke_cell(shape));
  const double spheres = sphere_normalized_shear_stress();
  ::testing::Test::RecordProperty(std::string(name) + "_normalized_shear_stress", std::to_string(r.normalized_shear_stress.mean));
  ::testing::Test::RecordProperty("sphere_normalized_shear_stress", std::to_string(spheres));
  ::testing::Test::RecordProperty(std::string(name) + "_particle_steps_per_second", std::to_string(r.particle_steps_per_second));
  EXPECT_GT(r.pressure.mean, 0.0);
  EXPECT_GT(r.shear_stress.mean, 0.0);
  EXPECT_GT(r.stress_collisional.trace(), r.stress_kinetic.trace());
  EXPECT_GT(r.normalized_shear_stress.mean, 0.2 * spheres);
  EXPECT_LT(r.normalized_shear_stress.mean, 5.0 * spheres);
  EXPECT_LT(r.max_overlap, 0.05);
}

TEST(RigidShearCell, SpherocylinderRodsShearWithPlausibleStress) {
  expect_plausible_rod_shear(app::ParticleShape::spherocylinder, "spherocylinder");
}

TEST(RigidShearCell, CylinderRodsShearWithPlausibleStress) {
  expect_plausible_rod_shear(app::ParticleShape::cylinder, "cylinder");
}

}  // namespace
