#pragma once
// Stress of a sheared particle assembly, compressive positive (the convention of granular physics):
//   sigma_ij = (1/V) [ sum_p m_p v'_p,i v'_p,j  +  sum_contacts F^{ab}_i r^{ab}_j ]
// The kinetic (streaming) part uses fluctuations v' = v - u(y) about the Lees-Edwards mean flow
// u_x = shear_rate (y - L_y/2); the collisional part sums over contacts the force on a from b times
// the branch vector r^{ab} = x_a - x_b between the centres through the nearest (sheared) image.
// The centre-to-centre pair form equals sum_p sum_c (x_c - x_p) (x) F_c (contact point minus
// centre of mass) by force balance of each pair, so it also holds for non-spherical bodies.
// With u_x increasing with y the shear stress sigma_xy is negative; reports quote -sigma_xy.
#include "bagnold/dem/lees_edwards_box.h"
#include "bagnold/dem/particles.h"
#include "bagnold/dem/vec3.h"

namespace bagnold::homogenization {

using dem::Tensor3;

// (1/V) sum_p m_p v'_p (x) v'_p, Pa.
Tensor3 kinetic_stress(const dem::ParticleStore& particles, const dem::LeesEdwardsBox& box);

// Translational granular temperature T = sum_p m_p |v'_p|^2 / (3 sum_p m_p), m^2/s^2.
double granular_temperature(const dem::ParticleStore& particles, const dem::LeesEdwardsBox& box);

// (1/V) times a contact virial sum_c F_c (x) r_c, Pa.
Tensor3 collisional_stress(const Tensor3& virial, double volume);

// p = tr(sigma)/3 and the shear stress magnitude tau = -sigma_xy of simple shear u_x(y).
inline double pressure(const Tensor3& s) { return s.trace() / 3.0; }
inline double shear_stress(const Tensor3& s) { return -0.5 * (s.a[0][1] + s.a[1][0]); }

}  // namespace bagnold::homogenization
