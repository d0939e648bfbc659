/**
 * @file
 * @brief closure.json: the fitted closure a sweep produced, as the continuum solver reads it.
 *
 * Format (one JSON object):
 * {
 *   "law": "mu-of-I",                       // which closure form (granular_rheology.h, ...)
 *   "parameters": {"mu_s": {"value": 0.38, "stderr": 0.01, "bootstrap_stderr": 0.011}, ...},
 *   "parameter_order": ["mu_s", "mu_2", "I_0"],   // row/column order of the covariance
 *   "covariance": [[...], ...],
 *   "validity": {"inertial_number": [1e-3, 0.5], ...},   // range of the data behind the fit
 *   "constants": {"diameter": 0.001, "density": 2500},    // fixed inputs (not fitted), SI units
 *   "correlation": [[...], ...],                        // written from the covariance; not read
 *   "options": {"response": "friction_coefficient", ...},  // law settings (form, expression, filter)
 *   "chi2_reduced": 1.1, "aic": ..., "bic": ..., "points": 12,
 *   "provenance": {"code_version": ..., "git_hash": ..., "sweep_file": ..., "sweep_sha256": ...}
 * }
 * Reading checks every field and reports the file, the field and what was wrong.
 */
#pragma once

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace bagnold::fitting {

class ClosureFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FittedParameter {
  double value = 0.0;
  double standard_error = 0.0;  // one standard error from the fit's covariance
  double bootstrap_standard_error = 0.0;  // from the bootstrap over points; 0 when not computed
};

/// Closed interval of a state variable that the fitted data covered.
struct ValidityRange {
  double min = 0.0;
  double max = 0.0;
  bool contains(double x) const { return x >= min && x <= max; }
};

struct Closure {
  std::string law;
  std::vector<std::string> parameter_order;
  std::map<std::string, FittedParameter> parameters;
  std::vector<std::vector<double>> covariance;  // parameter_order x parameter_order
  std::map<std::string, ValidityRange> validity;
  std::map<std::string, double> constants;
  double chi2_reduced = 0.0;
  double aic = 0.0;
  double bic = 0.0;
  int points = 0;
  std::map<std::string, std::string> provenance;
  /// How the law was set up: response column, form, kinetic theory, expression, filter.
  std::map<std::string, std::string> options;

  /// Value of a parameter; throws ClosureFileError naming the law and the missing name.
  double value(const std::string& name) const;
  /// Value of a fixed constant; throws ClosureFileError naming the missing constant.
  double constant(const std::string& name) const;
};

/// Reads and checks a closure file (throws ClosureFileError with the path and the field).
Closure read_closure(const std::filesystem::path& path);

/// Writes the closure atomically (temporary file, then rename): never a half-written file.
void write_closure(const Closure& closure, const std::filesystem::path& path);

}  // namespace bagnold::fitting
