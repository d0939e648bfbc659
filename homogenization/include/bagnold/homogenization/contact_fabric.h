#pragma once
// Contact and branch fabric, and the second-order anisotropies of the contact network in the
// flow-gradient plane (Azema & Radjai 2010, PRE 81:051304; Boton et al. 2013, PRE 87:032206).
//
// Fabric tensors (3D): F = <n n^T> of the unit contact normals and B = <l^ l^T> of the unit
// centre-to-centre branch directions, averaged over contacts; both have trace 1 and equal I/3 when
// the directions are isotropic.
//
// Plane anisotropies. Each contact is seen in the x-y plane through its normal's projection
// n = (cos theta, sin theta), with t = (-sin theta, cos theta); f_n = f.n, f_t = f.t, l_n = l.n,
// l_t = l.t from the in-plane components of the force f on i and the branch l = x_i - x_j. The
// polar distributions are approximated by their second Fourier harmonics,
//   P(theta)     = (1/pi) [1 + a_c cos 2(theta - theta_c)]     (theta modulo pi)
//   <f_n>(theta) = <f_n> [1 + a_n cos 2(theta - theta_n)]
//   <f_t>(theta) = -<f_n> a_t sin 2(theta - theta_t)
//   <l_n>(theta) = <l_n> [1 + a_ln cos 2(theta - theta_ln)]
//   <l_t>(theta) = -<l_n> a_lt sin 2(theta - theta_lt)
// and the amplitudes are read off the fabric tensors F_ij = <n_i n_j>, chi^n_ij = <f_n n_i n_j> /
// <f_n>, chi^t_ij = <f_t n_i t_j> / <f_n> (and likewise with l). Writing the deviator of a 2x2
// tensor T as the complex number Z(T) = T_xx - T_yy + 2i T_xy (so Z(n n^T) = e^{2i theta} and
// Z(sym n t^T) = i e^{2i theta}), and an anisotropy as the complex amplitude a e^{2i theta_a}:
//   a_c e^{2i theta_c}   = 2 <e^{2i theta}>
//   a_n e^{2i theta_n}   = 2 <f_n e^{2i theta}> / <f_n> - a_c e^{2i theta_c}
//   a_t e^{2i theta_t}   = 2i <f_t e^{2i theta}> / <f_n>
//   a_ln e^{2i theta_ln} = 2 <l_n e^{2i theta}> / <l_n> - a_c e^{2i theta_c}
//   a_lt e^{2i theta_lt} = 2i <l_t e^{2i theta}> / <l_n>
// This is Azema & Radjai's a_c + a_n = 2 (chi^n_1 - chi^n_2) / (chi^n_1 + chi^n_2) etc., with the
// principal directions kept so that non-coaxial anisotropies add as they should. a_c and a_t are
// exact for the harmonic forms above; a_n (a_ln) is exact when the contacts are isotropic and
// otherwise biased at second order: the estimator gives
//   (a_c e^{2i theta_c} + a_n e^{2i theta_n}) / (1 + a_c a_n cos 2(theta_c - theta_n) / 2) - a_c e^{2i theta_c}.
// To first order, for coaxial anisotropies, the in-plane stress ratio follows from the contact
// stress integral: (sigma_1 - sigma_2) / (sigma_1 + sigma_2) ~ (a_c + a_n + a_t + a_ln + a_lt) / 2.
// Contacts whose normal is along z have no in-plane direction and are left out; only contacts count.
// Without contacts every tensor, anisotropy and distribution here is zero. A dilute snapshot holds
// few contacts: pool the contacts of many snapshots (ContactHarmonics, PolarSums) rather than
// average per-snapshot values.
#include <array>
#include <complex>
#include <span>
#include <vector>

#include "bagnold/homogenization/snapshot.h"

namespace bagnold::homogenization {

Eigen::Matrix3d contact_normal_fabric(std::span<const ContactSample> contacts);
Eigen::Matrix3d branch_fabric(std::span<const ContactSample> contacts);

// One second-order anisotropy: amplitude a >= 0 and its principal direction, the angle to x in
// [-pi/2, pi/2), rad.
struct PlaneAnisotropy {
  double magnitude = 0.0;
  double direction = 0.0;
};

struct ContactAnisotropies {
  PlaneAnisotropy contact;            // a_c, theta_c
  PlaneAnisotropy normal_force;       // a_n, theta_n
  PlaneAnisotropy tangential_force;   // a_t, theta_t
  PlaneAnisotropy normal_branch;      // a_ln, theta_ln
  PlaneAnisotropy tangential_branch;  // a_lt, theta_lt
};

ContactAnisotropies contact_anisotropies(std::span<const ContactSample> contacts);

// What the anisotropies are ratios of, summed over the in-plane contacts: their number, the sums
// of f_n and l_n, and the moments sum w e^{2i theta} with the weights w = 1, f_n, f_t, l_n, l_t.
// Sums of many snapshots pool their contacts, which a dilute flow needs (a snapshot with one
// contact or none has no meaningful anisotropy of its own).
struct ContactHarmonics {
  double count = 0.0, normal_force = 0.0, normal_branch = 0.0;
  std::complex<double> contact_moment, normal_force_moment, tangential_force_moment, normal_branch_moment,
      tangential_branch_moment;
  ContactHarmonics& operator+=(const ContactHarmonics& other);
};

ContactHarmonics contact_harmonics(std::span<const ContactSample> contacts);
// The anisotropies a e^{2i theta_a} as complex amplitudes, in the order a_c, a_n, a_t, a_ln, a_lt;
// zero without contacts, and the force (branch) ones zero when no contact carries a normal force
// (has a normal branch).
std::array<std::complex<double>, 5> anisotropy_amplitudes(const ContactHarmonics& harmonics);
ContactAnisotropies contact_anisotropies(const ContactHarmonics& harmonics);

// The polar distributions themselves on `bins` equal bins of theta in [0, pi).
struct PolarDistributions {
  std::vector<double> angle;                   // bin centres, rad
  std::vector<double> contact_density;         // P(theta), 1/rad, integrates to 1 over [0, pi)
  std::vector<double> mean_normal_force;       // <f_n>(theta), N (0 in an empty bin)
  std::vector<double> mean_tangential_force;   // <f_t>(theta), N
  std::vector<double> mean_normal_branch;      // <l_n>(theta), m
  std::vector<double> mean_tangential_branch;  // <l_t>(theta), m
};

PolarDistributions polar_distributions(std::span<const ContactSample> contacts, std::size_t bins);

// What the distributions are made of: per bin the number of contacts and the sums of f_n, f_t,
// l_n, l_t over them. Sums of many snapshots pool their contacts.
struct PolarSums {
  std::vector<double> contacts, normal_force, tangential_force, normal_branch, tangential_branch;
  PolarSums& operator+=(const PolarSums& other);  // same number of bins
};

PolarSums polar_sums(std::span<const ContactSample> contacts, std::size_t bins);
PolarDistributions polar_distributions(const PolarSums& sums);

}  // namespace bagnold::homogenization
