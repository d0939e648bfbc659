// The mu(I) rheology behind the Rheology interface: friction curve, regularisation, derivatives and the
// validity and well-posedness flags. See rheology.h for the formulas.
#include "bagnold/continuum/rheology.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace bagnold::continuum {

void RheologyOutputs::resize(std::size_t n) {
  viscosity.resize(n);
  viscosity_derivative_strain_rate.resize(n);
  viscosity_derivative_pressure.resize(n);
  inertial_number.resize(n);
  friction.resize(n);
  outside_validity.resize(n);
  ill_posed.resize(n);
}

double well_posedness_discriminant(double friction, double nu) {
  return 4.0 * nu * nu - 4.0 * nu + friction * friction * (1.0 - 0.5 * nu) * (1.0 - 0.5 * nu);
}

namespace {

// Slope of the standard curve, d/dI of mu_s + (mu_2 - mu_s) I / (I + I_0).
double standard_slope(double I, const fitting::MuOfIParameters<double>& c) {
  return (c.mu_2 - c.mu_s) * c.I_0 / ((I + c.I_0) * (I + c.I_0));
}

// Lower root of the discriminant C(I) of the standard curve, by bisection between a tiny I (Coulomb-like,
// ill-posed) and the I of the mean friction angle, I_0 (tan zeta - mu_s) / (mu_2 - tan zeta) with
// zeta = (atan mu_s + atan mu_2) / 2, which lies inside the window whenever there is one.
double standard_curve_lower_well_posed_I(const fitting::MuOfIParameters<double>& c) {
  const auto discriminant = [&](double I) {
    const double mu = fitting::mu_of_I(I, c);
    return well_posedness_discriminant(mu, I * standard_slope(I, c) / mu);
  };
  const double tan_zeta = std::tan(0.5 * (std::atan(c.mu_s) + std::atan(c.mu_2)));
  double low = 1e-9, high = c.I_0 * (tan_zeta - c.mu_s) / (c.mu_2 - tan_zeta);
  if (!(discriminant(low) > 0.0 && discriminant(high) < 0.0))
    throw std::invalid_argument("the mu(I) curve has no well-posed window to attach the Barker-Gray branch to");
  for (int k = 0; k < 200 && high - low > 1e-15 * high; ++k) {
    const double mid = std::sqrt(low * high);  // bisection in log I: the root may lie decades below I_0
    (discriminant(mid) > 0.0 ? low : high) = mid;
  }
  return high;
}

}  // namespace

MuOfIRheology::MuOfIRheology(const fitting::MuOfIParameters<double>& friction, const GrainProperties& grains,
                             const Regularization& regularization,
                             const std::optional<PartialRegularization>& partial,
                             const std::optional<fitting::ValidityRange>& inertial_number_validity, std::string source)
    : friction_(friction),
      grains_(grains),
      regularization_(regularization),
      partial_(partial),
      validity_(inertial_number_validity),
      source_(std::move(source)) {
  if (!(friction.mu_s > 0.0 && friction.mu_2 > friction.mu_s && friction.I_0 > 0.0))
    throw std::invalid_argument("mu(I) needs 0 < mu_s < mu_2 and I_0 > 0");
  if (!(grains.diameter > 0.0 && grains.density > 0.0))
    throw std::invalid_argument("mu(I) needs a positive grain diameter and density");
  if (!(regularization.strain_rate > 0.0 && regularization.pressure > 0.0))
    throw std::invalid_argument("the regularisation strain rate and pressure floor must be positive");
  if (partial_) {
    lower_well_posed_I_ = standard_curve_lower_well_posed_I(friction_);
    const double I = lower_well_posed_I_;
    const double mu_high =
        (friction_.mu_s * friction_.I_0 + friction_.mu_2 * I + partial_->mu_infinity * I * I) / (friction_.I_0 + I);
    barker_gray_A_ = I * std::exp(partial_->alpha / (mu_high * mu_high));
  }
}

std::pair<double, double> MuOfIRheology::friction_and_slope(double I) const {
  if (!partial_) return {fitting::mu_of_I(I, friction_), standard_slope(I, friction_)};
  if (I < lower_well_posed_I_) {
    const double log_ratio = std::log(barker_gray_A_ / I);
    const double mu = std::sqrt(partial_->alpha / log_ratio);
    return {mu, 0.5 * mu / (I * log_ratio)};
  }
  const double numerator = friction_.mu_s * friction_.I_0 + friction_.mu_2 * I + partial_->mu_infinity * I * I;
  const double denominator = friction_.I_0 + I;
  const double numerator_slope = friction_.mu_2 + 2.0 * partial_->mu_infinity * I;
  return {numerator / denominator, (numerator_slope * denominator - numerator) / (denominator * denominator)};
}

double MuOfIRheology::inertial_number_at_friction(double friction) const {
  double low = 1e-12, high = 1e3;
  if (!(friction_and_slope(low).first < friction && friction < friction_and_slope(high).first)) {
    std::ostringstream s;
    s << "no inertial number has friction " << friction << " (the curve spans " << friction_and_slope(low).first
      << " to " << friction_and_slope(high).first << " for 1e-12 <= I <= 1e3)";
    throw std::domain_error(s.str());
  }
  while (high - low > 1e-14 * high) {
    const double mid = std::sqrt(low * high);
    (friction_and_slope(mid).first < friction ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

void MuOfIRheology::evaluate(const RheologyInputs& in, RheologyOutputs& out) const {
  const std::size_t n = in.strain_rate.size();
  out.resize(n);
  const double gr2 = regularization_.strain_rate * regularization_.strain_rate;
  const double pmin2 = regularization_.pressure * regularization_.pressure;
  for (std::size_t k = 0; k < n; ++k) {
    const double gamma = in.strain_rate[k];
    const double gamma_eps = std::sqrt(gamma * gamma + gr2);
    const double root = std::sqrt(in.pressure[k] * in.pressure[k] + pmin2);
    const double p_plus = 0.5 * (in.pressure[k] + root);
    const double dp_plus_dp = 0.5 * (1.0 + in.pressure[k] / root);

    const double I = fitting::inertial_number(gamma_eps, p_plus, grains_.diameter, grains_.density);
    const auto [mu, slope] = friction_and_slope(I);
    const double nu = I * slope / mu;
    const double eta = mu * p_plus / gamma_eps;

    out.viscosity[k] = eta;
    out.viscosity_derivative_strain_rate[k] = -eta * (1.0 - nu) * gamma / (gamma_eps * gamma_eps);
    out.viscosity_derivative_pressure[k] = eta * (1.0 - 0.5 * nu) / p_plus * dp_plus_dp;
    out.inertial_number[k] = I;
    out.friction[k] = mu;
    out.outside_validity[k] = validity_ && !validity_->contains(I);
    out.ill_posed[k] = well_posedness_discriminant(mu, nu) > 0.0;
  }
}

std::string MuOfIRheology::description() const {
  std::ostringstream s;
  s.precision(6);
  s << "mu(I) (" << source_ << "): mu_s = " << friction_.mu_s << ", mu_2 = " << friction_.mu_2
    << ", I_0 = " << friction_.I_0;
  if (partial_)
    s << "; Barker-Gray 2017 partial regularisation alpha = " << partial_->alpha
      << ", mu_inf = " << partial_->mu_infinity << " below I_N1 = " << lower_well_posed_I_;
  s << "; d = " << grains_.diameter << " m, rho_s = " << grains_.density << " kg/m^3; gamma_r = "
    << regularization_.strain_rate << " 1/s, p_min = " << regularization_.pressure << " Pa";
  if (validity_) s << "; valid for " << validity_->min << " <= I <= " << validity_->max;
  return s.str();
}

MuOfIRheology rheology_from_closure(const fitting::Closure& closure, const GrainProperties& grains,
                                    const Regularization& regularization,
                                    const std::optional<PartialRegularization>& partial) {
  if (closure.law != "mu-of-I")
    throw fitting::ClosureFileError("closure law \"" + closure.law + "\" is not a mu(I) law (expected \"mu-of-I\")");
  const fitting::MuOfIParameters<double> friction{closure.value("mu_s"), closure.value("mu_2"), closure.value("I_0")};
  std::optional<fitting::ValidityRange> validity;
  // The law's input: inertial_number, or inertial_number_yy for a fit of tau/sigma_yy (the
  // continuum's isotropic pressure then stands for the shear plane's normal stress).
  const auto response = closure.options.find("response");
  const bool on_sigma_yy = response != closure.options.end() && response->second == "friction_coefficient_yy";
  if (const auto range = closure.validity.find(on_sigma_yy ? "inertial_number_yy" : "inertial_number");
      range != closure.validity.end())
    validity = range->second;
  return MuOfIRheology(friction, grains, regularization, partial, validity, "fitted closure");
}

}  // namespace bagnold::continuum
