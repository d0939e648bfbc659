#include "bagnold/fitting/fit.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <sstream>

namespace bagnold::fitting {

namespace {

std::string number(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

ceres::LossFunction* make_loss(const std::string& name, double scale) {
  if (name == "none") return nullptr;
  if (name == "huber") return new ceres::HuberLoss(scale);
  if (name == "cauchy") return new ceres::CauchyLoss(scale);
  if (name == "soft-l1") return new ceres::SoftLOneLoss(scale);
  throw FitInputError("unknown robust loss '" + name + "' (none | huber | cauchy | soft-l1)");
}

struct Solved {
  std::vector<double> p;
  ceres::Solver::Summary summary;
};

// One solve of the weighted problem over the given points (indices into data, repeats allowed).
// The problem is returned so the caller can evaluate the Jacobian and covariance at the solution.
std::unique_ptr<ceres::Problem> build_and_solve(const Law& law, const FitData& data, const std::vector<std::size_t>& points,
                                                const std::vector<ParameterBound>& bounds, const FitOptions& options,
                                                std::vector<double>& p, ceres::Solver::Summary& summary) {
  auto problem = std::make_unique<ceres::Problem>();
  for (std::size_t i : points)
    problem->AddResidualBlock(law.residual(data.inputs[i], data.y[i], data.sigma[i]),
                              make_loss(options.robust_loss, options.robust_scale), p.data());
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (bounds[k].lower > -1e299) problem->SetParameterLowerBound(p.data(), static_cast<int>(k), bounds[k].lower);
    if (bounds[k].upper < 1e299) problem->SetParameterUpperBound(p.data(), static_cast<int>(k), bounds[k].upper);
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = 1e-12;
  solver.gradient_tolerance = 1e-14;
  solver.parameter_tolerance = 1e-12;
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  ceres::Solve(solver, problem.get(), &summary);
  return problem;
}

bool solver_succeeded(const ceres::Solver::Summary& s, const std::vector<double>& p) {
  if (s.termination_type != ceres::CONVERGENCE && s.termination_type != ceres::USER_SUCCESS) return false;
  return std::all_of(p.begin(), p.end(), [](double x) { return std::isfinite(x); });
}

std::size_t distinct_values(const FitData& d, std::size_t k) {
  std::vector<double> v;
  for (const auto& x : d.inputs) v.push_back(x[k]);
  std::sort(v.begin(), v.end());
  std::size_t n = v.empty() ? 0 : 1;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (std::abs(v[i] - v[i - 1]) > 1e-12 * std::max(std::abs(v[i]), std::abs(v[i - 1]))) ++n;
  return n;
}

// Data checks before any solve: enough points, positive standard errors, something to fit.
void check_data(const Law& law, const FitData& data) {
  const auto names = law.parameter_names();
  const std::size_t k = names.size();
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  if (data.size() <= k)
    throw FitInputError("too few points: " + std::to_string(data.size()) + " point(s) for " + std::to_string(k) +
                        " parameters (" + list + "); a fit needs more points than parameters (check Fit/Filter "
                        "and the failed or unconverged rows of the sweep)");
  for (std::size_t i = 0; i < data.size(); ++i)
    if (!(data.sigma[i] > 0.0) || !std::isfinite(data.sigma[i]))
      throw FitInputError("row " + std::to_string(data.rows[i]) + " has standard error " + number(data.sigma[i]) +
                          " for " + law.response() + ": weights need positive standard errors (or Fit/Weights = none)");
  const double y0 = data.y[0];
  if (std::all_of(data.y.begin(), data.y.end(), [&](double y) { return y == y0; }))
    throw FitInputError("degenerate data: all " + std::to_string(data.size()) + " points have " + law.response() +
                        " = " + number(y0) + " exactly; there is nothing to fit");
  const std::size_t need = law.min_distinct_abscissae();
  if (need > 0 && !data.input_names.empty()) {
    const std::size_t distinct = distinct_values(data, 0);
    if (distinct < need)
      throw FitInputError("degenerate data: the " + std::to_string(data.size()) + " points have " +
                          std::to_string(distinct) + " distinct value(s) of " + data.input_names[0] + " (" +
                          number(data.inputs[0][0]) + (distinct > 1 ? ", ..." : "") + "); the " + std::to_string(k) +
                          " parameters (" + list + ") need at least " + std::to_string(need));
  }
  law.check(data);
}

// Rank test of the weighted Jacobian at the solution: names the parameter combination the data
// cannot determine.
void check_rank(ceres::Problem& problem, const std::vector<std::string>& names) {
  ceres::CRSMatrix crs;
  ceres::Problem::EvaluateOptions eval;
  eval.apply_loss_function = false;
  problem.Evaluate(eval, nullptr, nullptr, nullptr, &crs);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int idx = crs.rows[r]; idx < crs.rows[r + 1]; ++idx) J(r, crs.cols[idx]) = crs.values[idx];
  if (!J.allFinite()) throw FitError("the Jacobian at the solution is not finite (the law is singular at the data)");
  // Scale columns so that the test is about identifiability, not about the parameters' units.
  Eigen::VectorXd scale = J.colwise().norm();
  for (int c = 0; c < J.cols(); ++c) {
    if (scale[c] == 0.0)
      throw FitInputError("rank-deficient fit: no point depends on parameter " + names[c] +
                          " (its Jacobian column is zero); the data cannot determine it");
    J.col(c) /= scale[c];
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
  const Eigen::VectorXd s = svd.singularValues();
  const double rcond = s[s.size() - 1] / s[0];
  if (rcond < 1e-8) {
    const Eigen::VectorXd v = svd.matrixV().col(s.size() - 1);
    std::ostringstream combo;
    combo.precision(3);
    for (int c = 0; c < v.size(); ++c)
      if (std::abs(v[c]) > 0.1) combo << (combo.tellp() > 0 ? " + " : "") << v[c] << " " << names[c];
    throw FitInputError("rank-deficient fit: the data cannot determine the combination " + combo.str() +
                        " (scaled Jacobian condition 1/" + number(1.0 / std::max(rcond, 1e-300)) +
                        "); vary the inputs more or fix a parameter");
  }
}

}  // namespace

Selection select_points(const DataTable& table, const Law& law, const SelectionOptions& options) {
  Selection sel;
  sel.data.input_names = law.input_names();
  const std::vector<double>& y = table.column(law.response());
  const std::string stderr_name = law.response() + "_stderr";
  if (options.weighted && !table.has(stderr_name))
    throw FitInputError("the sweep table has no column '" + stderr_name + "' to weight " + law.response() +
                        " with (set Fit/Weights = none for an unweighted fit)");
  const std::vector<double>* s = options.weighted ? &table.column(stderr_name) : nullptr;
  const std::vector<double>* sx = nullptr;
  if (options.abscissa_errors && !sel.data.input_names.empty()) {
    const std::string name = sel.data.input_names[0] + "_stderr";
    if (!table.has(name))
      throw FitInputError("the sweep table has no column '" + name + "' for the abscissa errors (Fit/Abscissa errors)");
    sx = &table.column(name);
  }
  std::vector<const std::vector<double>*> inputs;
  for (const auto& n : sel.data.input_names) inputs.push_back(&table.column(n));
  std::vector<const std::vector<double>*> filter_columns;
  for (const auto& c : options.filter) filter_columns.push_back(&table.column(c.column));
  const std::vector<double>* status = table.has("status") ? &table.column("status") : nullptr;
  const std::vector<double>* converged = table.has("converged") ? &table.column("converged") : nullptr;

  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (status && (*status)[r] != 0.0) { ++sel.failed; continue; }
    if (converged && (*converged)[r] == 0.0 && !options.use_unconverged) { ++sel.unconverged; continue; }
    bool keep = true;
    for (std::size_t c = 0; c < options.filter.size() && keep; ++c) keep = options.filter[c].accepts((*filter_columns[c])[r]);
    if (!keep) { ++sel.filtered; continue; }
    std::vector<double> x;
    bool finite = std::isfinite(y[r]) && (!s || std::isfinite((*s)[r])) && (!sx || std::isfinite((*sx)[r]));
    for (const auto* in : inputs) {
      x.push_back((*in)[r]);
      finite = finite && std::isfinite(x.back());
    }
    if (!finite) { ++sel.non_finite; continue; }
    sel.data.inputs.push_back(std::move(x));
    sel.data.y.push_back(y[r]);
    sel.data.sigma.push_back(s ? (*s)[r] : 1.0);
    if (sx) sel.data.sigma_x.push_back((*sx)[r]);
    sel.data.rows.push_back(r);
  }
  return sel;
}

namespace {
FitResult fit_with_fixed_weights(const Law& law, const FitData& data, const FitOptions& options);
}

FitResult fit(const Law& law, const FitData& data, const FitOptions& options) {
  if (!options.abscissa_errors || data.sigma_x.empty()) return fit_with_fixed_weights(law, data, options);
  if (data.sigma_x.size() != data.size()) throw std::invalid_argument("FitData::sigma_x has the wrong length");
  // Effective variance: refit with the abscissa errors mapped through the slope of the current fit
  // until the weights settle (a few rounds; the slope changes little once the fit is close).
  FitData working = data;
  FitOptions round = options;
  round.bootstrap_samples = 0;
  for (int iteration = 0; iteration < 4; ++iteration) {
    const FitResult r = fit_with_fixed_weights(law, working, round);
    round.initial_values = r.values;
    double change = 0.0;
    for (std::size_t i = 0; i < data.size(); ++i) {
      std::vector<double> x = data.inputs[i];
      const double h = 1e-6 * std::max(std::abs(x[0]), 1e-12);
      x[0] = data.inputs[i][0] + h;
      const double up = law.predict(r.values.data(), x);
      x[0] = data.inputs[i][0] - h;
      const double down = law.predict(r.values.data(), x);
      const double slope = (up - down) / (2 * h);
      const double s = std::sqrt(data.sigma[i] * data.sigma[i] + slope * slope * data.sigma_x[i] * data.sigma_x[i]);
      if (!std::isfinite(s)) throw FitError("the effective standard error of row " + std::to_string(data.rows[i]) +
                                            " is not finite (the law's slope there is not)");
      change = std::max(change, std::abs(s - working.sigma[i]) / working.sigma[i]);
      working.sigma[i] = s;
    }
    if (change < 1e-6) break;
  }
  FitOptions last = options;
  last.initial_values = round.initial_values;
  FitResult r = fit_with_fixed_weights(law, working, last);
  r.effective_sigma = working.sigma;
  return r;
}

namespace {

FitResult fit_with_fixed_weights(const Law& law, const FitData& data, const FitOptions& options) {
  const std::vector<std::string> names = law.parameter_names();
  const std::size_t k = names.size();
  check_data(law, data);
  std::unique_ptr<ceres::LossFunction>(make_loss(options.robust_loss, 1.0));  // rejects an unknown name now

  std::vector<double> p = options.initial_values.empty() ? law.initial_values(data) : options.initial_values;
  if (p.size() != k)
    throw FitInputError(std::to_string(p.size()) + " initial value(s) for the " + std::to_string(k) + " parameters of " +
                        law.name());
  const std::vector<ParameterBound> bounds = law.bounds(data);
  for (std::size_t j = 0; j < k; ++j) {
    if (!std::isfinite(p[j])) throw FitInputError("initial value of " + names[j] + " is not finite");
    // A start outside the bounds is moved just inside (Ceres requires a feasible start).
    const double lo = bounds[j].lower, hi = bounds[j].upper;
    if (p[j] <= lo) p[j] = hi < 1e299 ? lo + 1e-3 * (hi - lo) : lo + std::max(1e-6, 1e-3 * std::abs(lo));
    if (p[j] >= hi) p[j] = lo > -1e299 ? hi - 1e-3 * (hi - lo) : hi - std::max(1e-6, 1e-3 * std::abs(hi));
  }

  std::vector<std::size_t> all(data.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  ceres::Solver::Summary summary;
  auto problem = build_and_solve(law, data, all, bounds, options, p, summary);
  if (!solver_succeeded(summary, p))
    throw FitError("the fit of " + law.name() + " did not converge (" + summary.message + ", " +
                   std::to_string(summary.iterations.size()) + " iterations); try other Fit/Initial values");

  FitResult r;
  r.names = names;
  r.values = p;
  r.points = data.size();
  r.dof = static_cast<int>(data.size() - k);
  r.iterations = static_cast<int>(summary.iterations.size());
  r.solver_report = summary.BriefReport();
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double res = (data.y[i] - law.predict(p.data(), data.inputs[i])) / data.sigma[i];
    r.chi2 += res * res;
  }
  if (!std::isfinite(r.chi2)) throw FitError("chi-square at the solution is not finite");
  r.chi2_reduced = r.chi2 / r.dof;
  // -2 ln L up to a constant: chi2 with known standard errors; n ln(chi2/n) when they are only
  // relative weights (the error scale is then estimated too).
  const double n = static_cast<double>(data.size());
  const double deviance = options.scale_covariance ? n * std::log(std::max(r.chi2, 1e-300) / n) : r.chi2;
  r.aic = deviance + 2.0 * static_cast<double>(k);
  r.bic = deviance + static_cast<double>(k) * std::log(n);

  check_rank(*problem, names);
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.apply_loss_function = true;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{p.data(), p.data()}};
  if (!covariance.Compute(blocks, problem.get()))
    throw FitError("ceres::Covariance failed: the Jacobian at the solution is rank-deficient or ill-conditioned");
  std::vector<double> cov(k * k);
  covariance.GetCovarianceBlock(p.data(), p.data(), cov.data());
  // Unweighted fits (sigma = 1) and scale_covariance take the scatter of the data as its error.
  const double factor = options.scale_covariance ? r.chi2_reduced : 1.0;
  r.covariance.assign(k, std::vector<double>(k));
  r.correlation.assign(k, std::vector<double>(k));
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = 0; b < k; ++b) r.covariance[a][b] = factor * cov[a * k + b];
  for (std::size_t a = 0; a < k; ++a) {
    if (!(r.covariance[a][a] >= 0.0) || !std::isfinite(r.covariance[a][a]))
      throw FitError("the covariance of " + names[a] + " is not a finite non-negative number");
    r.standard_errors.push_back(std::sqrt(r.covariance[a][a]));
  }
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = 0; b < k; ++b) {
      const double d = r.standard_errors[a] * r.standard_errors[b];
      r.correlation[a][b] = d > 0 ? r.covariance[a][b] / d : (a == b ? 1.0 : 0.0);
    }
  for (std::size_t j = 0; j < k; ++j) {
    const double span = 1e-7 * std::max(1.0, std::abs(p[j]));
    r.at_bound.push_back((bounds[j].lower > -1e299 && p[j] - bounds[j].lower < span) ||
                         (bounds[j].upper < 1e299 && bounds[j].upper - p[j] < span));
  }

  // Bootstrap over points: refit resampled data from the best fit; the spread of the refits is a
  // check on the covariance that does not assume the law is linear in its parameters.
  if (options.bootstrap_samples > 0) {
    std::mt19937_64 rng(options.seed);
    std::uniform_int_distribution<std::size_t> pick(0, data.size() - 1);
    std::vector<std::vector<double>> samples;
    for (int b = 0; b < options.bootstrap_samples; ++b) {
      std::vector<std::size_t> points(data.size());
      for (auto& i : points) i = pick(rng);
      if (std::set<std::size_t>(points.begin(), points.end()).size() <= k) continue;
      std::vector<double> q = r.values;
      ceres::Solver::Summary s;
      build_and_solve(law, data, points, bounds, options, q, s);
      if (solver_succeeded(s, q)) samples.push_back(q);
    }
    r.bootstrap_samples = options.bootstrap_samples;
    r.bootstrap_successes = static_cast<int>(samples.size());
    // Spread as half the 15.87-84.13 percentile range (one sigma for a Gaussian): a resample that
    // misses the points which pin a parameter gives a far-off refit, and a plain standard
    // deviation would be dominated by those few.
    if (samples.size() >= 10) {
      for (std::size_t j = 0; j < k; ++j) {
        std::vector<double> v;
        for (const auto& q : samples) v.push_back(q[j]);
        std::sort(v.begin(), v.end());
        auto quantile = [&](double f) {
          const double pos = f * static_cast<double>(v.size() - 1);
          const std::size_t lo = static_cast<std::size_t>(pos);
          const std::size_t hi = std::min(lo + 1, v.size() - 1);
          return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
        };
        r.bootstrap_standard_errors.push_back(0.5 * (quantile(0.841345) - quantile(0.158655)));
      }
    }
  }
  return r;
}

}  // namespace

Prediction predict(const Law& law, const FitResult& fit, const std::vector<double>& x) {
  Prediction out;
  std::vector<double> p = fit.values;
  out.value = law.predict(p.data(), x);
  const std::size_t k = p.size();
  std::vector<double> g(k);
  for (std::size_t j = 0; j < k; ++j) {
    const double h = 1e-6 * std::max(std::abs(p[j]), 1e-3);
    const double keep = p[j];
    p[j] = keep + h;
    const double up = law.predict(p.data(), x);
    p[j] = keep - h;
    const double down = law.predict(p.data(), x);
    p[j] = keep;
    g[j] = (up - down) / (2 * h);
  }
  double var = 0;
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = 0; b < k; ++b) var += g[a] * fit.covariance[a][b] * g[b];
  out.standard_error = std::sqrt(std::max(var, 0.0));
  return out;
}

}  // namespace bagnold::fitting
