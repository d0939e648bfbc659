// Coverage of the fitted confidence intervals: synthetic sweeps from known parameters plus
// Gaussian noise of known standard error, fitted 100 times per law. With correct weights and
// covariance, the 95% interval p +- 1.96 se holds the truth in ~95% of the trials and the 1-sigma
// interval in ~68%; we require >= 90% and 55-82% (binomial sd over 100 trials: 2.2% and 4.7%).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "bagnold/fitting/fit.h"
#include "../support/synthetic_sweep.h"

namespace bf = bagnold::fitting;
using bagnold::test::along;
using bagnold::test::linspace;
using bagnold::test::logspace;
using bagnold::test::SyntheticPoint;

namespace {

struct Case {
  bf::LawSpec spec;
  std::vector<double> truth;
  std::vector<SyntheticPoint> points;
  std::function<double(double)> sigma;
};

struct Coverage {
  std::vector<double> in_1sigma, in_2sigma;  // fraction per parameter
  std::vector<double> z_mean;                // mean (p - truth)/se: bias check
};

Coverage coverage(const Case& c, int trials, std::vector<std::string>* names = nullptr) {
  const auto law = bf::make_law(c.spec);
  const std::size_t k = c.truth.size();
  Coverage out{std::vector<double>(k), std::vector<double>(k), std::vector<double>(k)};
  for (int t = 0; t < trials; ++t) {
    std::mt19937_64 rng(1000 + t);
    const bf::DataTable table = bagnold::test::synthetic_table(*law, c.truth, c.points, c.sigma, rng);
    const bf::Selection sel = bf::select_points(table, *law, {});
    const bf::FitResult r = bf::fit(*law, sel.data);
    for (std::size_t j = 0; j < k; ++j) {
      const double z = (r.values[j] - c.truth[j]) / r.standard_errors[j];
      out.in_1sigma[j] += std::abs(z) <= 1.0 ? 1.0 / trials : 0.0;
      out.in_2sigma[j] += std::abs(z) <= 1.959964 ? 1.0 / trials : 0.0;
      out.z_mean[j] += z / trials;
    }
  }
  if (names) *names = law->parameter_names();
  return out;
}

void expect_coverage(const std::string& title, const Case& c) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> names;
  const Coverage cov = coverage(c, 100, &names);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (std::size_t j = 0; j < names.size(); ++j) {
    std::printf("%-34s %-6s  in 1-sigma %.2f  in 95%% %.2f  mean z %+.2f\n", title.c_str(), names[j].c_str(),
                cov.in_1sigma[j], cov.in_2sigma[j], cov.z_mean[j]);
    EXPECT_GE(cov.in_2sigma[j], 0.90) << title << " " << names[j];
    EXPECT_GE(cov.in_1sigma[j], 0.55) << title << " " << names[j];
    EXPECT_LE(cov.in_1sigma[j], 0.82) << title << " " << names[j];
    EXPECT_LT(std::abs(cov.z_mean[j]), 0.4) << title << " " << names[j] << ": biased";
  }
  std::printf("%-34s 100 fits in %.3f s\n", title.c_str(), seconds);
}

auto relative(double fraction) {
  return [fraction](double f) { return fraction * std::abs(f); };
}

}  // namespace

TEST(FitCoverage, MuOfI) {
  Case c{{"mu-of-I"}, {0.38, 0.64, 0.279}, along("inertial_number", logspace(1e-3, 0.5, 15)),
         [](double) { return 0.005; }};
  expect_coverage("mu-of-I", c);
}

TEST(FitCoverage, PhiOfI) {
  Case c{{"phi-of-I"}, {0.6, 0.3}, along("inertial_number", linspace(0.01, 0.4, 12)), [](double) { return 0.002; }};
  expect_coverage("phi-of-I", c);
}

TEST(FitCoverage, DiluteAeffLaw) {
  std::vector<SyntheticPoint> points;
  for (double nu : {0.02, 0.05, 0.1})
    for (double a : {1.0, 1.2, 1.5, 2.0, 2.5}) points.push_back({{{"solid_fraction", nu}, {"a_eff", a}}});
  bf::LawSpec spec{"aeff-dilute"};
  expect_coverage("aeff-dilute (Lun)", Case{spec, {1.0, 2.0}, points, relative(0.03)});
  spec.kinetic_theory = "garzo-dufty";
  spec.response = "normalized_pressure";
  expect_coverage("aeff-dilute (Garzo-Dufty, pressure)", Case{spec, {0.9, 1.7}, points, relative(0.03)});
}

TEST(FitCoverage, KineticTheoryCorrection) {
  bf::LawSpec spec{"stress-solid-fraction"};
  spec.form = "kinetic-theory";
  expect_coverage("stress-nu kinetic-theory",
                  Case{spec, {1.1, 0.5}, along("solid_fraction", linspace(0.05, 0.5, 10)), relative(0.03)});
  spec.radial_distribution = "chialvo-sundaresan";
  spec.packing_limit = 0.62;
  expect_coverage("stress-nu kinetic-theory (CS g0)",
                  Case{spec, {0.8, -0.4}, along("solid_fraction", linspace(0.05, 0.58, 10)), relative(0.03)});
}

TEST(FitCoverage, JammingDivergence) {
  bf::LawSpec spec{"stress-solid-fraction"};
  spec.form = "jamming";
  spec.response = "normalized_pressure";
  expect_coverage("stress-nu jamming",
                  Case{spec, {0.05, 0.60, 2.0}, along("solid_fraction", linspace(0.30, 0.57, 12)), relative(0.03)});
}

TEST(FitCoverage, ChialvoSunSundaresanBlend) {
  bf::LawSpec spec{"stress-solid-fraction"};
  spec.form = "chialvo-sun-sundaresan";
  expect_coverage("stress-nu chialvo-sun-sundaresan",
                  Case{spec, {0.2, 0.60, 50.0}, along("solid_fraction", linspace(0.40, 0.59, 12)), relative(0.03)});
}

TEST(FitCoverage, ExpressionWithNumericDerivatives) {
  bf::LawSpec spec{"expression"};
  spec.response = "friction_coefficient";
  spec.expression = "mu_s + (mu_2 - mu_s) / (1 + I_0 / inertial_number)";
  spec.parameters = {"mu_s", "mu_2", "I_0"};
  spec.columns = {"inertial_number", "friction", "diameter"};
  Case c{spec, {0.38, 0.64, 0.279}, along("inertial_number", logspace(1e-3, 0.5, 15)), [](double) { return 0.005; }};
  expect_coverage("expression mu(I)", c);
}

// The exponent of the dilute law is fitted, not assumed: data made with n = 1.5 reject n = 2.
TEST(FitCoverage, DiluteExponentIsTestedNotAssumed) {
  std::vector<SyntheticPoint> points;
  for (double nu : {0.02, 0.05, 0.1})
    for (double a : {1.0, 1.2, 1.5, 2.0, 2.5}) points.push_back({{{"solid_fraction", nu}, {"a_eff", a}}});
  const auto law = bf::make_law({"aeff-dilute"});
  int rejected = 0;
  for (int t = 0; t < 100; ++t) {
    std::mt19937_64 rng(5000 + t);
    const auto table = bagnold::test::synthetic_table(*law, {1.0, 1.5}, points, relative(0.03), rng);
    const bf::FitResult r = bf::fit(*law, bf::select_points(table, *law, {}).data);
    rejected += std::abs(r.values[1] - 2.0) / r.standard_errors[1] > 1.959964;
  }
  std::printf("n = 1.5 data: n = 2 rejected at 95%% in %d of 100 trials\n", rejected);
  EXPECT_GE(rejected, 95);
}

// The bootstrap over points agrees with the covariance's standard errors when the model holds.
TEST(FitCoverage, BootstrapAgreesWithCovariance) {
  const auto law = bf::make_law({"mu-of-I"});
  const auto points = along("inertial_number", logspace(1e-3, 0.5, 20));
  std::vector<double> ratio(3);
  const int trials = 10;
  for (int t = 0; t < trials; ++t) {
    std::mt19937_64 rng(9000 + t);
    const auto table = bagnold::test::synthetic_table(*law, {0.38, 0.64, 0.279}, points, [](double) { return 0.005; }, rng);
    bf::FitOptions options;
    options.bootstrap_samples = 200;
    options.seed = t + 1;
    const bf::FitResult r = bf::fit(*law, bf::select_points(table, *law, {}).data, options);
    ASSERT_EQ(r.bootstrap_standard_errors.size(), 3u);
    EXPECT_GE(r.bootstrap_successes, 190);
    for (int j = 0; j < 3; ++j) ratio[j] += r.bootstrap_standard_errors[j] / r.standard_errors[j] / trials;
  }
  for (int j = 0; j < 3; ++j) {
    std::printf("bootstrap / covariance stderr, parameter %d: mean ratio %.3f over %d fits\n", j, ratio[j], trials);
    EXPECT_GT(ratio[j], 0.7);
    EXPECT_LT(ratio[j], 1.4);
  }
}

// Errors in the abscissa (the measured inertial number scatters too): the effective variance keeps
// the intervals honest; ignoring the abscissa errors makes them too narrow.
TEST(FitCoverage, AbscissaErrorsByEffectiveVariance) {
  const auto law = bf::make_law({"mu-of-I"});
  const std::vector<double> truth = {0.38, 0.64, 0.279};
  const auto I = logspace(1e-3, 0.5, 15);
  std::vector<double> with(3), without(3);
  const int trials = 100;
  for (int t = 0; t < trials; ++t) {
    std::mt19937_64 rng(20000 + t);
    bf::DataTable table = bagnold::test::synthetic_table(*law, truth, along("inertial_number", I),
                                                         [](double) { return 0.002; }, rng);
    std::normal_distribution<double> gauss(0.0, 1.0);
    auto& measured = table.columns[std::find(table.names.begin(), table.names.end(), "inertial_number") -
                                   table.names.begin()];
    std::vector<double> sx;
    for (double& x : measured) {
      sx.push_back(0.1 * x);
      x += sx.back() * gauss(rng);
    }
    table.add("inertial_number_stderr", sx);
    bf::SelectionOptions select;
    select.abscissa_errors = true;
    const bf::FitData data = bf::select_points(table, *law, select).data;
    ASSERT_EQ(data.sigma_x.size(), data.size());
    bf::FitOptions options;
    options.abscissa_errors = true;
    const bf::FitResult r = bf::fit(*law, data, options);
    const bf::FitResult naive = bf::fit(*law, data);
    for (int j = 0; j < 3; ++j) {
      with[j] += std::abs(r.values[j] - truth[j]) <= 1.959964 * r.standard_errors[j] ? 1.0 / trials : 0.0;
      without[j] += std::abs(naive.values[j] - truth[j]) <= 1.959964 * naive.standard_errors[j] ? 1.0 / trials : 0.0;
    }
  }
  for (int j = 0; j < 3; ++j) {
    std::printf("abscissa errors, parameter %d: in 95%% %.2f with effective variance, %.2f ignoring them\n", j, with[j],
                without[j]);
    EXPECT_GE(with[j], 0.90);
  }
  EXPECT_LT(*std::min_element(without.begin(), without.end()), 0.85);
}
