#pragma once
// Coarse-grained continuum fields on a 1D or 2D grid (Goldhirsch 2010, Granular Matter 12:239;
// Weinhart et al. 2012, Granular Matter 14:289), for scenes that are inhomogeneous along one axis
// (chute depth profiles, a shear band) or in a plane (hopper fields). With a kernel phi of unit
// integral over the box,
//   density           rho(r) = sum_p m_p phi(r - r_p)
//   momentum density  p(r)   = sum_p m_p v_p phi(r - r_p),        velocity V = p / rho
//   kinetic stress    sigma^k(r) = sum_p m_p v'_p v'_p phi(r - r_p), v'_p = v_p - V(r)
//                               = sum_p m_p v_p v_p phi(r - r_p) - rho V V
//   contact stress    sigma^c(r) = sum_c f_c (x) l_c int_0^1 phi(r - r_j - s l_c) ds
// (compressive positive, as in snapshot_stress.h). The contact term spreads each pair's virial
// along the branch from x_j to x_i = x_j + l, so that div sigma^c balances the coarse-grained
// contact forces exactly; summed over the grid it is the volume-averaged contact stress, and in a
// uniform state the fields equal the bulk values.
// Kernel: an isotropic Gaussian of standard deviation w over the d = 1 or 2 grid directions,
// spread evenly over the directions averaged out (their measure `extent`):
//   phi(s) = exp(-|s|^2 / 2w^2) / ((2 pi)^(d/2) w^d extent).
// Along a branch of in-grid length L and direction e it factorises into a Gaussian of the distance
// s_perp from the branch line and one along it, whose integral is a difference of the normal
// distribution function Phi:
//   int_0^1 phi(s - t l) dt = exp(-s_perp^2 / 2w^2) [Phi(s.e / w) - Phi((s.e - L) / w)]
//                             / ((2 pi)^((d-1)/2) w^(d-1) extent L).
// Along a periodic axis every image within 8 w contributes (the tail beyond is below 1e-14).
// Bonds and cohesion are left out: coarse-grain them with their own kind later.
#include <span>
#include <vector>

#include "bagnold/homogenization/snapshot.h"

namespace bagnold::homogenization {

// One direction the fields vary along.
struct GridAxis {
  int axis = 1;                     // 0, 1, 2 for x, y, z
  double lower = 0.0, upper = 1.0;  // extent along the axis, the period when periodic, m
  std::size_t points = 64;          // nodes at the cell centres lower + (k + 1/2) (upper - lower) / points
  bool periodic = true;
  double spacing() const { return (upper - lower) / double(points); }
};

struct CoarseGrainingGrid {
  // One axis, or two in increasing order of `axis`; nodes are numbered with the first axis
  // fastest, k = k_0 + points_0 k_1.
  std::vector<GridAxis> axes{GridAxis{}};
  // Measure of the directions averaged over: the area normal to a 1D grid's axis (m^2), the length
  // normal to a 2D grid's plane (m).
  double extent = 1.0;
  double kernel_width = 0.1;  // w, m; resolve it with a node spacing of w/2 or finer
  std::size_t nodes() const;
  double cell_volume() const;  // of one node's cell, m^3
};

struct CoarseGrainedFields {
  std::vector<Eigen::Vector3d> position;          // nodes, m (0 along the directions averaged over)
  std::vector<double> density;                    // kg/m^3
  std::vector<Eigen::Vector3d> momentum_density;  // kg/(m^2 s)
  std::vector<Eigen::Vector3d> velocity;          // m/s (0 where the density vanishes)
  std::vector<Eigen::Matrix3d> kinetic_stress;    // Pa
  std::vector<Eigen::Matrix3d> contact_stress;    // Pa
};

// Throws std::invalid_argument for a grid of no axis, more than two, or two out of order.
CoarseGrainedFields coarse_grain(std::span<const ParticleSample> particles, std::span<const ContactSample> contacts,
                                 const CoarseGrainingGrid& grid);

}  // namespace bagnold::homogenization
