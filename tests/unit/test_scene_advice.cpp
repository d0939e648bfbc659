// bagnold advise: the groups are the closed-form numbers, and the advice follows the regimes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bagnold/dem/contact/presets.h"
#include "scene_advice.h"

namespace ba = bagnold::app;

namespace {

double group(const ba::SceneAdvice& a, const std::string& prefix) {
  for (const auto& g : a.groups)
    if (g.name.rfind(prefix, 0) == 0) return g.value;
  ADD_FAILURE() << "no group " << prefix;
  return NAN;
}

bool advises(const ba::SceneAdvice& a, const std::string& word) {
  return std::any_of(a.advice.begin(), a.advice.end(), [&](const std::string& s) { return s.find(word) != std::string::npos; });
}

ba::ShearCellSettings dense_at_fixed_pressure() {
  ba::ShearCellSettings s;
  s.control = ba::ShearControl::fixed_pressure;
  s.pressure = 1000.0;
  s.shear_rate = 63.0;
  s.solid_fraction = 0.55;
  s.number = 2000;
  s.material.density = 2500.0;
  s.material.young_modulus = 1e8;
  s.material.poisson_ratio = 0.3;
  s.material.restitution = 0.5;
  s.material.friction = 0.5;
  return s;
}

}  // namespace

TEST(SceneAdvice, InertialAndStiffnessNumbersAreTheClosedForms) {
  const ba::ShearCellSettings s = dense_at_fixed_pressure();
  const ba::SceneAdvice a = ba::advise_shear_cell(s);
  // I = 63 * 1e-3 / sqrt(1000/2500)
  EXPECT_NEAR(group(a, "inertial number"), 0.063 / std::sqrt(0.4), 1e-12);
  const double e_star = bagnold::dem::contact::effective_modulus(s.material);
  EXPECT_NEAR(group(a, "stiffness number"), std::pow(e_star / 1000.0, 2.0 / 3.0), 1e-9);
  EXPECT_FALSE(advises(a, "Young modulus"));  // kappa ~ 1.4e3: rigid enough, not wastefully stiff
}

TEST(SceneAdvice, StiffGrainsAreToldTheSofterModulusAndTheSaving) {
  ba::ShearCellSettings s = dense_at_fixed_pressure();
  s.material.young_modulus = 8.7e9;  // glass at 100 Pa: kappa ~ 1.3e5
  s.pressure = 100.0;
  const ba::SceneAdvice a = ba::advise_shear_cell(s);
  EXPECT_TRUE(advises(a, "Material/Young modulus")) << a.advice.size();
  // The suggested modulus gives kappa = 1e4: E scales as kappa^(3/2).
  const double kappa = group(a, "stiffness number");
  EXPECT_GT(kappa, 1e5);
  const double suggested = 8.7e9 * std::pow(1e4 / kappa, 1.5);
  char expect[64];
  std::snprintf(expect, sizeof expect, "%.3g Pa", suggested);
  EXPECT_TRUE(advises(a, expect)) << expect;
}

TEST(SceneAdvice, DiluteFixedVolumeUsesKineticTheoryPressure) {
  ba::ShearCellSettings s = dense_at_fixed_pressure();
  s.control = ba::ShearControl::fixed_solid_fraction;
  s.solid_fraction = 0.1;
  s.material.restitution = 0.9;
  const ba::SceneAdvice a = ba::advise_shear_cell(s);
  EXPECT_GT(group(a, "kinetic share"), 0.5);
  EXPECT_GT(group(a, "inertial number"), 0.5);  // collisional flow
  EXPECT_TRUE(advises(a, "rolling friction"));
}

TEST(SceneAdvice, SmallBoxesAreFlagged) {
  ba::ShearCellSettings s = dense_at_fixed_pressure();
  s.number = 100;
  const ba::SceneAdvice a = ba::advise_shear_cell(s);
  EXPECT_LT(group(a, "box side"), 8.0);
  EXPECT_TRUE(advises(a, "Particles/Number"));
}
