// Closure forms: values against the formulas they implement, and a Ceres gradient check of every
// law's residual (autodiff Jacobians against Richardson-extrapolated central differences);
// the expression law's numeric Jacobian against the autodiff one of the same formula.
#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "bagnold/fitting/closure_forms.h"
#include "bagnold/fitting/fit.h"
#include "bagnold/fitting/granular_rheology.h"

namespace bf = bagnold::fitting;

namespace {

struct Probe {
  bf::LawSpec spec;
  std::vector<std::vector<double>> inputs;      // points to probe at
  std::vector<std::vector<double>> parameters;  // parameter vectors to probe at
};

bf::LawSpec expression_mu_of_I() {
  bf::LawSpec s{"expression"};
  s.response = "friction_coefficient";
  s.expression = "mu_s + (mu_2 - mu_s) / (1 + I_0 / inertial_number)";
  s.parameters = {"mu_s", "mu_2", "I_0"};
  s.columns = {"inertial_number"};
  return s;
}

std::vector<Probe> probes() {
  std::vector<Probe> out;
  const std::vector<std::vector<double>> dilute_x = {{1.0, 0.05, 0.9}, {2.3, 0.1, 0.7}, {1.4, 0.01, 0.95}};
  for (const char* theory : {"lun", "garzo-dufty"})
    for (const char* response : {"normalized_shear_stress", "normalized_pressure"}) {
      bf::LawSpec s{"aeff-dilute", response};
      s.kinetic_theory = theory;
      out.push_back({s, dilute_x, {{1.0, 2.0}, {0.7, 1.3}}});
      s.law = "stress-solid-fraction";
      s.form = "kinetic-theory";
      out.push_back({s, {{0.05, 0.9}, {0.3, 0.8}, {0.5, 0.95}}, {{1.0, 0.0}, {1.2, 0.8}}});
    }
  for (const char* g0 : {"lun-savage", "chialvo-sundaresan"}) {
    bf::LawSpec s{"stress-solid-fraction", "normalized_pressure", "kinetic-theory"};
    s.radial_distribution = g0;
    s.packing_limit = 0.62;
    out.push_back({s, {{0.05, 0.9}, {0.4, 0.8}, {0.6, 0.95}}, {{1.0, 0.0}, {1.2, 0.8}}});
    s.law = "aeff-dilute";
    out.push_back({s, dilute_x, {{1.0, 2.0}, {0.7, 1.3}}});
  }
  bf::LawSpec jam{"stress-solid-fraction", "normalized_pressure", "jamming"};
  out.push_back({jam, {{0.3}, {0.5}, {0.58}}, {{0.05, 0.6, 2.0}, {1.3, 0.63, 1.4}}});
  bf::LawSpec css{"stress-solid-fraction", "normalized_pressure", "chialvo-sun-sundaresan"};
  out.push_back({css, {{0.3}, {0.5}, {0.58}}, {{0.2, 0.6, 50.0}, {0.3, 0.62, 5.0}}});
  out.push_back({{"mu-of-I"}, {{1e-3}, {0.05}, {0.6}}, {{0.38, 0.64, 0.279}, {0.2, 0.9, 0.05}}});
  out.push_back({{"phi-of-I"}, {{1e-3}, {0.05}, {0.6}}, {{0.6, 0.3}, {0.58, 0.1}}});
  out.push_back({expression_mu_of_I(), {{1e-3}, {0.05}, {0.6}}, {{0.38, 0.64, 0.279}, {0.2, 0.9, 0.05}}});
  return out;
}

// Largest relative difference between the cost function's Jacobian (autodiff; central differences
// for the expression law) and a Richardson-extrapolated central difference of its residual.
// ceres::GradientChecker does the same, but its ProbeResults hold Eigen matrices across the library
// boundary, and our -march=native build aligns them differently from Debian's libceres (a crash).
double jacobian_error(const ceres::CostFunction& cost, std::vector<double> p) {
  const std::size_t k = p.size();
  std::vector<double> jacobian(k);
  double r0;
  double* jacobians[] = {jacobian.data()};
  const double* blocks[] = {p.data()};
  EXPECT_TRUE(cost.Evaluate(blocks, &r0, jacobians));
  auto residual = [&](std::size_t j, double h) {
    std::vector<double> q = p;
    q[j] += h;
    const double* b[] = {q.data()};
    double r;
    EXPECT_TRUE(cost.Evaluate(b, &r, nullptr));
    return r;
  };
  double worst = 0.0;
  for (std::size_t j = 0; j < k; ++j) {
    const double h = 1e-4 * std::max(std::abs(p[j]), 1e-2);
    const double d1 = (residual(j, h) - residual(j, -h)) / (2 * h);
    const double d2 = (residual(j, h / 2) - residual(j, -h / 2)) / h;
    const double numeric = (4 * d2 - d1) / 3;  // error O(h^4)
    worst = std::max(worst, std::abs(jacobian[j] - numeric) / std::max(std::abs(numeric), 1e-3 * std::abs(r0) + 1e-8));
  }
  return worst;
}

std::string title(const bf::LawSpec& s) {
  return s.law + (s.law == "stress-solid-fraction" ? "/" + s.form : "") +
         (s.law == "aeff-dilute" || (s.law == "stress-solid-fraction" && s.form == "kinetic-theory")
              ? "/" + s.kinetic_theory + "/" + s.radial_distribution
              : "") + " " +
         (s.response.empty() ? "" : s.response);
}

}  // namespace

TEST(FitLaws, GradientCheckOfEveryLaw) {
  double worst = 0.0;
  for (const Probe& probe : probes()) {
    const auto law = bf::make_law(probe.spec);
    double law_worst = 0.0;
    for (const auto& x : probe.inputs)
      for (auto p : probe.parameters) {
        // Residual at a y away from the prediction, so the relative check is not of a near-zero.
        const double f = law->predict(p.data(), x);
        std::unique_ptr<ceres::CostFunction> cost(law->residual(x, 1.5 * f + 0.1, 0.01 * std::abs(f) + 1e-3));
        const double err = jacobian_error(*cost, p);
        EXPECT_LT(err, 1e-6) << title(probe.spec);
        law_worst = std::max(law_worst, err);
      }
    std::printf("gradient check %-60s max relative error %.2e\n", title(probe.spec).c_str(), law_worst);
    worst = std::max(worst, law_worst);
  }
  std::printf("gradient check: worst relative error over all laws %.2e\n", worst);
}

TEST(FitLaws, ExpressionJacobianMatchesAutodiff) {
  const auto expression = bf::make_law(expression_mu_of_I());
  const auto builtin = bf::make_law({"mu-of-I"});
  EXPECT_EQ(expression->input_names(), std::vector<std::string>{"inertial_number"});
  double worst = 0.0;
  for (double I : {1e-3, 0.05, 0.6}) {
    std::vector<double> p = {0.38, 0.64, 0.279};
    EXPECT_NEAR(expression->predict(p.data(), {I}), builtin->predict(p.data(), {I}), 1e-14);
    std::unique_ptr<ceres::CostFunction> a(expression->residual({I}, 0.5, 0.01));
    std::unique_ptr<ceres::CostFunction> b(builtin->residual({I}, 0.5, 0.01));
    double ra, rb, ja[3], jb[3];
    double* jac_a[] = {ja};
    double* jac_b[] = {jb};
    const double* blocks[] = {p.data()};
    ASSERT_TRUE(a->Evaluate(blocks, &ra, jac_a));
    ASSERT_TRUE(b->Evaluate(blocks, &rb, jac_b));
    EXPECT_NEAR(ra, rb, 1e-10);
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(ja[k] - jb[k]) / std::max(1.0, std::abs(jb[k])));
  }
  std::printf("expression (central differences) vs autodiff Jacobian: max relative error %.2e\n", worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(FitLaws, MuOfIOnTheShearPlaneNormalStressTakesItsOwnInertialNumber) {
  // tau / sigma_yy is fitted against the inertial number on sigma_yy, with the same form.
  const auto mean = bf::make_law({"mu-of-I"});
  const auto plane = bf::make_law({"mu-of-I", "friction_coefficient_yy"});
  EXPECT_EQ(mean->response(), "friction_coefficient");
  EXPECT_EQ(mean->input_names(), std::vector<std::string>{"inertial_number"});
  EXPECT_EQ(plane->response(), "friction_coefficient_yy");
  EXPECT_EQ(plane->input_names(), std::vector<std::string>{"inertial_number_yy"});
  const std::vector<double> p = {0.38, 0.64, 0.279};
  EXPECT_EQ(plane->predict(p.data(), {0.05}), mean->predict(p.data(), {0.05}));
  EXPECT_THROW(bf::make_law({"mu-of-I", "inertial_number_yy"}), bf::FitInputError);
}

TEST(FitLaws, FormsMatchTheirFormulas) {
  using bf::KineticTheory;
  using bf::StressComponent;
  const double e = 0.9, nu = 0.05;
  const double sphere = bf::kinetic_theory_stress(nu, e, StressComponent::shear_stress, KineticTheory::lun_1984);
  // c = 1 at A* = 1 is the sphere baseline; A* = 2 with n = 2 a quarter of it.
  EXPECT_DOUBLE_EQ(bf::dilute_aeff_stress(nu, 1.0, e, StressComponent::shear_stress, KineticTheory::lun_1984,
                                          bf::DiluteAeffParameters<double>{1.0, 2.0}),
                   sphere);
  EXPECT_NEAR(bf::dilute_aeff_stress(nu, 2.0, e, StressComponent::shear_stress, KineticTheory::lun_1984,
                                     bf::DiluteAeffParameters<double>{1.0, 2.0}),
              sphere / 4, 1e-14 * sphere);
  EXPECT_DOUBLE_EQ(bf::corrected_kinetic_theory_stress(nu, e, StressComponent::shear_stress, KineticTheory::lun_1984,
                                                       bf::KineticTheoryCorrectionParameters<double>{1.0, 0.0}),
                   sphere);
  // Dilute limit of Lun's tau* (physics-references.md 5.2, derived):
  // tau* nu -> (5 sqrt(pi)/96)^(3/2) / [eta (2 - eta)]^(3/2) / [48 eta (1 - eta)/sqrt(pi)]^(1/2).
  const double pi = std::numbers::pi, eta = 0.5 * (1 + e), tiny = 1e-7;
  const double limit = std::pow(5 * std::sqrt(pi) / 96, 1.5) / std::pow(eta * (2 - eta), 1.5) /
                       std::sqrt(48 * eta * (1 - eta) / std::sqrt(pi));
  EXPECT_NEAR(bf::kinetic_theory_stress(tiny, e, StressComponent::shear_stress, KineticTheory::lun_1984) * tiny, limit,
              1e-5 * limit);
  EXPECT_NEAR(bf::jamming_stress(0.5, bf::JammingParameters<double>{0.05, 0.6, 2.0}), 0.05 / 0.01, 1e-12);
  // Blend: harmonic mean of the inertial branch (b/(phi_c - nu))^2 = 4 and a_int = 4.
  EXPECT_NEAR(bf::chialvo_sun_sundaresan_pressure(0.5, bf::ChialvoSunSundaresanParameters<double>{0.2, 0.6, 4.0}), 2.0,
              1e-12);
}
