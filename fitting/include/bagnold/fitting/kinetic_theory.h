/**
 * @file
 * @brief Kinetic theory of smooth inelastic spheres in steady simple shear: radial distribution
 *        functions at contact, the constitutive coefficients of Lun et al. (1984) and Garzó & Dufty
 *        (1999), and the closed-form simple-shear state.
 *
 * Formulas: design note physics-references.md, section 5. Every function is templated on
 * its scalar so that Ceres Jets (autodiff in the fits) and deal.II number types (continuum solver)
 * evaluate the same code. Functions of the solid fraction call sqrt and pow unqualified after
 * `using std::sqrt; using std::pow;`, so argument-dependent lookup picks the overloads of the
 * scalar type (ceres::sqrt for Jets). The restitution coefficient e and model constants stay
 * double: they are fixed per fit or per material, never differentiated.
 *
 * Notation: nu solid fraction, e normal restitution coefficient, eta = (1+e)/2, g0 radial
 * distribution at contact, T granular temperature (velocity^2), d diameter, rho particle density,
 * gamma shear rate.
 */
#pragma once

#include <cmath>
#include <limits>
#include <numbers>

namespace bagnold::fitting::kinetic_theory {

/// Carnahan–Starling: g0 = (2 - nu) / (2 (1 - nu)^3). Finite up to nu = 1.
template <class T>
T g0_carnahan_starling(const T& nu) {
  const T free_fraction = 1.0 - nu;
  return (2.0 - nu) / (2.0 * free_fraction * free_fraction * free_fraction);
}

/// Lun & Savage (1986): g0 = (1 - nu/nu_max)^(-2.5 nu_max); diverges at nu_max (0.64–0.65).
template <class T>
T g0_lun_savage(const T& nu, double nu_max = 0.64) {
  using std::pow;
  return pow(1.0 - nu / nu_max, -2.5 * nu_max);
}

/**
 * Chialvo & Sundaresan (2013), Eq. 31 (numbering of the implementation cited below):
 * g0 = (1 - nu/2)/(1 - nu)^3 + alpha2 nu^2/(phi_c - nu)^(3/2), alpha2 = 0.58,
 * continued linearly with the slope at nu* = phi_c - delta_phi (value and slope continuous), as in
 * gudaxia/twoPhaseEulerPimpleFoamPU ChialvoSundaresanRadial.C. The first term is Carnahan–Starling.
 *
 * delta_phi = 0.01 is our choice: that implementation reads it from its input ("alphaDelta") and
 * states no default. It keeps the divergent form up to 0.63 for phi_c = 0.64 (g0(0.63) = 244) and
 * makes g0 finite and increasing beyond, as a solver iterating through dense states needs.
 * phi_c is the jamming fraction: about 0.634–0.64 for frictionless, about 0.59 for mu_p = 0.5.
 */
template <class T>
T g0_chialvo_sundaresan(const T& nu, double phi_c = 0.64, double delta_phi = 0.01) {
  using std::pow;
  constexpr double alpha2 = 0.58;
  const double nu_star = phi_c - delta_phi;
  if (nu <= nu_star) return g0_carnahan_starling(nu) + alpha2 * nu * nu / pow(phi_c - nu, 1.5);
  // Slope at nu*: d/dnu (1 - nu/2)/(1 - nu)^3 = -1/(2(1 - nu)^3) + 3(1 - nu/2)/(1 - nu)^4 and
  // d/dnu alpha2 nu^2/(phi_c - nu)^1.5 = 2 alpha2 nu/(phi_c - nu)^1.5 + 1.5 alpha2 nu^2/(phi_c - nu)^2.5.
  const double gap = phi_c - nu_star;
  const double free_fraction = 1.0 - nu_star;
  const double value_at_star =
      g0_carnahan_starling(nu_star) + alpha2 * nu_star * nu_star / std::pow(gap, 1.5);
  const double slope_at_star =
      -0.5 / std::pow(free_fraction, 3) + 3.0 * (1.0 - 0.5 * nu_star) / std::pow(free_fraction, 4) +
      2.0 * alpha2 * nu_star / std::pow(gap, 1.5) + 1.5 * alpha2 * nu_star * nu_star / std::pow(gap, 2.5);
  return value_at_star + slope_at_star * (nu - nu_star);
}

enum class RadialDistribution { carnahan_starling, lun_savage, chialvo_sundaresan };

/// g0 of the selected model; packing_limit is nu_max (Lun–Savage) or phi_c (Chialvo–Sundaresan,
/// default delta_phi) and is not used by Carnahan–Starling.
template <class T>
T radial_distribution(RadialDistribution model, const T& nu, double packing_limit = 0.64) {
  switch (model) {
    case RadialDistribution::carnahan_starling: return g0_carnahan_starling(nu);
    case RadialDistribution::lun_savage: return g0_lun_savage(nu, packing_limit);
    case RadialDistribution::chialvo_sundaresan: break;
  }
  return g0_chialvo_sundaresan(nu, packing_limit);
}

/// Navier–Stokes-order coefficients: p = rho H T, tau = rho d J sqrt(T) gamma (shear stress),
/// Gamma = rho K T^(3/2)/d (collisional dissipation per volume).
template <class T>
struct Coefficients {
  T H;
  T J;
  T K;
};

/**
 * Lun, Savage, Jeffrey & Chepurniy (1984), J. Fluid Mech. 140:223 (their f1, f2, f5):
 *   H = nu (1 + 4 eta nu g0)
 *   J = (5 sqrt(pi)/96) [ (1 + 8/5 eta nu g0)(1 + 8/5 eta (3 eta - 2) nu g0) / (eta (2 - eta) g0)
 *                         + 768/(25 pi) eta nu^2 g0 ]
 *   K = (12/sqrt(pi)) (1 - e^2) nu^2 g0
 * J agrees with MFIX calc_mu_s.f without its (2+alpha)/3 prefactor (design note 5.2).
 */
template <class T>
Coefficients<T> lun_1984(const T& nu, double e, const T& g0) {
  constexpr double pi = std::numbers::pi;
  const double sqrt_pi = std::sqrt(pi);
  const double eta = 0.5 * (1.0 + e);
  const T nu_g0 = nu * g0;
  const T kinetic = (1.0 + 1.6 * eta * nu_g0) * (1.0 + 1.6 * eta * (3.0 * eta - 2.0) * nu_g0) /
                    (eta * (2.0 - eta) * g0);
  const T collisional = 768.0 / (25.0 * pi) * eta * nu * nu_g0;
  return {nu * (1.0 + 4.0 * eta * nu_g0), 5.0 * sqrt_pi / 96.0 * (kinetic + collisional),
          12.0 / sqrt_pi * (1.0 - e * e) * nu * nu_g0};
}

/// Garzó & Dufty (1999) first Sonine coefficient of the homogeneous cooling state (3D):
/// c* = 32 (1 - e)(1 - 2 e^2) / (81 - 17 e + 30 e^2 (1 - e)). Zero for e = 1 and e = 1/sqrt(2).
inline double garzo_dufty_sonine_coefficient(double e) {
  return 32.0 * (1.0 - e) * (1.0 - 2.0 * e * e) / (81.0 - 17.0 * e + 30.0 * e * e * (1.0 - e));
}

/// Garzó & Dufty (1999), Phys. Rev. E 59:5895, first Sonine approximation, 3D, chi = g0 (design
/// note 5.4; checked against MFIX GT_PDE_GD):
///   zeta0* = (5/12) chi (1 - e^2)(1 + 3c*/32)            cooling rate / nu_0
///   nu_eta* = chi [1 - (1-e)^2/4](1 - c*/64)             viscous collision frequency / nu_0
///   gamma* = (128/(5 pi)) nu^2 chi (1 + e)(1 - c*/32)    bulk viscosity / eta_0
///   eta_k* = [1 - (2/5)(1 + e)(1 - 3e) nu chi] / (nu_eta* - zeta0*/2)
///   eta* = eta_k* [1 + (4/5) nu chi (1 + e)] + (3/5) gamma*
/// with eta_0 = (5 sqrt(pi)/96) rho d sqrt(T), so
///   H = nu (1 + 2 (1 + e) nu chi),  J = (5 sqrt(pi)/96) eta*,
///   K = (12/sqrt(pi)) (1 - e^2) nu^2 chi (1 + 3c*/32)    from Gamma = (3/2) n T zeta (derived).
/// H equals Lun's; at e = 1 (c* = 0) J equals Lun's as well.
template <class T>
Coefficients<T> garzo_dufty_1999(const T& nu, double e, const T& g0) {
  constexpr double pi = std::numbers::pi;
  const double sqrt_pi = std::sqrt(pi);
  const double c_star = garzo_dufty_sonine_coefficient(e);
  const T nu_g0 = nu * g0;
  const T cooling_rate = 5.0 / 12.0 * g0 * (1.0 - e * e) * (1.0 + 3.0 * c_star / 32.0);
  const T viscous_collision_frequency = g0 * (1.0 - 0.25 * (1.0 - e) * (1.0 - e)) * (1.0 - c_star / 64.0);
  const T bulk_viscosity = 128.0 / (5.0 * pi) * nu * nu_g0 * (1.0 + e) * (1.0 - c_star / 32.0);
  const T kinetic_viscosity =
      (1.0 - 0.4 * (1.0 + e) * (1.0 - 3.0 * e) * nu_g0) / (viscous_collision_frequency - 0.5 * cooling_rate);
  const T shear_viscosity = kinetic_viscosity * (1.0 + 0.8 * nu_g0 * (1.0 + e)) + 0.6 * bulk_viscosity;
  return {nu * (1.0 + 2.0 * (1.0 + e) * nu_g0), 5.0 * sqrt_pi / 96.0 * shear_viscosity,
          12.0 / sqrt_pi * (1.0 - e * e) * nu * nu_g0 * (1.0 + 3.0 * c_star / 32.0)};
}

/// Steady simple-shear state in units of d and gamma: T/(d gamma)^2, tau/(rho d^2 gamma^2),
/// p/(rho d^2 gamma^2) and the friction coefficient tau/p.
template <class T>
struct SimpleShear {
  T temperature;
  T shear_stress;
  T pressure;
  T friction;
};

/**
 * Production tau gamma = dissipation Gamma gives (design note 5.1, derived)
 *   T* = J/K,  tau* = J^(3/2)/K^(1/2),  p* = H J/K,  mu = sqrt(J K)/H.
 * Without dissipation (K <= 0, i.e. e = 1) shear heats the gas for ever and there is no steady
 * state: temperature, shear stress and pressure are returned as +infinity explicitly, and friction
 * as 0, its limit for e -> 1 (tau grows like sqrt(T), p like T).
 */
template <class T>
SimpleShear<T> simple_shear(const Coefficients<T>& c) {
  using std::sqrt;
  if (!(c.K > 0.0)) {
    const T infinite(std::numeric_limits<double>::infinity());
    return {infinite, infinite, infinite, T(0.0)};
  }
  const T temperature = c.J / c.K;
  return {temperature, c.J * sqrt(temperature), c.H * temperature, sqrt(c.J * c.K) / c.H};
}

}  // namespace bagnold::fitting::kinetic_theory
