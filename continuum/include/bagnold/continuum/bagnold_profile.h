/**
 * @file
 * @brief The exact steady uniform flow of an incompressible mu(I) material down a rough incline: the Bagnold
 *        profile, against which the chute scene is verified.
 *
 * Derivation. Take x down the slope, z normal to the bed (z = 0 the rough base, z = h the free surface),
 * inclination theta, gravity g, bulk density rho_b = phi rho_s (phi the solid fraction, rho_s the grain
 * density). A uniform flow has u = u(z) e_x, so div u = 0 and u . grad u = 0, and the momentum balance
 * div sigma + rho_b g = 0 with sigma = -p 1 + tau reduces to
 *   d tau_xz / dz = -rho_b g sin(theta),     -dp/dz = rho_b g cos(theta).
 * The traction-free surface (sigma n = 0 at z = h) gives tau_xz(h) = 0 and p(h) = 0, so
 *   p(z) = phi rho_s g cos(theta) (h - z),   tau_xz(z) = phi rho_s g sin(theta) (h - z)
 * (the lithostatic pressure). In simple shear |tau| = mu(I) p, hence mu(I) = tan(theta) at every depth: the
 * inertial number is uniform, I = I_b with mu(I_b) = tan(theta); for the Jop et al. (2006) curve
 *   I_b = I_0 (tan(theta) - mu_s) / (mu_2 - tan(theta)),   which exists only for mu_s < tan(theta) < mu_2.
 * From I = gamma_dot d / sqrt(p / rho_s) with gamma_dot = du/dz:
 *   du/dz = (I_b / d) sqrt(p / rho_s) = (I_b / d) sqrt(phi g cos(theta)) (h - z)^{1/2},
 * and integrating from the no-slip base u(0) = 0:
 *   u(z) = (2/3) (I_b / d) sqrt(phi g cos(theta)) [ h^{3/2} - (h - z)^{3/2} ],
 * with the surface velocity u(h) = (2/3) (I_b / d) sqrt(phi g cos(theta)) h^{3/2} and the depth average 3/5
 * of it. The profile only depends on the curve through I_b, so it holds for any increasing mu(I) (the
 * Barker-Gray curve included) once I_b = mu^{-1}(tan theta) is found. (GDR MiDi 2004; Jop et al. 2006; the
 * same closed form is checked by Basilisk's bagnold_periodic.c.)
 */
#pragma once

#include <algorithm>
#include <cmath>

namespace bagnold::continuum {

struct BagnoldProfile {
  double inertial_number = 0.0;  ///< I_b, with mu(I_b) = tan(theta)
  double inclination = 0.0;      ///< theta; rad
  double depth = 0.0;            ///< h; m
  double gravity = 0.0;          ///< g; m/s^2
  double solid_fraction = 0.0;   ///< phi
  double diameter = 0.0;         ///< d; m
  double grain_density = 0.0;    ///< rho_s; kg/m^3

  /// u(z); m/s. z is the height above the base.
  double velocity(double z) const {
    const double scale = (2.0 / 3.0) * inertial_number / diameter * std::sqrt(solid_fraction * gravity * std::cos(inclination));
    return scale * (std::pow(depth, 1.5) - std::pow(std::max(depth - z, 0.0), 1.5));
  }
  double surface_velocity() const { return velocity(depth); }
  /// The lithostatic pressure p(z) = phi rho_s g cos(theta) (h - z); Pa.
  double pressure(double z) const {
    return solid_fraction * grain_density * gravity * std::cos(inclination) * (depth - z);
  }
};

}  // namespace bagnold::continuum
