#pragma once
// Time scales of a contact, from which the time step is chosen as a fraction.
#include <cmath>
#include <numbers>

namespace bagnold::dem {

// Duration of an elastic Hertz impact at normal speed v:
// t_c = 2.8683 (m*^2 / (R* E*^2 v))^(1/5) (Johnson, Contact Mechanics, 1985, sec. 11.2).
inline double hertz_contact_time(double m_eff, double r_eff, double e_star, double v) {
  return 2.8683 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * v), 0.2);
}

// Largest overlap of that impact: delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5).
inline double hertz_max_overlap(double m_eff, double r_eff, double e_star, double v) {
  return std::pow(15.0 * m_eff * v * v / (16.0 * e_star * std::sqrt(r_eff)), 0.4);
}

// Undamped linear-spring contact time pi sqrt(m*/k).
inline double linear_contact_time(double m_eff, double k) { return std::numbers::pi * std::sqrt(m_eff / k); }

// Linear stiffness that gives the same largest overlap as Hertz at impact speed v: k = m* v^2 / delta_max^2.
inline double hertz_equivalent_stiffness(double m_eff, double r_eff, double e_star, double v) {
  const double d = hertz_max_overlap(m_eff, r_eff, e_star, v);
  return m_eff * v * v / (d * d);
}

// Rayleigh-wave time of a sphere of radius R: t_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766)
// (Ning & Thornton; the usual bound of DEM time steps in codes such as EDEM and LIGGGHTS).
inline double rayleigh_time(double radius, double density, double young_modulus, double poisson_ratio) {
  const double shear_modulus = young_modulus / (2.0 * (1.0 + poisson_ratio));
  return std::numbers::pi * radius * std::sqrt(density / shear_modulus) / (0.1631 * poisson_ratio + 0.8766);
}

}  // namespace bagnold::dem
