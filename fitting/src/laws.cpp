// The built-in closure laws as the fitter sees them (autodiff residuals around the templated forms
// of closure_forms.h and granular_rheology.h) and the user's expression law (muParser, numeric
// derivatives).
#include <ceres/ceres.h>
#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "bagnold/fitting/closure_forms.h"
#include "bagnold/fitting/fit.h"
#include "bagnold/fitting/granular_rheology.h"

namespace bagnold::fitting {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

double max_input(const FitData& d, std::size_t k) {
  double m = -inf;
  for (const auto& x : d.inputs) m = std::max(m, x[k]);
  return m;
}

double min_input(const FitData& d, std::size_t k) {
  double m = inf;
  for (const auto& x : d.inputs) m = std::min(m, x[k]);
  return m;
}

// (y - f(x; p)) / sigma for a form with a fixed number of parameters, differentiated by Jets.
template <class Form>
struct AutoDiffResidual {
  Form form;
  std::vector<double> x;
  double y;
  double inverse_sigma;
  template <class T>
  bool operator()(const T* p, T* r) const {
    r[0] = (T(y) - form(p, x.data())) * inverse_sigma;
    return true;
  }
};

// A law whose Form supplies the metadata and a templated operator()(const T* p, const double* x).
template <class Form>
class AutoDiffLaw : public Law {
 public:
  explicit AutoDiffLaw(Form form) : form_(std::move(form)) {}
  std::string name() const override { return form_.law; }
  std::vector<std::string> parameter_names() const override { return form_.parameters; }
  std::vector<std::string> input_names() const override { return form_.inputs; }
  std::string response() const override { return form_.response; }
  std::vector<double> initial_values(const FitData& d) const override { return form_.initial_values(d); }
  std::vector<ParameterBound> bounds(const FitData& d) const override { return form_.bounds(d); }
  void check(const FitData& d) const override { form_.check(d); }
  ceres::CostFunction* residual(const std::vector<double>& x, double y, double sigma) const override {
    return new ceres::AutoDiffCostFunction<AutoDiffResidual<Form>, 1, Form::kParameters>(
        new AutoDiffResidual<Form>{form_, x, y, 1.0 / sigma});
  }
  double predict(const double* p, const std::vector<double>& x) const override { return form_(p, x.data()); }
  std::map<std::string, std::string> options() const override { return form_.options; }
  std::string formula() const override { return form_.formula; }

 private:
  Form form_;
};

struct FormBase {
  std::string law, response, formula;
  std::vector<std::string> parameters, inputs;
  std::map<std::string, std::string> options;
  std::vector<ParameterBound> bounds(const FitData&) const { return std::vector<ParameterBound>(parameters.size()); }
  void check(const FitData&) const {}
};

// Kinetic-theory baselines need dissipation: e < 1 in every point (input index k).
void check_restitution(const FitData& d, std::size_t k) {
  for (std::size_t i = 0; i < d.size(); ++i)
    if (!(d.inputs[i][k] > 0.0 && d.inputs[i][k] < 1.0))
      throw FitInputError("row " + std::to_string(d.rows[i]) + " has restitution " + std::to_string(d.inputs[i][k]) +
                          ": the kinetic-theory baseline needs 0 < e < 1 (no steady shear state at e = 1)");
}

struct StressSettings {
  StressComponent component;
  KineticTheory theory;
  RadialDistributionChoice g0;
};

struct DiluteAeffForm : FormBase {
  static constexpr int kParameters = 2;
  StressSettings s;
  template <class T>
  T operator()(const T* p, const double* x) const {
    return T(dilute_aeff_stress(x[1], x[0], x[2], s.component, s.theory, DiluteAeffParameters<T>{p[0], p[1]}, s.g0));
  }
  std::vector<double> initial_values(const FitData&) const { return {1.0, 2.0}; }
  std::vector<ParameterBound> bounds(const FitData&) const { return {{0.0, inf}, {-inf, inf}}; }
  void check(const FitData& d) const {
    check_restitution(d, 2);
    for (std::size_t i = 0; i < d.size(); ++i)
      if (!(d.inputs[i][0] > 0.0))
        throw FitInputError("row " + std::to_string(d.rows[i]) + " has a_eff " + std::to_string(d.inputs[i][0]) +
                            ": A_eff must be positive");
  }
};

struct KineticTheoryForm : FormBase {
  static constexpr int kParameters = 2;
  StressSettings s;
  template <class T>
  T operator()(const T* p, const double* x) const {
    return T(corrected_kinetic_theory_stress(x[0], x[1], s.component, s.theory,
                                             KineticTheoryCorrectionParameters<T>{p[0], p[1]}, s.g0));
  }
  std::vector<double> initial_values(const FitData&) const { return {1.0, 0.0}; }
  std::vector<ParameterBound> bounds(const FitData&) const { return {{0.0, inf}, {-inf, inf}}; }
  void check(const FitData& d) const { check_restitution(d, 1); }
};

// nu_c and phi_c stay above every fitted solid fraction, so (nu_c - nu) > 0 in every residual.
double jamming_floor(const FitData& d) { return max_input(d, 0) + 1e-4; }

struct JammingForm : FormBase {
  static constexpr int kParameters = 3;
  template <class T>
  T operator()(const T* p, const double* x) const {
    return T(jamming_stress(x[0], JammingParameters<T>{p[0], p[1], p[2]}));
  }
  std::vector<double> initial_values(const FitData& d) const {
    const double nu_c = std::max(0.64, max_input(d, 0) + 0.02);
    const double alpha = 2.0;
    return {d.y[0] * std::pow(nu_c - d.inputs[0][0], alpha), nu_c, alpha};
  }
  std::vector<ParameterBound> bounds(const FitData& d) const {
    return {{1e-300, inf}, {jamming_floor(d), 1.0}, {0.0, 20.0}};
  }
};

struct ChialvoSunSundaresanForm : FormBase {
  static constexpr int kParameters = 3;
  template <class T>
  T operator()(const T* p, const double* x) const {
    return T(chialvo_sun_sundaresan_pressure(x[0], ChialvoSunSundaresanParameters<T>{p[0], p[1], p[2]}));
  }
  std::vector<double> initial_values(const FitData& d) const {
    const double phi_c = std::max(0.64, max_input(d, 0) + 0.02);
    std::size_t low = 0;
    for (std::size_t i = 1; i < d.size(); ++i)
      if (d.inputs[i][0] < d.inputs[low][0]) low = i;
    const double b = std::sqrt(std::max(d.y[low], 1e-12)) * (phi_c - d.inputs[low][0]);
    return {b, phi_c, 10.0 * *std::max_element(d.y.begin(), d.y.end())};
  }
  std::vector<ParameterBound> bounds(const FitData& d) const {
    return {{1e-12, inf}, {jamming_floor(d), 1.0}, {1e-12, inf}};
  }
};

struct MuOfIForm : FormBase {
  static constexpr int kParameters = 3;
  template <class T>
  T operator()(const T* p, const double* x) const {
    return mu_of_I(T(x[0]), MuOfIParameters<T>{p[0], p[1], p[2]});
  }
  std::vector<double> initial_values(const FitData& d) const {
    std::size_t low = 0, high = 0;
    for (std::size_t i = 1; i < d.size(); ++i) {
      if (d.inputs[i][0] < d.inputs[low][0]) low = i;
      if (d.inputs[i][0] > d.inputs[high][0]) high = i;
    }
    const double range = std::abs(d.y[high] - d.y[low]);
    return {d.y[low], d.y[high] + 0.5 * range + 0.01,
            std::sqrt(std::max(min_input(d, 0), 1e-8) * std::max(max_input(d, 0), 1e-8))};
  }
  // mu_s >= 0 and I_0 > 0: a negative I_0 puts a pole inside I > 0.
  std::vector<ParameterBound> bounds(const FitData&) const { return {{0.0, inf}, {-inf, inf}, {1e-12, inf}}; }
};

struct PhiOfIForm : FormBase {
  static constexpr int kParameters = 2;
  template <class T>
  T operator()(const T* p, const double* x) const {
    return phi_of_I(T(x[0]), PhiOfIParameters<T>{p[0], p[1]});
  }
  std::vector<double> initial_values(const FitData& d) const {
    // Unweighted straight line through the data: exact start for a linear law.
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = static_cast<double>(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
      const double x = d.inputs[i][0];
      sx += x; sy += d.y[i]; sxx += x * x; sxy += x * d.y[i];
    }
    const double det = n * sxx - sx * sx;
    const double slope = det != 0.0 ? (n * sxy - sx * sy) / det : 0.0;
    return {(sy - slope * sx) / n, -slope};
  }
};

// ---- the user's expression (muParser) ----

class ExpressionEvaluator {
 public:
  ExpressionEvaluator(const std::string& expression, const std::vector<std::string>& parameters,
                      const std::vector<std::string>& columns)
      : parameters_(parameters.size()) {
    parser_.DefineNameChars("0123456789_.abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ");
    for (std::size_t k = 0; k < parameters.size(); ++k) {
      if (std::find(columns.begin(), columns.end(), parameters[k]) != columns.end())
        throw FitInputError("expression parameter '" + parameters[k] + "' is also a column of the sweep table; rename it");
      define(parameters[k], &parameters_[k]);
    }
    all_columns_.resize(columns.size());
    for (std::size_t k = 0; k < columns.size(); ++k) define(columns[k], &all_columns_[k]);
    try {
      parser_.SetExpr(expression);
      const auto& used = parser_.GetUsedVar();  // scans with undefined names allowed: check them
      for (const auto& [name, slot] : used)
        if (std::find(columns.begin(), columns.end(), name) == columns.end() &&
            std::find(parameters.begin(), parameters.end(), name) == parameters.end())
          throw FitInputError("cannot parse expression \"" + expression + "\": '" + name +
                              "' is neither a column of the sweep table nor a parameter (Fit/Parameters)");
      for (std::size_t k = 0; k < columns.size(); ++k)
        if (used.count(columns[k])) used_columns_.push_back(columns[k]);
      for (const auto& p : parameters)
        if (!used.count(p)) throw FitInputError("expression \"" + expression + "\" does not use parameter '" + p + "'");
    } catch (const mu::Parser::exception_type& e) {
      throw FitInputError("cannot parse expression \"" + expression + "\": " + e.GetMsg() +
                          (e.GetToken().empty() ? "" : " (at '" + e.GetToken() + "')"));
    }
    // Inputs in order of first appearance, so the first column named is the plot's abscissa.
    std::sort(used_columns_.begin(), used_columns_.end(), [&](const std::string& a, const std::string& b) {
      return expression.find(a) < expression.find(b);
    });
    for (const auto& c : used_columns_)
      input_slots_.push_back(&all_columns_[static_cast<std::size_t>(
          std::find(columns.begin(), columns.end(), c) - columns.begin())]);
  }
  const std::vector<std::string>& used_columns() const { return used_columns_; }
  // Not reentrant: one evaluator per thread (fits are single-threaded).
  double evaluate(const double* p, const std::vector<double>& x) {
    std::copy(p, p + parameters_.size(), parameters_.begin());
    for (std::size_t k = 0; k < input_slots_.size(); ++k) *input_slots_[k] = x[k];
    try {
      return parser_.Eval();
    } catch (const mu::Parser::exception_type&) {
      return std::numeric_limits<double>::quiet_NaN();
    }
  }

 private:
  void define(const std::string& name, double* slot) {
    try {
      parser_.DefineVar(name, slot);
    } catch (const mu::Parser::exception_type& e) {
      throw FitInputError("'" + name + "' cannot be a variable of an expression: " + e.GetMsg());
    }
  }
  mu::Parser parser_;
  std::vector<double> parameters_;
  std::vector<double> all_columns_;
  std::vector<double*> input_slots_;
  std::vector<std::string> used_columns_;
};

struct ExpressionResidual {
  std::shared_ptr<ExpressionEvaluator> evaluator;
  std::vector<double> x;
  double y, inverse_sigma;
  bool operator()(double const* const* p, double* r) const {
    const double f = evaluator->evaluate(p[0], x);
    if (!std::isfinite(f)) return false;  // Ceres rejects the step
    r[0] = (y - f) * inverse_sigma;
    return true;
  }
};

class ExpressionLaw : public Law {
 public:
  explicit ExpressionLaw(const LawSpec& spec)
      : spec_(spec), evaluator_(std::make_shared<ExpressionEvaluator>(spec.expression, spec.parameters, spec.columns)) {}
  std::string name() const override { return "expression"; }
  std::vector<std::string> parameter_names() const override { return spec_.parameters; }
  std::vector<std::string> input_names() const override { return evaluator_->used_columns(); }
  std::string response() const override { return spec_.response; }
  std::vector<double> initial_values(const FitData&) const override {
    return std::vector<double>(spec_.parameters.size(), 1.0);
  }
  std::size_t min_distinct_abscissae() const override { return 0; }  // the Jacobian rank test decides
  ceres::CostFunction* residual(const std::vector<double>& x, double y, double sigma) const override {
    auto* cost = new ceres::DynamicNumericDiffCostFunction<ExpressionResidual, ceres::CENTRAL>(
        new ExpressionResidual{evaluator_, x, y, 1.0 / sigma});
    cost->AddParameterBlock(static_cast<int>(spec_.parameters.size()));
    cost->SetNumResiduals(1);
    return cost;
  }
  double predict(const double* p, const std::vector<double>& x) const override { return evaluator_->evaluate(p, x); }
  std::map<std::string, std::string> options() const override {
    return {{"response", spec_.response}, {"expression", spec_.expression}};
  }
  std::string formula() const override { return spec_.response + " = " + spec_.expression; }

 private:
  LawSpec spec_;
  std::shared_ptr<ExpressionEvaluator> evaluator_;
};

StressSettings stress_settings(const LawSpec& spec, const std::string& response) {
  StressSettings s{};
  if (response == "normalized_pressure") s.component = StressComponent::pressure;
  else if (response == "normalized_shear_stress") s.component = StressComponent::shear_stress;
  else
    throw FitInputError("law " + spec.law + " fits normalized_pressure or normalized_shear_stress, not '" + response + "'");
  if (spec.kinetic_theory == "lun") s.theory = KineticTheory::lun_1984;
  else if (spec.kinetic_theory == "garzo-dufty") s.theory = KineticTheory::garzo_dufty_1999;
  else throw FitInputError("unknown kinetic theory '" + spec.kinetic_theory + "' (lun | garzo-dufty)");
  using kinetic_theory::RadialDistribution;
  if (spec.radial_distribution == "carnahan-starling") s.g0.model = RadialDistribution::carnahan_starling;
  else if (spec.radial_distribution == "lun-savage") s.g0.model = RadialDistribution::lun_savage;
  else if (spec.radial_distribution == "chialvo-sundaresan") s.g0.model = RadialDistribution::chialvo_sundaresan;
  else
    throw FitInputError("unknown radial distribution '" + spec.radial_distribution +
                        "' (carnahan-starling | lun-savage | chialvo-sundaresan)");
  if (!(spec.packing_limit > 0.0 && spec.packing_limit < 1.0))
    throw FitInputError("packing limit " + std::to_string(spec.packing_limit) + " is not in (0, 1)");
  s.g0.packing_limit = spec.packing_limit;
  return s;
}

template <class Form>
void describe(Form& f, std::string law, std::string response, std::vector<std::string> parameters,
              std::vector<std::string> inputs, std::string formula) {
  f.law = std::move(law);
  f.response = std::move(response);
  f.parameters = std::move(parameters);
  f.inputs = std::move(inputs);
  f.formula = std::move(formula);
  f.options["response"] = f.response;
}

void set_kinetic_options(FormBase& f, const LawSpec& spec) {
  f.options["kinetic_theory"] = spec.kinetic_theory;
  f.options["radial_distribution"] = spec.radial_distribution;
  if (spec.radial_distribution != "carnahan-starling") {
    std::ostringstream limit;
    limit.precision(17);
    limit << spec.packing_limit;
    f.options["packing_limit"] = limit.str();
  }
}

std::string fixed_response(const LawSpec& spec, const std::string& column) {
  if (!spec.response.empty() && spec.response != column)
    throw FitInputError("law " + spec.law + " fits " + column + ", not '" + spec.response + "'");
  return column;
}

}  // namespace

void Law::check(const FitData&) const {}
std::vector<ParameterBound> Law::bounds(const FitData&) const {
  return std::vector<ParameterBound>(parameter_names().size());
}
std::map<std::string, std::string> Law::options() const { return {{"response", response()}}; }

std::unique_ptr<Law> make_law(const LawSpec& spec) {
  const std::string theory_name = spec.kinetic_theory == "lun" ? "Lun et al. (1984)" : "Garzo & Dufty (1999)";
  if (spec.law == "aeff-dilute") {
    DiluteAeffForm f;
    const std::string response = spec.response.empty() ? "normalized_shear_stress" : spec.response;
    f.s = stress_settings(spec, response);
    describe(f, spec.law, response, {"c", "n"}, {"a_eff", "solid_fraction", "restitution"},
             response + " = sigma*_sphere(nu, e) c A_eff^(-n), sphere baseline " + theory_name +
                 " with " + spec.radial_distribution + " g0");
    set_kinetic_options(f, spec);
    return std::make_unique<AutoDiffLaw<DiluteAeffForm>>(f);
  }
  if (spec.law == "stress-solid-fraction") {
    const std::string response = spec.response.empty()
                                     ? (spec.form == "chialvo-sun-sundaresan" ? "normalized_pressure" : "normalized_shear_stress")
                                     : spec.response;
    if (spec.form == "kinetic-theory") {
      KineticTheoryForm f;
      f.s = stress_settings(spec, response);
      describe(f, spec.law, response, {"c", "b"}, {"solid_fraction", "restitution"},
               response + " = sigma*_KT(nu, e) c (1 + b nu), " + theory_name + " with " + spec.radial_distribution + " g0");
      f.options["form"] = spec.form;
      set_kinetic_options(f, spec);
      return std::make_unique<AutoDiffLaw<KineticTheoryForm>>(f);
    }
    stress_settings(spec, response);  // checks the response
    if (spec.form == "jamming") {
      JammingForm f;
      describe(f, spec.law, response, {"k", "nu_c", "alpha"}, {"solid_fraction"},
               response + " = k (nu_c - nu)^(-alpha)");
      f.options["form"] = spec.form;
      return std::make_unique<AutoDiffLaw<JammingForm>>(f);
    }
    if (spec.form == "chialvo-sun-sundaresan") {
      if (response != "normalized_pressure")
        throw FitInputError("the chialvo-sun-sundaresan form is a pressure closure: response normalized_pressure");
      ChialvoSunSundaresanForm f;
      describe(f, spec.law, response, {"b", "phi_c", "a_int"}, {"solid_fraction"},
               response + " = 1 / ((phi_c - nu)^2 / b^2 + 1 / a_int)");
      f.options["form"] = spec.form;
      return std::make_unique<AutoDiffLaw<ChialvoSunSundaresanForm>>(f);
    }
    throw FitInputError("unknown stress-solid-fraction form '" + spec.form +
                        "' (kinetic-theory | jamming | chialvo-sun-sundaresan)");
  }
  if (spec.law == "mu-of-I") {
    // On the mean pressure tr(sigma)/3, or on the shear plane's normal stress sigma_yy (the _yy
    // columns: what an inclined layer's weight balances), as Fit/Response says.
    const std::string response = spec.response.empty() ? "friction_coefficient" : spec.response;
    if (response != "friction_coefficient" && response != "friction_coefficient_yy")
      throw FitInputError("law mu-of-I fits friction_coefficient (against inertial_number) or friction_coefficient_yy "
                          "(against inertial_number_yy), not '" + response + "'");
    const std::string input = response == "friction_coefficient" ? "inertial_number" : "inertial_number_yy";
    MuOfIForm f;
    describe(f, spec.law, response, {"mu_s", "mu_2", "I_0"}, {input},
             response + " = mu_s + (mu_2 - mu_s) / (1 + I_0 / " + input + ")");
    return std::make_unique<AutoDiffLaw<MuOfIForm>>(f);
  }
  if (spec.law == "phi-of-I") {
    PhiOfIForm f;
    describe(f, spec.law, fixed_response(spec, "solid_fraction"), {"phi_c", "a"}, {"inertial_number"},
             "solid_fraction = phi_c - a I");
    return std::make_unique<AutoDiffLaw<PhiOfIForm>>(f);
  }
  if (spec.law == "expression") {
    if (spec.expression.empty()) throw FitInputError("law expression needs an expression (Fit/Expression)");
    if (spec.parameters.empty()) throw FitInputError("law expression needs its parameter names (Fit/Parameters)");
    if (spec.response.empty()) throw FitInputError("law expression needs the fitted column (Fit/Response)");
    return std::make_unique<ExpressionLaw>(spec);
  }
  throw FitInputError("unknown law '" + spec.law + "' (aeff-dilute | stress-solid-fraction | mu-of-I | phi-of-I | expression)");
}

}  // namespace bagnold::fitting
