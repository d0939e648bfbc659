/**
 * @file
 * @brief The closure forms that `bagnold fit` fits and the continuum solver evaluates: the dilute
 *        A_eff law, stress versus solid fraction (kinetic theory with a fitted correction, and the
 *        jamming-divergent power law) and the Chialvo-Sun-Sundaresan-type blend of the inertial and
 *        quasistatic pressure. mu(I) and phi(I) are in granular_rheology.h.
 *
 * As in kinetic_theory.h and granular_rheology.h, state variables have scalar type T and fitted
 * parameters type P, both templated, so Ceres Jets differentiate with respect to either and the
 * continuum solver calls the same code with doubles. The restitution coefficient stays double: it
 * is an input of each DEM run, never fitted.
 *
 * Stresses are dimensionless, sigma* = sigma / (rho d^2 gamma_dot^2) with d the equal-volume
 * sphere diameter (physics-references.md section 1).
 */
#pragma once

#include <cmath>

#include "bagnold/fitting/kinetic_theory.h"

namespace bagnold::fitting {

/// Which stress a stress closure gives: the pressure p* or the shear stress tau* = -sigma_xy*.
enum class StressComponent { pressure, shear_stress };

/// Which kinetic theory supplies the sphere baseline.
enum class KineticTheory { lun_1984, garzo_dufty_1999 };

/// The radial distribution at contact of the baseline and its packing limit (kinetic_theory.h).
struct RadialDistributionChoice {
  kinetic_theory::RadialDistribution model = kinetic_theory::RadialDistribution::carnahan_starling;
  double packing_limit = 0.64;  // nu_max (Lun-Savage) or phi_c (Chialvo-Sundaresan)
};

/**
 * Sphere baseline of kinetic theory in steady simple shear (physics-references.md 5.1):
 * p* = H J / K or tau* = J^(3/2) / K^(1/2), with the coefficients of the selected theory and the
 * selected g0 (Carnahan-Starling by default: dilute and moderately dense flow).
 * Requires e < 1 (no steady state without dissipation).
 */
template <class T>
T kinetic_theory_stress(const T& nu, double e, StressComponent component, KineticTheory theory,
                        RadialDistributionChoice g = {}) {
  namespace kt = kinetic_theory;
  const T g0 = kt::radial_distribution(g.model, nu, g.packing_limit);
  const kt::Coefficients<T> c =
      theory == KineticTheory::lun_1984 ? kt::lun_1984(nu, e, g0) : kt::garzo_dufty_1999(nu, e, g0);
  const kt::SimpleShear<T> s = kt::simple_shear(c);
  return component == StressComponent::pressure ? s.pressure : s.shear_stress;
}

/// sigma*(AR, nu) = sigma*_sphere(nu) c A*^(-n): the dilute scaling of Guo et al. (2012) with the
/// exponent fitted (the scaling argument of physics-references.md 3 gives n = 2 for nu <~ 0.1).
template <class T>
struct DiluteAeffParameters {
  T c;  // prefactor (1 if the sphere baseline is exact)
  T n;  // exponent of the normalized effective projected area A* = A_eff / (pi d_v^2 / 4)
};

template <class T, class P>
auto dilute_aeff_stress(const T& nu, const T& a_eff, double e, StressComponent component, KineticTheory theory,
                        const DiluteAeffParameters<P>& p, RadialDistributionChoice g = {}) {
  using std::exp;
  using std::log;
  // A*^(-n) = exp(-n ln A*): defined for A* > 0 and differentiable in n at A* = 1 (pow is not
  // always, for Jets).
  return kinetic_theory_stress(nu, e, component, theory, g) * p.c * exp(-p.n * log(a_eff));
}

/// sigma*(nu) = sigma*_KT(nu, e) c (1 + b nu): the kinetic-theory baseline times a fitted linear
/// correction (c = 1, b = 0 is the theory itself).
template <class T>
struct KineticTheoryCorrectionParameters {
  T c;
  T b;
};

template <class T, class P>
auto corrected_kinetic_theory_stress(const T& nu, double e, StressComponent component, KineticTheory theory,
                                     const KineticTheoryCorrectionParameters<P>& p, RadialDistributionChoice g = {}) {
  return kinetic_theory_stress(nu, e, component, theory, g) * p.c * (1.0 + p.b * nu);
}

/// sigma*(nu) = k (nu_c - nu)^(-alpha): the divergence of the stresses at the jamming fraction
/// nu_c in rate-controlled (inertial) flow; alpha = 2 is Bagnold scaling with p ~ (b/(nu_c-nu))^2
/// (physics-references.md 6.2-6.3). Valid for nu < nu_c only.
template <class T>
struct JammingParameters {
  T k;
  T nu_c;
  T alpha;
};

template <class T, class P>
auto jamming_stress(const T& nu, const JammingParameters<P>& p) {
  using std::exp;
  using std::log;
  return p.k * exp(-p.alpha * log(p.nu_c - nu));
}

/**
 * Chialvo, Sun & Sundaresan (2012)-type blend of the pressure below jamming, in the dimensionless
 * form of the rate-controlled shear cell: the inertial branch p*_I = (b / (phi_c - nu))^2 blended
 * harmonically with the intermediate branch p*_int = a_int (a constant at fixed gamma_dot* and
 * stiffness): 1/p* = 1/p*_I + 1/p*_int (structure: physics-references.md 6.3, the quasistatic
 * branch above phi_c is not fitted from rate-controlled data). Parameters b, phi_c, a_int.
 */
template <class T>
struct ChialvoSunSundaresanParameters {
  T b;
  T phi_c;
  T a_int;
};

template <class T, class P>
auto chialvo_sun_sundaresan_pressure(const T& nu, const ChialvoSunSundaresanParameters<P>& p) {
  const auto gap = p.phi_c - nu;
  const auto inertial = p.b * p.b / (gap * gap);
  return 1.0 / (1.0 / inertial + 1.0 / p.a_int);
}

}  // namespace bagnold::fitting
