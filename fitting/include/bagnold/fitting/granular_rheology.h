/**
 * @file
 * @brief Dense-flow closures in the inertial number: the mu(I) friction law of Jop, Forterre &
 *        Pouliquen (2006) and the linear phi(I) dilatancy law of GDR MiDi (2004).
 *
 * I = gamma_dot d / sqrt(p / rho_s) is the inertial number: the ratio of the time a grain takes to
 * fall into a hole under pressure p to the time the shear takes to move it past its neighbour.
 * Templated on the scalar so that Ceres Jets (fits) and the continuum solver evaluate one code.
 */
#pragma once

#include <cmath>

namespace bagnold::fitting {

/// Inertial number I = gamma_dot d / sqrt(p / rho_s), with gamma_dot the shear rate
/// (sqrt(2 D:D) for a 3D strain-rate tensor D = sym(grad u)), d the grain diameter, p the pressure.
template <class T>
T inertial_number(const T& shear_rate, const T& pressure, double diameter, double density) {
  using std::sqrt;
  return shear_rate * diameter / sqrt(pressure / density);
}

/// Parameters of mu(I) = mu_s + (mu_2 - mu_s) / (1 + I_0 / I): mu_s the static (I -> 0)
/// friction, mu_2 the limit at large I, I_0 the inertial number of the cross-over.
template <class T>
struct MuOfIParameters {
  T mu_s;
  T mu_2;
  T I_0;
};

/// mu(I) = mu_s + (mu_2 - mu_s) I / (I + I_0); written with I in the numerator so that it is
/// finite (mu_s) at I = 0.
template <class T, class P>
T mu_of_I(const T& I, const MuOfIParameters<P>& c) {
  return c.mu_s + (c.mu_2 - c.mu_s) * I / (I + c.I_0);
}

/// Parameters of the linear dilatancy law phi(I) = phi_c - a I (GDR MiDi 2004), valid while
/// phi stays positive (I < phi_c / a).
template <class T>
struct PhiOfIParameters {
  T phi_c;
  T a;
};

template <class T, class P>
T phi_of_I(const T& I, const PhiOfIParameters<P>& c) {
  return c.phi_c - c.a * I;
}

/// The glass-bead values of Jop, Forterre & Pouliquen (2006), Nature 441:727: mu_s = tan 20.9 deg,
/// mu_2 = tan 32.76 deg, I_0 = 0.279, for d = 0.53 mm and rho_s = 2450 kg/m^3 (phi = 0.6).
/// The continuum solver's built-in default when no fitted closure is given.
inline MuOfIParameters<double> jop_forterre_pouliquen_2006() { return {0.38186, 0.64347, 0.279}; }

}  // namespace bagnold::fitting
