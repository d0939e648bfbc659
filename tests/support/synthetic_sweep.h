#pragma once
// Synthetic sweep tables for the fitting tests: the columns bagnold sweep writes, with a response
// computed from a law at known parameters plus Gaussian noise of a known standard error.
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "bagnold/fitting/data_table.h"
#include "bagnold/fitting/fit.h"

namespace bagnold::test {

struct SyntheticPoint {
  std::map<std::string, double> inputs;  // columns that differ from the defaults
};

/// A table with the sweep's fixed columns (status 0, converged 1, diameter 1 mm, density 2500,
/// friction 0.5, restitution 0.9, spheres), the given inputs and response = law(truth) + noise,
/// noise ~ N(0, sigma(true value)), response_stderr = sigma(true value).
inline fitting::DataTable synthetic_table(const fitting::Law& law, const std::vector<double>& truth,
                                          const std::vector<SyntheticPoint>& points,
                                          const std::function<double(double)>& sigma, std::mt19937_64& rng) {
  std::map<std::string, double> defaults = {{"status", 0},      {"converged", 1},      {"diameter", 1e-3},
                                            {"density", 2500},  {"friction", 0.5},     {"restitution", 0.9},
                                            {"aspect_ratio", 1}, {"a_eff", 1},         {"shear_rate", 100}};
  std::map<std::string, std::vector<double>> columns;
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (const auto& p : points) {
    std::map<std::string, double> row = defaults;
    for (const auto& [k, v] : p.inputs) row[k] = v;
    std::vector<double> x;
    for (const auto& name : law.input_names()) x.push_back(row.at(name));
    const double f = law.predict(truth.data(), x);
    const double s = sigma(f);
    row[law.response()] = f + s * gauss(rng);
    row[law.response() + "_stderr"] = s;
    for (const auto& [k, v] : row) columns[k].push_back(v);
  }
  fitting::DataTable table;
  for (auto& [name, values] : columns) table.add(name, std::move(values));
  return table;
}

inline std::vector<SyntheticPoint> along(const std::string& column, const std::vector<double>& values,
                                         const std::map<std::string, double>& fixed = {}) {
  std::vector<SyntheticPoint> out;
  for (double v : values) {
    SyntheticPoint p{fixed};
    p.inputs[column] = v;
    out.push_back(p);
  }
  return out;
}

inline std::vector<double> logspace(double lo, double hi, int n) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(lo * std::pow(hi / lo, k / double(n - 1)));
  return v;
}

inline std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(lo + (hi - lo) * k / double(n - 1));
  return v;
}

}  // namespace bagnold::test
