#pragma once
// Coarse-grained continuum fields on a 1D grid along one axis (Goldhirsch 2010, Granular Matter
// 12:239; Weinhart et al. 2012, Granular Matter 14:289), for scenes that are inhomogeneous along
// that axis (chute depth profiles, a shear band). With a kernel phi of unit integral,
//   density           rho(y) = sum_p m_p phi(y - y_p)
//   momentum density  p(y)   = sum_p m_p v_p phi(y - y_p),        velocity V = p / rho
//   kinetic stress    sigma^k(y) = sum_p m_p v'_p v'_p phi(y - y_p), v'_p = v_p - V(y)
//                               = sum_p m_p v_p v_p phi(y - y_p) - rho V V
//   contact stress    sigma^c(y) = sum_c f_c (x) l_c int_0^1 phi(y - y_j - s l_c,y) ds
// (compressive positive, as in snapshot_stress.h). The contact term spreads each pair's virial
// along the branch from x_j to x_i = x_j + l, so that div sigma^c balances the contact forces
// exactly; summed over the grid it is the volume-averaged contact stress, and in a uniform state
// the fields equal the bulk values.
// Kernel: a Gaussian of standard deviation w spread over the cross-section A normal to the axis,
// phi(s) = exp(-s^2 / 2w^2) / (sqrt(2 pi) w A); its integral along a branch is a difference of
// error functions. In a periodic domain every image within 8 w contributes (the tail beyond is
// below 1e-14). Bonds and cohesion are left out: coarse-grain them with their own kind later.
#include <span>
#include <vector>

#include "bagnold/homogenization/snapshot.h"

namespace bagnold::homogenization {

struct CoarseGrainingGrid {
  int axis = 1;                 // 0, 1, 2: the fields vary along x, y or z
  double lower = 0.0, upper = 1.0;  // extent along the axis, the period when periodic, m
  std::size_t points = 64;      // nodes at the cell centres lower + (k + 1/2) (upper - lower) / points
  double cross_section = 1.0;   // area of the plane normal to the axis, m^2
  double kernel_width = 0.1;    // w, m; resolve it with a node spacing of w/2 or finer
  bool periodic = true;
  double spacing() const { return (upper - lower) / double(points); }
};

struct CoarseGrainedFields {
  std::vector<double> position;                   // nodes along the axis, m
  std::vector<double> density;                    // kg/m^3
  std::vector<Eigen::Vector3d> momentum_density;  // kg/(m^2 s)
  std::vector<Eigen::Vector3d> velocity;          // m/s (0 where the density vanishes)
  std::vector<Eigen::Matrix3d> kinetic_stress;    // Pa
  std::vector<Eigen::Matrix3d> contact_stress;    // Pa
};

CoarseGrainedFields coarse_grain(std::span<const ParticleSample> particles, std::span<const ContactSample> contacts,
                                 const CoarseGrainingGrid& grid);

}  // namespace bagnold::homogenization
