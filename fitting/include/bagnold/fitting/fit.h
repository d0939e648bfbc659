/**
 * @file
 * @brief Weighted least-squares fits of closure laws to sweep tables with Ceres: parameter
 *        covariance (ceres::Covariance), reduced chi-square, AIC/BIC, an optional robust loss,
 *        bounds and a bootstrap over points as a check on the covariance.
 *
 * The residual of point i is r_i = (y_i - f(x_i; p)) / s_i with s_i the DEM standard error of y_i,
 * so chi^2 = sum r_i^2 and, when the s_i are right and the law holds, chi^2 / (n - k) ~ 1 and the
 * covariance (J^T J)^-1 is that of the parameters ("absolute sigma"). With `scale_covariance` it is
 * multiplied by chi^2_reduced (the usual choice when the s_i are only relative weights).
 *
 * Errors: FitInputError (data_table.h) when the data cannot determine the parameters (too few
 * points, all points equal, non-positive standard errors, a parameter the data cannot identify as
 * the Jacobian shows); FitError when the numerics fail (no convergence, non-finite values).
 * Neither ever returns NaN parameters.
 */
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bagnold/fitting/data_table.h"

namespace ceres {
class CostFunction;
}

namespace bagnold::fitting {

class FitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The points a fit uses: per point the law's inputs (in Law::input_names order), the response
/// y and its standard error.
struct FitData {
  std::vector<std::string> input_names;
  std::vector<std::vector<double>> inputs;  // inputs[i][k]: point i, input k
  std::vector<double> y;
  std::vector<double> sigma;
  std::vector<double> sigma_x;    // standard error of the first input; empty when not used
  std::vector<std::size_t> rows;  // row of the sweep table each point came from
  std::size_t size() const { return y.size(); }
};

struct ParameterBound {
  double lower = -1e300;
  double upper = 1e300;
};

/// A closure law as the fitter sees it. Built-in laws wrap the templated forms of closure_forms.h
/// and granular_rheology.h with Ceres autodiff; the expression law uses numeric derivatives.
class Law {
 public:
  virtual ~Law() = default;
  /// closure.json "law": aeff-dilute, stress-solid-fraction, mu-of-I, phi-of-I, expression.
  virtual std::string name() const = 0;
  virtual std::vector<std::string> parameter_names() const = 0;
  /// Sweep-table columns the law reads per point; the first is the abscissa of the report plot.
  virtual std::vector<std::string> input_names() const = 0;
  /// The fitted column (its standard error is the column + "_stderr").
  virtual std::string response() const = 0;
  /// Starting values from the data (used unless the user gives initial values).
  virtual std::vector<double> initial_values(const FitData& data) const = 0;
  /// Throws FitInputError when the data lie outside the law's domain (e.g. restitution 1 for a
  /// kinetic-theory baseline).
  virtual void check(const FitData& data) const;
  /// Physical bounds, possibly from the data (nu_c above every fitted nu).
  virtual std::vector<ParameterBound> bounds(const FitData& data) const;
  /// Fewest distinct values of the first input that can determine the parameters; 0 skips the check.
  virtual std::size_t min_distinct_abscissae() const { return parameter_names().size(); }
  /// Residual (y - f(x; p)) / sigma of one point, for one parameter block of size k.
  virtual ceres::CostFunction* residual(const std::vector<double>& x, double y, double sigma) const = 0;
  virtual double predict(const double* parameters, const std::vector<double>& x) const = 0;
  /// Law settings written to closure.json "options" (response, form, kinetic theory, expression).
  virtual std::map<std::string, std::string> options() const;
  /// The formula in words, for the report.
  virtual std::string formula() const = 0;
};

struct LawSpec {
  LawSpec() = default;
  LawSpec(std::string law_name, std::string response_column = "", std::string form_name = "kinetic-theory")
      : law(std::move(law_name)), response(std::move(response_column)), form(std::move(form_name)) {}
  std::string law;                  // aeff-dilute | stress-solid-fraction | mu-of-I | phi-of-I | expression
  std::string response;             // empty: the law's default column
  std::string form = "kinetic-theory";  // stress-solid-fraction: kinetic-theory | jamming | chialvo-sun-sundaresan
  std::string kinetic_theory = "lun";   // lun | garzo-dufty
  std::string radial_distribution = "carnahan-starling";  // | lun-savage | chialvo-sundaresan
  double packing_limit = 0.64;                             // nu_max or phi_c of that g0
  std::string expression;           // law expression: right-hand side in columns and parameters
  std::vector<std::string> parameters;  // law expression: parameter names
  std::vector<std::string> columns;     // law expression: the table's column names (the variables it may use)
};

/// Builds a law (throws FitInputError for an unknown law/form/response or a bad expression).
std::unique_ptr<Law> make_law(const LawSpec& spec);

struct SelectionOptions {
  std::vector<RowCondition> filter;
  bool use_unconverged = false;  // rows with converged = 0 are skipped unless set
  bool weighted = true;          // false: unit standard errors (the covariance is then chi2-scaled)
  bool abscissa_errors = false;  // read the first input's standard error (column + "_stderr") too
};

/// Rows kept and why the others were dropped.
struct Selection {
  FitData data;
  std::size_t failed = 0, unconverged = 0, filtered = 0, non_finite = 0;
};

/// Picks the rows of the table the fit uses: status 0, converged (unless allowed), passing the
/// filter, with finite inputs, response and standard error.
Selection select_points(const DataTable& table, const Law& law, const SelectionOptions& options);

struct FitOptions {
  std::vector<double> initial_values;  // empty: Law::initial_values
  std::string robust_loss = "none";    // none | huber | cauchy | soft-l1 (scale in units of sigma)
  double robust_scale = 2.0;
  bool scale_covariance = false;
  int bootstrap_samples = 0;
  std::uint64_t seed = 1;
  int max_iterations = 500;
  /// Propagate FitData::sigma_x by the effective variance method (Orear 1982): the weight of
  /// point i is 1 / (s_i^2 + (df/dx)^2 sx_i^2), df/dx at the current fit, iterated to a fixed point.
  bool abscissa_errors = false;
};

struct FitResult {
  std::vector<std::string> names;
  std::vector<double> values;
  std::vector<double> standard_errors;
  std::vector<std::vector<double>> covariance;
  std::vector<std::vector<double>> correlation;
  std::vector<bool> at_bound;  // the parameter ended on a bound: its covariance is not reliable
  double chi2 = 0.0;           // sum of squared weighted residuals (without the robust loss)
  int dof = 0;                 // points - parameters
  double chi2_reduced = 0.0;
  // -2 ln L + 2k and -2 ln L + k ln n, with -2 ln L = chi2 (known standard errors) or n ln(chi2/n)
  // (scale_covariance: relative weights), up to a constant common to all laws on the same points.
  double aic = 0.0;
  double bic = 0.0;
  std::size_t points = 0;
  int iterations = 0;
  std::string solver_report;
  // Bootstrap over points (empty when not requested or fewer than 10 refits converged): half the
  // 15.9-84.1 percentile range of the refitted values, one standard error for a Gaussian.
  std::vector<double> bootstrap_standard_errors;
  std::vector<double> effective_sigma;  // abscissa_errors: sqrt(s^2 + (df/dx)^2 sx^2) per point
  int bootstrap_successes = 0;
  int bootstrap_samples = 0;
};

/// Fits the law to the data (throws FitInputError or FitError; see the file comment). With
/// abscissa_errors, FitResult::effective_sigma holds the weights' standard errors used.
FitResult fit(const Law& law, const FitData& data, const FitOptions& options = {});

/// Value and one-sigma band of the fitted law at x (delta method: g^T C g, g = df/dp by central
/// differences).
struct Prediction {
  double value = 0.0;
  double standard_error = 0.0;
};
Prediction predict(const Law& law, const FitResult& fit, const std::vector<double>& x);

}  // namespace bagnold::fitting
