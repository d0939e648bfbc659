// Two-sphere impacts against closed-form results: restitution, Hertz contact time, velocity
// independence of e, and the sliding and sticking regimes of oblique impacts.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <variant>

#include "../support/glass.h"
#include "../support/two_spheres.h"
#include "bagnold/dem/contact/restitution.h"

namespace {

using namespace bagnold::dem;
using namespace bagnold::dem::contact;
using bagnold::test::collide;

constexpr double r = 0.5e-3, rho = 2500.0;
const double m = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
const double m_eff = 0.5 * m, r_eff = 0.5 * r;

Material glass(double e, double mu) { return bagnold::test::glass(e, mu, rho); }

// Elastic Hertz contact time 2.868 (m*^2 / (R* E*^2 v))^(1/5) (e.g. Johnson, Contact Mechanics, 11.2).
double hertz_contact_time(double e_star, double v) {
  return 2.8683 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * v), 0.2);
}

constexpr double linear_k = 1e5;  // N/m

double measured_restitution(NormalModel model, double e, double v) {
  const PresetLaw law = make_contact_law(model, glass(e, 0.0), linear_k);
  const double tc = model == NormalModel::hertz ? hertz_contact_time(effective_modulus(glass(e, 0)), v)
                                                : std::numbers::pi * std::sqrt(m_eff / linear_k);
  return std::visit(
      [&](const auto& l) {
        const auto c = collide(l, r, rho, {v, 0, 0}, tc / 200.0);
        return (c.v2.x - c.v1.x) / v;
      },
      law);
}

class Restitution : public ::testing::TestWithParam<std::tuple<NormalModel, double>> {};

// With 200 steps per contact e is met within 1%, the acceptance bound. The error is first order in
// dt (the dashpot sees the half-step velocity, as in LAMMPS's nve/sphere), about 0.4% for e = 0.5.
TEST_P(Restitution, HeadOnImpactGivesTargetCoefficient) {
  const auto [model, e] = GetParam();
  EXPECT_NEAR(measured_restitution(model, e, 1.0), e, 1e-2 * e);
}

INSTANTIATE_TEST_SUITE_P(BothLaws, Restitution,
                         ::testing::Combine(::testing::Values(NormalModel::hertz, NormalModel::linear),
                                            ::testing::Values(0.5, 0.8, 0.95, 1.0)));

TEST(Restitution, HertzDampingIsVelocityIndependent) {
  for (double v : {0.05, 0.5, 5.0}) EXPECT_NEAR(measured_restitution(NormalModel::hertz, 0.8, v), 0.8, 8e-3);
}

TEST(Restitution, DampingInversionRoundTrips) {
  for (auto kind : {ElasticExponent::linear, ElasticExponent::hertz})
    for (double e : {0.1, 0.5, 0.9, 0.99})
      EXPECT_NEAR(restitution_for_damping(damping_for_restitution(e, kind), kind), e, 1e-7);
  // Undamped linear oscillator with the no-tension clamp: alpha -> e matches the classic
  // e = exp(-pi zeta / sqrt(1 - zeta^2)) only while the dashpot never pulls, i.e. zeta -> 0.
  const double alpha = damping_for_restitution(0.999, ElasticExponent::linear);
  const double zeta = 0.5 * alpha;
  EXPECT_NEAR(std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta)), 0.999, 1e-5);
}

TEST(HertzContact, ContactTimeAndOverlapMatchHertzTheory) {
  const Material mat = glass(1.0, 0.0);
  const double e_star = effective_modulus(mat);
  for (double v : {0.1, 1.0}) {
    const double tc = hertz_contact_time(e_star, v);
    const Frictionless<HertzNormal> law{{e_star}, {0.0}, {}, {}};
    const auto c = collide(law, r, rho, {v, 0, 0}, tc / 1000.0);
    EXPECT_NEAR(c.contact_time, tc, 2e-3 * tc);
    // delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)
    const double delta_max = std::pow(15.0 * m_eff * v * v / (16.0 * e_star * std::sqrt(r_eff)), 0.4);
    EXPECT_NEAR(c.max_overlap, delta_max, 1e-3 * delta_max);
  }
}

// Gross sliding: when the contact slides throughout, the tangential impulse is mu times the normal
// impulse m*(1 + e) v_n whatever the tangential spring, so each sphere's tangential velocity changes
// by mu (1 + e) v_n m*/m and its spin by a J_t / I (Maw, Barber & Fawcett 1976, large incidence angles).
TEST(ObliqueImpact, GrossSlidingImpulseIsCoulombTimesNormalImpulse) {
  for (NormalModel model : {NormalModel::hertz, NormalModel::linear}) {
    // vt/vn = 2 > 3.5 mu (1 + e) = 0.63: sliding throughout. Slow impacts keep the turn of the normal
    // during the contact, v_t t_c / 2r ~ 3e-4, below the tolerance.
    const double e = 0.8, mu = 0.1, vn = 0.01, vt = 0.02;
    const PresetLaw law = make_contact_law(model, glass(e, mu), linear_k);
    const double tc = model == NormalModel::hertz ? hertz_contact_time(effective_modulus(glass(e, mu)), vn)
                                                  : std::numbers::pi * std::sqrt(m_eff / linear_k);
    const auto c = std::visit([&](const auto& l) { return collide(l, r, rho, {vn, vt, 0}, tc / 400.0); }, law);
    const double jn = m_eff * (1 + e) * vn;
    EXPECT_NEAR(c.v2.x - c.v1.x, e * vn, 3e-3 * vn);
    EXPECT_NEAR(m * c.v2.y, mu * jn, 3e-3 * mu * jn);            // sphere 2 dragged along +y
    EXPECT_NEAR(m * (vt - c.v1.y), mu * jn, 3e-3 * mu * jn);     // sphere 1 slowed
    // Both spheres spin the same way, |omega_z| = a J_t / I with a ~ r.
    const double w_expected = r * mu * jn / (0.4 * m * r * r);
    EXPECT_NEAR(std::abs(c.w1.z), w_expected, 5e-3 * w_expected);
    EXPECT_NEAR(c.w1.z, c.w2.z, 1e-9 * w_expected);
  }
}

// Sticking: with a linear spring, no damping and a friction coefficient too large to slide, the
// tangential contact-point motion is an undamped oscillation of reduced mass m*/3.5 (3.5 = 1 +
// m* (a_i^2/I_i + a_j^2/I_j) for equal solid spheres) on k_t = kappa k_n, lasting the normal contact
// time pi sqrt(m*/k_n): the tangential contact velocity comes out as v_t cos(pi sqrt(3.5 kappa))
// (Walton's sticking regime; small incidence angles).
TEST(ObliqueImpact, StickingRegimeMatchesTangentialOscillator) {
  // vn = 0.1 keeps delta_max / r ~ 5e-4, so lever arms stay r to the tolerance.
  const double vn = 0.1, vt = 0.005;
  Material mat = glass(1.0, 10.0);
  const double kappa = tangential_stiffness_ratio(mat);
  const Frictional<HookeNormal> law{{linear_k}, {0.0}, {kappa, mat.friction, 0.0}, {}};
  const double tc = std::numbers::pi * std::sqrt(m_eff / linear_k);
  const auto c = collide(law, r, rho, {vn, vt, 0}, tc / 2000.0);
  // Relative tangential contact-point velocity after the impact, with lever arms r.
  const double vt_after = (c.v1.y - c.v2.y) - r * (-(c.w1.z + c.w2.z));
  const double expected = vt * std::cos(std::numbers::pi * std::sqrt(3.5 * kappa));
  EXPECT_NEAR(vt_after, expected, 5e-3 * vt);
}

}  // namespace
