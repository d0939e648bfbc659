// The shear-cell runner end to end on small cells: the pressure servo holds sigma_yy, the stress
// splits into kinetic + collisional parts that add up, the estimates on sigma_yy are consistent with
// the tensor, and a run is reproducible from its seed.
#include <gtest/gtest.h>

#include <cmath>

#include "shear_cell.h"

namespace {

using namespace bagnold;

app::ShearCellSettings small_cell() {
  app::ShearCellSettings s;
  s.number = 400;
  s.solid_fraction = 0.5;
  s.max_strain = 6;
  s.min_steady_strain = 2;
  s.target_relative_error = 0.05;
  s.threads = 2;
  return s;
}

TEST(ShearCell, PressureServoHoldsNormalStress) {
  app::ShearCellSettings s = small_cell();
  s.control = app::ShearControl::fixed_pressure;
  s.pressure = 2.0e4;  // Pa; I = gamma d / sqrt(p/rho) ~ 0.35
  s.max_strain = 12;
  s.min_steady_strain = 6;
  const app::ShearCellResult r = app::run_shear_cell(s);
  // Its steady mean against the target within 4 standard errors, plus 2% for servo lag.
  EXPECT_NEAR(r.normal_stress_yy.mean, s.pressure, 0.02 * s.pressure + 4 * r.normal_stress_yy.standard_error);
  EXPECT_LT(r.solid_fraction.mean, 0.6);
  EXPECT_GT(r.solid_fraction.mean, 0.3);
  EXPECT_TRUE(std::isfinite(r.friction_coefficient.mean));
}

TEST(ShearCell, StressPartsAddUpAndRunIsReproducible) {
  const app::ShearCellSettings s = small_cell();
  const app::ShearCellResult a = app::run_shear_cell(s), b = app::run_shear_cell(s);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(a.stress.a[i][j], a.stress_kinetic.a[i][j] + a.stress_collisional.a[i][j], 1e-9 * a.pressure.mean);
  EXPECT_NEAR(a.pressure.mean, a.stress.trace() / 3.0, 1e-6 * a.pressure.mean);
  // Friction coefficients are ratios of the mean stresses, on p and on the shear plane's normal
  // stress sigma_yy (the tensor's), with I_yy on sigma_yy; their errors are the delta method's.
  const double syy = a.normal_stress_yy.mean;
  EXPECT_NEAR(syy, a.stress.a[1][1], 1e-9 * syy);
  EXPECT_NEAR(a.inertial_number_yy.mean, s.shear_rate * s.diameter / std::sqrt(syy / s.material.density), 1e-12);
  EXPECT_NEAR(a.friction_coefficient.mean, a.shear_stress.mean / a.pressure.mean, 1e-12);
  EXPECT_NEAR(a.friction_coefficient_yy.mean, a.shear_stress.mean / syy, 1e-12);
  // Independent errors of tau and p would give sqrt((se_tau/tau)^2 + (se_p/p)^2): the two are
  // correlated (a denser moment raises both), so the ratio's error is smaller, but not zero.
  const double independent = a.friction_coefficient.mean * std::hypot(a.shear_stress.standard_error / a.shear_stress.mean,
                                                                      a.pressure.standard_error / a.pressure.mean);
  EXPECT_GT(a.friction_coefficient.standard_error, 0.0);
  EXPECT_LT(a.friction_coefficient.standard_error, independent);
  EXPECT_GT(a.friction_coefficient_yy.standard_error, 0.0);
  EXPECT_EQ(a.pressure.mean, b.pressure.mean);
  EXPECT_EQ(a.shear_stress.mean, b.shear_stress.mean);
  EXPECT_EQ(a.steps, b.steps);
  // Symmetric stress for spheres (no couple stresses): sigma_xy = sigma_yx within noise.
  EXPECT_NEAR(a.stress.a[0][1], a.stress.a[1][0], 0.05 * std::abs(a.stress.a[0][1]));
  EXPECT_GT(a.shear_stress.mean, 0.0);
}

}  // namespace
