// Fits that cannot determine their parameters fail with a message that says why (never NaN
// parameters); row selection, filters, the CSV table and the closure.json round trip of a fit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "bagnold/fitting/closure_file.h"
#include "bagnold/fitting/closure_laws.h"
#include "bagnold/fitting/closure_validity.h"
#include "bagnold/fitting/fit.h"
#include "../support/synthetic_sweep.h"

namespace bf = bagnold::fitting;
using bagnold::test::along;
using bagnold::test::logspace;

namespace {

bf::DataTable mu_table(const std::vector<double>& I, std::uint64_t seed = 1, double sigma = 0.005) {
  const auto law = bf::make_law({"mu-of-I"});
  std::mt19937_64 rng(seed);
  return bagnold::test::synthetic_table(*law, {0.38, 0.64, 0.279}, along("inertial_number", I),
                                        [=](double) { return sigma; }, rng);
}

std::vector<double>& column(bf::DataTable& t, const std::string& name) {
  return t.columns[static_cast<std::size_t>(std::find(t.names.begin(), t.names.end(), name) - t.names.begin())];
}

// The message of the FitInputError that fitting the table throws ("" if it does not throw).
std::string input_error(const bf::LawSpec& spec, const bf::DataTable& t) {
  const auto law = bf::make_law(spec);
  try {
    const bf::FitResult r = bf::fit(*law, bf::select_points(t, *law, {}).data);
    for (double v : r.values) EXPECT_TRUE(std::isfinite(v));
  } catch (const bf::FitInputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FitErrors, TooFewPoints) {
  const std::string e = input_error({"mu-of-I"}, mu_table({0.01, 0.1, 0.3}));
  EXPECT_NE(e.find("too few points: 3 point(s) for 3 parameters (mu_s, mu_2, I_0)"), std::string::npos) << e;
}

TEST(FitErrors, AllPointsAtOneInertialNumber) {
  const std::string e = input_error({"mu-of-I"}, mu_table(std::vector<double>(10, 0.1)));
  EXPECT_NE(e.find("degenerate data"), std::string::npos) << e;
  EXPECT_NE(e.find("1 distinct value(s) of inertial_number"), std::string::npos) << e;
}

TEST(FitErrors, AllResponsesEqual) {
  bf::DataTable t = mu_table(logspace(1e-3, 0.5, 10));
  for (double& y : column(t, "friction_coefficient")) y = 0.4;
  const std::string e = input_error({"mu-of-I"}, t);
  EXPECT_NE(e.find("degenerate data: all 10 points have friction_coefficient = 0.4 exactly"), std::string::npos) << e;
}

TEST(FitErrors, SphereOnlyDataCannotFitTheAeffExponent) {
  const auto law = bf::make_law({"aeff-dilute"});
  std::mt19937_64 rng(3);
  const auto t = bagnold::test::synthetic_table(*law, {1.0, 2.0}, along("solid_fraction", {0.02, 0.05, 0.08, 0.1}),
                                                [](double f) { return 0.03 * f; }, rng);
  const std::string e = input_error({"aeff-dilute"}, t);
  EXPECT_NE(e.find("1 distinct value(s) of a_eff"), std::string::npos) << e;
}

TEST(FitErrors, RankDeficientJacobianNamesTheCombination) {
  bf::LawSpec spec{"expression", "friction_coefficient"};
  spec.expression = "a * b * inertial_number + 0.3";  // only the product a b is determined
  spec.parameters = {"a", "b"};
  spec.columns = {"inertial_number"};
  const std::string e = input_error(spec, mu_table(logspace(1e-3, 0.5, 10)));
  EXPECT_NE(e.find("rank-deficient fit"), std::string::npos) << e;
  EXPECT_NE(e.find(" a"), std::string::npos) << e;
  EXPECT_NE(e.find(" b"), std::string::npos) << e;
}

TEST(FitErrors, ParameterTheDataDoNotTouch) {
  bf::LawSpec spec{"expression", "friction_coefficient"};
  spec.expression = "a * inertial_number + 0 * b";
  spec.parameters = {"a", "b"};
  spec.columns = {"inertial_number"};
  const std::string e = input_error(spec, mu_table(logspace(1e-3, 0.5, 10)));
  EXPECT_NE(e.find("no point depends on parameter b"), std::string::npos) << e;
}

TEST(FitErrors, NonPositiveStandardError) {
  bf::DataTable t = mu_table(logspace(1e-3, 0.5, 10));
  column(t, "friction_coefficient_stderr")[4] = 0.0;
  const std::string e = input_error({"mu-of-I"}, t);
  EXPECT_NE(e.find("row 4 has standard error 0"), std::string::npos) << e;
}

TEST(FitErrors, MissingColumnListsThePresentOnes) {
  bf::DataTable t = mu_table(logspace(1e-3, 0.5, 10));
  const std::string e = input_error({"phi-of-I"}, t);  // no solid_fraction column
  EXPECT_NE(e.find("no column 'solid_fraction'"), std::string::npos) << e;
  EXPECT_NE(e.find("inertial_number"), std::string::npos) << e;
}

TEST(FitErrors, ElasticSpheresHaveNoKineticBaseline) {
  const auto law = bf::make_law({"aeff-dilute"});
  std::vector<bagnold::test::SyntheticPoint> points;
  for (double a : {1.0, 1.5, 2.0, 2.5}) points.push_back({{{"a_eff", a}, {"solid_fraction", 0.05}}});
  std::mt19937_64 rng(3);
  bf::DataTable t = bagnold::test::synthetic_table(*law, {1.0, 2.0}, points, [](double f) { return 0.03 * f; }, rng);
  column(t, "restitution")[2] = 1.0;
  const std::string e = input_error({"aeff-dilute"}, t);
  EXPECT_NE(e.find("restitution 1"), std::string::npos) << e;
}

TEST(FitErrors, BadLawSpecifications) {
  auto message = [](const bf::LawSpec& s) {
    try {
      bf::make_law(s);
    } catch (const bf::FitInputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({"mu-of-X"}).find("unknown law 'mu-of-X'"), std::string::npos);
  EXPECT_NE(message({"mu-of-I", "solid_fraction"}).find("fits friction_coefficient"), std::string::npos);
  EXPECT_NE(message({"stress-solid-fraction", "", "jam"}).find("unknown stress-solid-fraction form"), std::string::npos);
  bf::LawSpec s{"expression", "friction_coefficient"};
  s.parameters = {"a"};
  s.columns = {"inertial_number"};
  s.expression = "a * (inertial_number";
  EXPECT_NE(message(s).find("cannot parse expression"), std::string::npos) << message(s);
  s.expression = "a * shear_rate";
  EXPECT_NE(message(s).find("cannot parse expression"), std::string::npos) << message(s);
  s.expression = "2 * inertial_number";
  EXPECT_NE(message(s).find("does not use parameter 'a'"), std::string::npos) << message(s);
  s.parameters = {"inertial_number"};
  EXPECT_NE(message(s).find("also a column"), std::string::npos) << message(s);
}

TEST(FitErrors, NoConvergenceIsANumericalFailure) {
  const auto law = bf::make_law({"mu-of-I"});
  const bf::DataTable t = mu_table(logspace(1e-3, 0.5, 10));
  bf::FitOptions options;
  options.max_iterations = 1;
  options.initial_values = {5.0, -3.0, 100.0};
  EXPECT_THROW(bf::fit(*law, bf::select_points(t, *law, {}).data, options), bf::FitError);
}

TEST(FitSelection, FilterAndSkippedRows) {
  const auto conditions = bf::parse_filter("friction = 0.5; aspect_ratio >= 2, restitution != 0.9");
  ASSERT_EQ(conditions.size(), 3u);
  EXPECT_EQ(conditions[1].column, "aspect_ratio");
  EXPECT_EQ(conditions[1].op, ">=");
  EXPECT_TRUE(conditions[0].accepts(0.5 + 1e-12));
  EXPECT_FALSE(conditions[0].accepts(0.51));
  EXPECT_THROW(bf::parse_filter("friction ~ 0.5"), bf::FitInputError);
  EXPECT_THROW(bf::parse_filter("friction = half"), bf::FitInputError);

  bf::DataTable t = mu_table(logspace(1e-3, 0.5, 10));
  column(t, "status")[0] = 1;
  column(t, "converged")[1] = 0;
  column(t, "friction")[2] = 0.3;
  column(t, "friction_coefficient")[3] = std::nan("");
  const auto law = bf::make_law({"mu-of-I"});
  bf::SelectionOptions options;
  options.filter = bf::parse_filter("friction = 0.5");
  const bf::Selection sel = bf::select_points(t, *law, options);
  EXPECT_EQ(sel.data.size(), 6u);
  EXPECT_EQ(sel.failed, 1u);
  EXPECT_EQ(sel.unconverged, 1u);
  EXPECT_EQ(sel.filtered, 1u);
  EXPECT_EQ(sel.non_finite, 1u);
  EXPECT_EQ(sel.data.rows.front(), 4u);
  options.use_unconverged = true;
  EXPECT_EQ(bf::select_points(t, *law, options).data.size(), 7u);
}

TEST(FitSelection, RobustLossResistsAnOutlier) {
  bf::DataTable t = mu_table(logspace(1e-3, 0.5, 20), 7);
  column(t, "friction_coefficient")[18] += 0.2;  // a 40-sigma outlier
  const auto law = bf::make_law({"mu-of-I"});
  const bf::FitData data = bf::select_points(t, *law, {}).data;
  const bf::FitResult plain = bf::fit(*law, data);
  bf::FitOptions robust;
  robust.robust_loss = "cauchy";
  const bf::FitResult r = bf::fit(*law, data, robust);
  EXPECT_LT(std::abs(r.values[1] - 0.64), std::abs(plain.values[1] - 0.64));
  EXPECT_LT(std::abs(r.values[1] - 0.64) / r.standard_errors[1], 3.0);
  EXPECT_GT(plain.chi2_reduced, 10.0);
}

TEST(FitTable, CsvRoundTripAndErrors) {
  const auto dir = std::filesystem::temp_directory_path();
  const bf::DataTable t = mu_table(logspace(1e-3, 0.5, 5));
  bf::write_csv_table(t, dir / "bagnold_test_table.csv");
  const bf::DataTable back = bf::read_csv_table(dir / "bagnold_test_table.csv");
  EXPECT_EQ(back.names, t.names);
  EXPECT_EQ(back.columns, t.columns);  // 17 digits round-trip exactly
  // A text column (quoted, with a comma) is set aside; asking for it names the first text value.
  std::ofstream(dir / "bagnold_test_bad.csv") << "# comment\na,b,error\n1,2,\n\n3,x,\"diverged, dt too large\"\n";
  const bf::DataTable mixed = bf::read_csv_table(dir / "bagnold_test_bad.csv");
  EXPECT_EQ(mixed.names, std::vector<std::string>{"a"});
  EXPECT_EQ(mixed.column("a"), (std::vector<double>{1, 3}));
  EXPECT_EQ(mixed.non_numeric.count("error"), 1u);
  try {
    mixed.column("b");
    FAIL() << "no error";
  } catch (const bf::FitInputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 5: column 'b' holds \"x\""), std::string::npos) << e.what();
  }
  std::ofstream(dir / "bagnold_test_bad.csv") << "a,b\n1,2,3\n";
  EXPECT_THROW(bf::read_csv_table(dir / "bagnold_test_bad.csv"), bf::FitInputError);
}

TEST(FitTable, ClosureOfAFitRoundTrips) {
  const auto law = bf::make_law({"mu-of-I"});
  const bf::DataTable t = mu_table(logspace(1e-3, 0.5, 12));
  bf::FitOptions options;
  options.bootstrap_samples = 50;
  const bf::FitResult r = bf::fit(*law, bf::select_points(t, *law, {}).data, options);
  bf::Closure c;
  c.law = law->name();
  c.parameter_order = r.names;
  for (std::size_t k = 0; k < r.names.size(); ++k)
    c.parameters[r.names[k]] = {r.values[k], r.standard_errors[k], r.bootstrap_standard_errors[k]};
  c.covariance = r.covariance;
  c.options = law->options();
  c.validity["inertial_number"] = {1e-3, 0.5};
  c.chi2_reduced = r.chi2_reduced;
  c.points = static_cast<int>(r.points);
  const auto path = std::filesystem::temp_directory_path() / "bagnold_test_fit_closure.json";
  bf::write_closure(c, path);
  const bf::Closure back = bf::read_closure(path);
  EXPECT_EQ(back.parameter_order, c.parameter_order);
  for (const auto& n : r.names) {
    EXPECT_DOUBLE_EQ(back.parameters.at(n).value, c.parameters.at(n).value);
    EXPECT_DOUBLE_EQ(back.parameters.at(n).standard_error, c.parameters.at(n).standard_error);
    EXPECT_DOUBLE_EQ(back.parameters.at(n).bootstrap_standard_error, c.parameters.at(n).bootstrap_standard_error);
    EXPECT_GT(back.parameters.at(n).bootstrap_standard_error, 0.0);
  }
  EXPECT_EQ(back.covariance, c.covariance);
  EXPECT_EQ(back.options.at("response"), "friction_coefficient");
  EXPECT_EQ(back.points, 12);
  // The continuum side's view: the parameter struct of the law, and a clear error for another law.
  const bf::MuOfIParameters<double> p = bf::mu_of_I_parameters(back);
  EXPECT_EQ(p.I_0, c.parameters.at("I_0").value);
  EXPECT_THROW(bf::phi_of_I_parameters(back), bf::ClosureFileError);
  EXPECT_THROW(bf::stress_component(back), bf::ClosureFileError);
}

TEST(FitTable, ValidityWarnsOnceAndCounts) {
  bf::Closure c;
  c.law = "mu-of-I";
  c.validity["inertial_number"] = {1e-3, 0.5};
  std::vector<std::string> warnings;
  bf::ClosureValidity v(c, [&](const std::string& m) { warnings.push_back(m); });
  EXPECT_TRUE(v.check("inertial_number", 0.1));
  EXPECT_FALSE(v.check("inertial_number", 0.9));
  EXPECT_FALSE(v.check("inertial_number", 1e-5));
  EXPECT_TRUE(v.check("solid_fraction", 0.7));  // no range recorded: inside
  EXPECT_EQ(v.outside("inertial_number"), 2u);
  EXPECT_EQ(v.outside(), 2u);
  EXPECT_EQ(v.checked(), 4u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("inertial_number = 0.9, outside the fitted range [0.001, 0.5]"), std::string::npos)
      << warnings[0];
}
