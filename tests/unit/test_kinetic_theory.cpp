/**
 * @file
 * @brief Kinetic-theory closures: radial distributions, Lun et al. (1984) and Garzó & Dufty (1999)
 *        coefficients, and the simple-shear closed form, against hand-computed values and limits.
 *
 * Every test names the g0 it uses. Reference numbers were computed independently in python3; the
 * expression is quoted next to each.
 */
#include "bagnold/fitting/kinetic_theory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace test_autodiff {

// Minimal forward-mode dual number (value, d/dnu). Like ceres::Jet it has an explicit constructor
// and its own sqrt and pow, found by argument-dependent lookup: instantiating the closures with it
// checks that they are generic the way the fits need, and gives exact derivatives.
struct Dual {
  double value;
  double derivative;
  explicit Dual(double v, double d = 0.0) : value(v), derivative(d) {}
};
Dual operator+(Dual a, Dual b) { return Dual(a.value + b.value, a.derivative + b.derivative); }
Dual operator-(Dual a, Dual b) { return Dual(a.value - b.value, a.derivative - b.derivative); }
Dual operator*(Dual a, Dual b) {
  return Dual(a.value * b.value, a.derivative * b.value + a.value * b.derivative);
}
Dual operator/(Dual a, Dual b) {
  return Dual(a.value / b.value, (a.derivative * b.value - a.value * b.derivative) / (b.value * b.value));
}
Dual operator+(double a, Dual b) { return Dual(a) + b; }
Dual operator+(Dual a, double b) { return a + Dual(b); }
Dual operator-(double a, Dual b) { return Dual(a) - b; }
Dual operator-(Dual a, double b) { return a - Dual(b); }
Dual operator*(double a, Dual b) { return Dual(a) * b; }
Dual operator*(Dual a, double b) { return a * Dual(b); }
Dual operator/(double a, Dual b) { return Dual(a) / b; }
Dual operator/(Dual a, double b) { return a / Dual(b); }
bool operator<=(Dual a, double b) { return a.value <= b; }
bool operator>(Dual a, double b) { return a.value > b; }
Dual sqrt(Dual a) { return Dual(std::sqrt(a.value), 0.5 * a.derivative / std::sqrt(a.value)); }
Dual pow(Dual a, double p) {
  return Dual(std::pow(a.value, p), p * std::pow(a.value, p - 1.0) * a.derivative);
}

}  // namespace test_autodiff

namespace bagnold::fitting::kinetic_theory {
namespace {

using test_autodiff::Dual;
constexpr double pi = std::numbers::pi;

// Relative comparison for values of very different magnitudes.
void expect_relative_near(double actual, double expected, double relative_tolerance) {
  EXPECT_NEAR(actual, expected, relative_tolerance * std::abs(expected)) << "expected " << expected;
}

TEST(RadialDistribution, AllEqualOneAtZeroSolidFraction) {
  EXPECT_EQ(g0_carnahan_starling(0.0), 1.0);
  EXPECT_EQ(g0_lun_savage(0.0), 1.0);
  EXPECT_EQ(g0_chialvo_sundaresan(0.0), 1.0);  // Carnahan–Starling term 1, alpha2 term 0
}

TEST(RadialDistribution, HandComputedValues) {
  // Carnahan–Starling at 0.3: (2 - 0.3)/(2 * 0.7^3) = 1.7/0.686 = 850/343.
  EXPECT_DOUBLE_EQ(g0_carnahan_starling(0.3), 850.0 / 343.0);
  // Lun–Savage at half of nu_max = 0.64: (1/2)^(-2.5*0.64) = 2^1.6; python3: 2**1.6.
  EXPECT_DOUBLE_EQ(g0_lun_savage(0.32, 0.64), 3.0314331330207964);
  // Chialvo–Sundaresan at 0.5 < nu*, phi_c = 0.64;
  // python3: (2-0.5)/(2*0.5**3) + 0.58*0.25/0.14**1.5
  EXPECT_DOUBLE_EQ(g0_chialvo_sundaresan(0.5, 0.64), 8.768062862664394);
  // The selector forwards to the same functions.
  EXPECT_EQ(radial_distribution(RadialDistribution::carnahan_starling, 0.3), g0_carnahan_starling(0.3));
  EXPECT_EQ(radial_distribution(RadialDistribution::lun_savage, 0.3, 0.65), g0_lun_savage(0.3, 0.65));
  EXPECT_EQ(radial_distribution(RadialDistribution::chialvo_sundaresan, 0.3, 0.6),
            g0_chialvo_sundaresan(0.3, 0.6));
}

TEST(RadialDistribution, CarnahanStarlingDerivativeThroughGenericScalar) {
  // d/dnu (1 - nu/2)/(1 - nu)^3 = -1/(2(1-nu)^3) + 3(1 - nu/2)/(1-nu)^4.
  const Dual g = g0_carnahan_starling(Dual(0.3, 1.0));
  EXPECT_DOUBLE_EQ(g.value, 850.0 / 343.0);
  EXPECT_NEAR(g.derivative, -0.5 / std::pow(0.7, 3) + 3.0 * 0.85 / std::pow(0.7, 4), 1e-12);
}

TEST(RadialDistribution, ChialvoSundaresanContinuesLinearlyWithMatchingSlope) {
  constexpr double phi_c = 0.64;
  constexpr double delta_phi = 0.01;
  constexpr double nu_star = phi_c - delta_phi;
  // Left of nu*: the analytic form and its derivative (through Dual).
  const Dual left = g0_chialvo_sundaresan(Dual(nu_star, 1.0), phi_c, delta_phi);
  // Right of nu*: the linear continuation, whose derivative is the hand-coded slope.
  const Dual right = g0_chialvo_sundaresan(Dual(nu_star + 1e-12, 1.0), phi_c, delta_phi);
  EXPECT_NEAR(right.value, left.value + left.derivative * 1e-12, 1e-12 * left.value);
  EXPECT_NEAR(right.derivative, left.derivative, 1e-10 * left.derivative);
  // Straight line beyond nu*, finite at and past phi_c where the analytic form diverges.
  const double at_phi_c = g0_chialvo_sundaresan(phi_c, phi_c, delta_phi);
  const double past_phi_c = g0_chialvo_sundaresan(phi_c + 0.01, phi_c, delta_phi);
  EXPECT_TRUE(std::isfinite(at_phi_c));
  EXPECT_NEAR(at_phi_c, left.value + left.derivative * delta_phi, 1e-9 * at_phi_c);
  EXPECT_NEAR(past_phi_c - at_phi_c, left.derivative * 0.01, 1e-9 * at_phi_c);
}

TEST(Lun1984, HandComputedValuesAtModerateDensity) {
  // nu = 0.2, e = 0.95, Carnahan–Starling g0. python3:
  //   from math import pi,sqrt; n,e=0.2,0.95; g=(2-n)/(2*(1-n)**3); h=(1+e)/2
  //   H=n*(1+4*h*n*g); J=5*sqrt(pi)/96*((1+1.6*h*n*g)*(1+1.6*h*(3*h-2)*n*g)/(h*(2-h)*g)+768/(25*pi)*h*n*n*g)
  //   K=12/sqrt(pi)*(1-e*e)*n*n*g; print(H,J,K,J/K,J**1.5/K**0.5,H*J/K,sqrt(J*K)/H)
  constexpr double nu = 0.2;
  const Coefficients<double> c = lun_1984(nu, 0.95, g0_carnahan_starling(nu));
  EXPECT_NEAR(c.H, 0.47421875, 1e-15);
  EXPECT_NEAR(c.J, 0.18453450421932424, 1e-15);
  EXPECT_NEAR(c.K, 0.046413408709045895, 1e-15);
  const SimpleShear<double> shear = simple_shear(c);
  EXPECT_NEAR(shear.temperature, 3.9758877736415594, 1e-13);
  EXPECT_NEAR(shear.shear_stress, 0.3679549425536284, 1e-14);
  EXPECT_NEAR(shear.pressure, 1.8854405301565833, 1e-13);
  EXPECT_NEAR(shear.friction, 0.19515595250467552, 1e-14);
}

TEST(Lun1984, DiluteShearStressLimit) {
  // tau* nu -> (5 sqrt(pi)/96)^(3/2) / [eta(2-eta)]^(3/2) / [48 eta(1-eta)/sqrt(pi)]^(1/2)
  // (design note 5.2). Carnahan–Starling g0. The corrections are first order in nu with an O(1)
  // coefficient (python3 gives -5.0e-7 relative at nu = 1e-6), so 1e-5 is a 20x margin.
  constexpr double e = 0.95;
  constexpr double eta = 0.5 * (1.0 + e);
  const double limit = std::pow(5.0 * std::sqrt(pi) / 96.0, 1.5) / std::pow(eta * (2.0 - eta), 1.5) /
                       std::sqrt(48.0 * eta * (1.0 - eta) / std::sqrt(pi));
  constexpr double nu = 1e-6;
  const SimpleShear<double> shear = simple_shear(lun_1984(nu, e, g0_carnahan_starling(nu)));
  expect_relative_near(shear.shear_stress * nu, limit, 1e-5);
}

TEST(GarzoDufty1999, SonineCoefficient) {
  EXPECT_EQ(garzo_dufty_sonine_coefficient(1.0), 0.0);
  EXPECT_NEAR(garzo_dufty_sonine_coefficient(1.0 / std::sqrt(2.0)), 0.0, 1e-16);
  // python3: e=0.9; 32*(1-e)*(1-2*e*e)/(81-17*e+30*e*e*(1-e))
  EXPECT_DOUBLE_EQ(garzo_dufty_sonine_coefficient(0.9), -0.029120798473506532);
}

TEST(GarzoDufty1999, ReducesToLunForElasticSpheres) {
  // At e = 1: c* = 0, zeta0* = 0, nu_eta* = chi and eta_k* = (1 + 8/5 nu chi)/chi, so
  // eta* = (1 + 8/5 nu chi)^2/chi + 768/(25 pi) nu^2 chi, which is Lun's f2 at eta = 1.
  // Carnahan–Starling g0.
  for (const double nu : {0.05, 0.3, 0.55}) {
    const double g = g0_carnahan_starling(nu);
    const Coefficients<double> lun = lun_1984(nu, 1.0, g);
    const Coefficients<double> garzo_dufty = garzo_dufty_1999(nu, 1.0, g);
    expect_relative_near(garzo_dufty.H, lun.H, 1e-14);
    expect_relative_near(garzo_dufty.J, lun.J, 1e-14);
    EXPECT_EQ(garzo_dufty.K, 0.0);
    EXPECT_EQ(lun.K, 0.0);
  }
}

TEST(GarzoDufty1999, DilutePressureRatioToLun) {
  // H is the same in both. As nu -> 0 (chi -> 1) Lun's J -> (5 sqrt(pi)/96)/(eta(2-eta)) while
  // Garzó–Dufty's J -> (5 sqrt(pi)/96)/(nu_eta* - zeta0*/2) with
  // nu_eta* = [1 - (1-e)^2/4](1 - c*/64) = eta(2-eta)(1 - c*/64) and zeta0* = (5/12)(1-e^2)(1+3c*/32);
  // K carries an extra (1 + 3c*/32). Hence p*_GD/p*_Lun -> eta(2-eta) / [(nu_eta* - zeta0*/2)(1 + 3c*/32)]:
  // Lun's kinetic viscosity omits the cooling term -zeta0*/2. Carnahan–Starling g0; corrections
  // are O(nu) = 1e-6.
  constexpr double e = 0.95;
  constexpr double eta = 0.5 * (1.0 + e);
  const double c_star = garzo_dufty_sonine_coefficient(e);
  const double collision_frequency = eta * (2.0 - eta) * (1.0 - c_star / 64.0);
  const double cooling_rate = 5.0 / 12.0 * (1.0 - e * e) * (1.0 + 3.0 * c_star / 32.0);
  const double expected_ratio =
      eta * (2.0 - eta) / ((collision_frequency - 0.5 * cooling_rate) * (1.0 + 3.0 * c_star / 32.0));
  // python3 (same formulas): 1.0222561639946723; the ratio is a real difference, not rounding.
  EXPECT_NEAR(expected_ratio, 1.0222561639946723, 1e-15);

  constexpr double nu = 1e-6;
  const double g = g0_carnahan_starling(nu);
  const double lun_pressure = simple_shear(lun_1984(nu, e, g)).pressure;
  const double garzo_dufty_pressure = simple_shear(garzo_dufty_1999(nu, e, g)).pressure;
  expect_relative_near(garzo_dufty_pressure / lun_pressure, expected_ratio, 1e-5);
}

TEST(SimpleShear, ElasticSpheresHaveNoSteadyState) {
  // e = 1: K = 0, viscous heating is never balanced. Carnahan–Starling g0.
  const double g = g0_carnahan_starling(0.3);
  for (const Coefficients<double>& c : {lun_1984(0.3, 1.0, g), garzo_dufty_1999(0.3, 1.0, g)}) {
    const SimpleShear<double> shear = simple_shear(c);
    EXPECT_TRUE(std::isinf(shear.temperature) && shear.temperature > 0.0);
    EXPECT_TRUE(std::isinf(shear.shear_stress) && shear.shear_stress > 0.0);
    EXPECT_TRUE(std::isinf(shear.pressure) && shear.pressure > 0.0);
    EXPECT_EQ(shear.friction, 0.0);
  }
}

TEST(SimpleShear, DensityDependenceForSlightlyInelasticSpheres) {
  // e = 0.95, Carnahan–Starling g0, Lun coefficients, nu = 0.05 .. 0.5 in steps of 0.001.
  // T* = J/K falls monotonically: more collisions dissipate more. p* = H T* is not monotonic: it
  // falls on the dilute branch (p* ~ 1/nu, because T* ~ 1/nu^2) and rises on the dense branch
  // (p* ~ g0 nu^2); python3 puts its minimum at nu = 0.1522.
  constexpr double e = 0.95;
  double previous_temperature = std::numeric_limits<double>::infinity();
  double previous_pressure = std::numeric_limits<double>::infinity();
  double lowest_pressure = std::numeric_limits<double>::infinity();
  double nu_at_lowest_pressure = 0.0;
  for (int step = 50; step <= 500; ++step) {
    const double nu = 0.001 * step;
    const SimpleShear<double> shear = simple_shear(lun_1984(nu, e, g0_carnahan_starling(nu)));
    EXPECT_LT(shear.temperature, previous_temperature) << "nu = " << nu;
    if (nu < 0.15) {
      EXPECT_LT(shear.pressure, previous_pressure) << "nu = " << nu;
    }
    if (nu > 0.155) {
      EXPECT_GT(shear.pressure, previous_pressure) << "nu = " << nu;
    }
    if (shear.pressure < lowest_pressure) {
      lowest_pressure = shear.pressure;
      nu_at_lowest_pressure = nu;
    }
    previous_temperature = shear.temperature;
    previous_pressure = shear.pressure;
  }
  EXPECT_NEAR(nu_at_lowest_pressure, 0.152, 0.0015);
}

TEST(SimpleShear, FrictionPositiveFiniteAndConsistent) {
  // For every g0 and both coefficient sets over nu = 0.01 .. 0.6, e = 0.8: mu = tau*/p* > 0, finite,
  // and equal to sqrt(J K)/H. The values lie in the range DEM shear cells report (0.1–0.5).
  using enum RadialDistribution;
  for (const RadialDistribution model : {carnahan_starling, lun_savage, chialvo_sundaresan}) {
    for (int step = 1; step <= 60; ++step) {
      const double nu = 0.01 * step;
      const double g = radial_distribution(model, nu);
      for (const Coefficients<double>& c : {lun_1984(nu, 0.8, g), garzo_dufty_1999(nu, 0.8, g)}) {
        const SimpleShear<double> shear = simple_shear(c);
        ASSERT_TRUE(std::isfinite(shear.friction));
        EXPECT_GT(shear.friction, 0.1) << "nu = " << nu;
        EXPECT_LT(shear.friction, 0.5) << "nu = " << nu;
        expect_relative_near(shear.friction, shear.shear_stress / shear.pressure, 1e-13);
      }
    }
  }
}

TEST(SimpleShear, DerivativeThroughGenericScalarMatchesFiniteDifference) {
  // d p*/d nu for Lun with Carnahan–Starling g0 at nu = 0.3, e = 0.9: the Dual instantiation
  // against a central difference (step 1e-6, truncation error ~1e-12 relative).
  const auto pressure = [](double nu) {
    return simple_shear(lun_1984(nu, 0.9, g0_carnahan_starling(nu))).pressure;
  };
  const Dual nu(0.3, 1.0);
  const Dual p = simple_shear(lun_1984(nu, 0.9, g0_carnahan_starling(nu))).pressure;
  EXPECT_DOUBLE_EQ(p.value, pressure(0.3));
  const double step = 1e-6;
  expect_relative_near(p.derivative, (pressure(0.3 + step) - pressure(0.3 - step)) / (2.0 * step), 1e-7);
}

}  // namespace
}  // namespace bagnold::fitting::kinetic_theory
