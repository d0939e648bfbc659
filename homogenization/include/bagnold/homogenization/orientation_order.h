#pragma once
// Orientational order of the particles' symmetry axes u_p (the rod axis; the normal of a disk):
//   Q = (1/N) sum_p (3/2 u_p u_p^T - 1/2 I),
// traceless and symmetric, invariant under u -> -u. Its largest eigenvalue S is the order
// parameter, 0 for isotropic axes and 1 for perfect alignment; its eigenvector is the director.
// For N isotropic axes the entries of Q are sample means with standard deviation ~ N^(-1/2), so a
// finite snapshot of a disordered state has S ~ N^(-1/2), not 0.
// Pass only the non-spherical particles: a sphere's axis is arbitrary.
#include <span>
#include <vector>

#include "bagnold/homogenization/snapshot.h"

namespace bagnold::homogenization {

struct OrientationOrder {
  Eigen::Matrix3d order_tensor = Eigen::Matrix3d::Zero();  // Q
  double order_parameter = 0.0;                            // S, largest eigenvalue of Q
  Eigen::Vector3d director = Eigen::Vector3d::UnitX();     // unit eigenvector of S
  // Angle of the director's projection on the flow-gradient plane to the flow direction x,
  // measured towards the gradient direction y, in [-pi/2, pi/2), rad.
  double director_angle = 0.0;
};

// Throws std::invalid_argument for no particles.
OrientationOrder orientation_order(std::span<const ParticleSample> particles);

// A probability density of an angle on `bins` equal bins of [lower, upper), per radian.
struct AngleDensity {
  double lower = 0.0, upper = 0.0;  // rad
  std::vector<double> density;      // 1/rad, integrates to 1
  double bin_width() const { return (upper - lower) / double(density.size()); }
};

// Angle of each axis, projected on the flow-gradient plane, to the flow direction x, in
// [-pi/2, pi/2) (axes along z, with no projection, are left out). Uniform 1/pi for isotropic axes.
AngleDensity flow_plane_angle_density(std::span<const ParticleSample> particles, std::size_t bins);

// Polar angle theta in [0, pi/2] between each axis and the flow direction x, the angle that sets
// a particle's projected area across the flow; sin(theta) for isotropic axes.
AngleDensity flow_polar_angle_density(std::span<const ParticleSample> particles, std::size_t bins);

}  // namespace bagnold::homogenization
