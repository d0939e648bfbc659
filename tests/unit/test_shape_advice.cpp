// bagnold advise for shapes: the effective masses of the stiffest contact modes against the closed
// forms of a sphere and a solid cylinder, their thin-disk and long-rod limits, and the advice they
// lead to (rotation, time step of thin disks, glued spheres).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bagnold/dem/rigid/body_shape.h"
#include "scene_advice.h"
#include "shape_advice.h"

namespace ba = bagnold::app;

namespace {

ba::ShearCellSettings scene(ba::ParticleShape shape, double aspect_ratio, double friction) {
  ba::ShearCellSettings s;
  s.shape = shape;
  s.aspect_ratio = aspect_ratio;
  s.material.friction = friction;
  s.solid_fraction = 0.3;
  s.number = 1000;
  return s;
}

bool advises(const ba::SceneAdvice& a, const std::string& word) {
  return std::any_of(a.advice.begin(), a.advice.end(), [&](const std::string& s) { return s.find(word) != std::string::npos; });
}

// A solid cylinder of radius R and length L: I about a diameter through the centre is
// m (3 R^2 + L^2) / 12. A normal force at lever arm a about that axis moves its point as a mass
// 1 / (1/m + a^2 / I).
double cylinder_normal_mass(double aspect_ratio) {
  const auto body = bagnold::dem::CylinderBody::from_equivalent_diameter(1e-3, aspect_ratio);
  const double r = body.radius, l = 2 * body.half_length, lever = std::max(r, l / 2);
  return 1.0 / (1.0 + lever * lever * 12.0 / (3 * r * r + l * l));
}

}  // namespace

TEST(ShapeAdvice, SphereModesAreTheClosedForms) {
  // Normals through the centre: the full mass. Friction at the surface, I = m d^2/10: m / 3.5.
  const ba::ContactModeMasses m = ba::contact_mode_masses(scene(ba::ParticleShape::sphere, 1, 0.5));
  EXPECT_DOUBLE_EQ(m.normal, 1.0);
  EXPECT_DOUBLE_EQ(m.normal_lever, 0.0);
  EXPECT_NEAR(m.tangential, 2.0 / 7.0, 1e-15);
}

TEST(ShapeAdvice, CylinderNormalModeIsTheRigidBodyClosedForm) {
  for (double ar : {0.1, 0.25, 1.0, 6.0}) {
    const ba::ContactModeMasses m = ba::contact_mode_masses(scene(ba::ParticleShape::cylinder, ar, 0));
    EXPECT_NEAR(m.normal, cylinder_normal_mass(ar), 1e-9) << "L/d = " << ar;
  }
  // Limits: a thin disk pushed at its rim along its axis moves as m/5 (I = m R^2/4); a long rod
  // pushed sideways at its tip as m/4 (I = m L^2/12).
  EXPECT_NEAR(ba::contact_mode_masses(scene(ba::ParticleShape::cylinder, 0.005, 0)).normal, 0.2, 0.002);
  EXPECT_NEAR(ba::contact_mode_masses(scene(ba::ParticleShape::cylinder, 60, 0)).normal, 0.25, 0.002);
}

TEST(ShapeAdvice, SpherocylinderNormalsPassThroughTheAxisSegment) {
  // AR = 1 is a sphere: no lever. Longer rods turn under normal forces at their caps.
  const ba::ContactModeMasses sphere_like = ba::contact_mode_masses(scene(ba::ParticleShape::spherocylinder, 1, 0));
  EXPECT_NEAR(sphere_like.normal, 1.0, 1e-12);
  const auto body = bagnold::dem::SpherocylinderBody::from_equivalent_diameter(1e-3, 4);
  const double rho = 2500, mass = rho * body.volume(), transverse = body.principal_inertia(rho).moments.x;
  const ba::ContactModeMasses rod = ba::contact_mode_masses(scene(ba::ParticleShape::spherocylinder, 4, 0));
  EXPECT_NEAR(rod.normal, 1.0 / (1.0 + mass * body.half_length * body.half_length / transverse), 1e-12);
  EXPECT_NEAR(rod.normal_lever, body.half_length / 1e-3, 1e-12);
}

TEST(ShapeAdvice, RotationIsDroppedOnlyForFrictionlessSpheres) {
  EXPECT_TRUE(advises(ba::advise_shear_cell(scene(ba::ParticleShape::sphere, 1, 0)), "no rotational"));
  EXPECT_FALSE(advises(ba::advise_shear_cell(scene(ba::ParticleShape::sphere, 1, 0.5)), "no rotational"));
  EXPECT_FALSE(advises(ba::advise_shear_cell(scene(ba::ParticleShape::cylinder, 0.25, 0)), "no rotational"));
}

TEST(ShapeAdvice, ThinDisksGetASmallerTimeStep) {
  // L/d = 0.1: the rim mode has (m_eff/m)^(2/5) ~ 0.53 of the translational contact time, so 20
  // steps per contact need a factor below ~0.026: 0.05 is advised against, the default 0.02 not.
  ba::ShearCellSettings s = scene(ba::ParticleShape::cylinder, 0.1, 0);
  const double shortest = std::pow(cylinder_normal_mass(0.1), 0.4);
  EXPECT_NEAR(shortest, 0.527, 0.005);
  s.time_step_factor = 0.05;
  EXPECT_TRUE(advises(ba::advise_shear_cell(s), "Run/Time step factor = 0.05"));
  s.time_step_factor = 0.02;
  EXPECT_FALSE(advises(ba::advise_shear_cell(s), "Run/Time step factor"));
  s.time_step = 1e-7;  // an imposed step is the user's choice: no factor advice
  s.time_step_factor = 0.2;
  EXPECT_FALSE(advises(ba::advise_shear_cell(s), "Run/Time step factor"));
}

TEST(ShapeAdvice, GluedSpheresArePointedToTheSpherocylinder) {
  ba::ShearCellSettings s = scene(ba::ParticleShape::glued_spheres, 2, 0.5);
  s.spheres_per_particle = 10;
  const ba::SceneAdvice a = ba::advise_shear_cell(s);
  EXPECT_TRUE(advises(a, "Particles/Shape = spherocylinder"));
  EXPECT_TRUE(advises(a, "up to 100 sphere pairs"));
  EXPECT_FALSE(advises(ba::advise_shear_cell(scene(ba::ParticleShape::spherocylinder, 2, 0.5)), "Glued"));
}
