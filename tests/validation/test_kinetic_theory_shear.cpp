// Frictionless inelastic spheres (e = 0.95) in simple shear against the kinetic theory of smooth
// spheres: Lun et al. (1984) and Garzo & Dufty (1999), Carnahan-Starling g0, over nu = 0.05-0.4;
// and the hard-particle limit (stresses unchanged when Young's modulus doubles).
//
// Tolerances: first-order (Navier-Stokes) kinetic theory with Enskog's g0 is accurate to a few
// percent in dilute flow and overpredicts the stresses increasingly with density, because it omits
// velocity correlations (e.g. Lun 1991, J. Fluid Mech. 233:539; Mitarai & Nakanishi 2007, Phys.
// Fluids 19:063301). The bounds below are 3% up to nu = 0.2 and 10% beyond, plus 3 standard errors.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "bagnold/fitting/kinetic_theory.h"
#include "shear_cell.h"

namespace {

using namespace bagnold;
namespace kt = bagnold::fitting::kinetic_theory;

app::ShearCellSettings frictionless_cell(double nu) {
  app::ShearCellSettings s;
  s.number = 1000;
  s.material.friction = 0.0;
  s.material.restitution = 0.95;
  s.solid_fraction = nu;
  s.max_strain = 120;
  s.min_steady_strain = 20;
  s.target_relative_error = 0.01;
  s.threads = 2;
  return s;
}

class KineticTheory : public ::testing::TestWithParam<double> {};

TEST_P(KineticTheory, FrictionlessStressesMatchKineticTheory) {
  const double nu = GetParam();
  const app::ShearCellResult r = app::run_shear_cell(frictionless_cell(nu));
  const double g0 = kt::g0_carnahan_starling(nu);
  const auto lun = kt::simple_shear(kt::lun_1984(nu, 0.95, g0));
  const auto gd = kt::simple_shear(kt::garzo_dufty_1999(nu, 0.95, g0));
  std::cout << "nu " << nu << ": p* " << r.normalized_pressure.mean << " +- " << r.normalized_pressure.standard_error
            << " (Lun " << lun.pressure << ", Garzo-Dufty " << gd.pressure << "), tau* "
            << r.normalized_shear_stress.mean << " +- " << r.normalized_shear_stress.standard_error << " (Lun "
            << lun.shear_stress << ", Garzo-Dufty " << gd.shear_stress << ")\n";
  const double tol = nu <= 0.2 ? 0.03 : 0.10;
  for (const auto& theory : {lun, gd}) {
    EXPECT_NEAR(r.normalized_pressure.mean, theory.pressure,
                tol * theory.pressure + 3 * r.normalized_pressure.standard_error);
    EXPECT_NEAR(r.normalized_shear_stress.mean, theory.shear_stress,
                tol * theory.shear_stress + 3 * r.normalized_shear_stress.standard_error);
  }
}

INSTANTIATE_TEST_SUITE_P(SolidFractions, KineticTheory, ::testing::Values(0.05, 0.1, 0.2, 0.3, 0.4));

// Rigid-particle limit: with the time step scaled to the contact time, doubling E changes the
// normalized stresses only within their statistical errors.
TEST(HardParticleLimit, StressesIndependentOfStiffness) {
  app::ShearCellSettings soft = frictionless_cell(0.2), stiff = soft;
  stiff.material.young_modulus *= 2.0;
  const auto a = app::run_shear_cell(soft), b = app::run_shear_cell(stiff);
  const auto combined = [](const app::Estimate& x, const app::Estimate& y) {
    return 3.0 * std::hypot(x.standard_error, y.standard_error);
  };
  EXPECT_NEAR(a.normalized_pressure.mean, b.normalized_pressure.mean,
              combined(a.normalized_pressure, b.normalized_pressure));
  EXPECT_NEAR(a.normalized_shear_stress.mean, b.normalized_shear_stress.mean,
              combined(a.normalized_shear_stress, b.normalized_shear_stress));
}

}  // namespace
