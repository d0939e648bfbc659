#pragma once
// Coarse-grained continuum fields of a snapshot on a 1D, 2D or 3D grid (Goldhirsch 2010, Granular
// Matter 12:239; Weinhart et al. 2012, Granular Matter 14:289), for scenes that vary along one
// axis (chute depth profiles, the homogeneity of a shear cell), in a plane (hopper fields) or in
// space. With a kernel phi of unit integral,
//   density           rho(r) = sum_p m_p phi(r - r_p)
//   momentum density  p(r)   = sum_p m_p v_p phi(r - r_p),        velocity V = p / rho
//   kinetic stress    sigma^k(r) = sum_p m_p v'_p v'_p phi(r - r_p)
//   contact stress    sigma^c(r) = sum_c sum_legs f_c (x) l int_0^1 phi(r - a - s l) ds
// compressive positive, as in snapshot_stress.h. The contact term spreads each contact's virial
// along the path it acts through: from the centre of mass of j to the contact point (leg
// a = x_j, l = branch_j) and on to the centre of mass of i (a = x_c, l = -branch_i). Its two legs
// sum to the Love-Weber tensor f (x) (branch_j - branch_i) of snapshot_stress.h, and div sigma^c
// balances the coarse-grained contact forces exactly, f (phi(r - x_j) - phi(r - x_i)); for spheres
// the legs are the centre-to-centre branch. Bonds and cohesion are left out (no contact point):
// coarse-grain them with their own kind later.
//
// Fluctuations v': about a given mean flow u(r_p) at each particle (the shear cell's imposed
// simple shear, which makes the grid sum of sigma^k the volume-averaged kinetic stress), or, without
// one, about the local velocity, sigma^k = sum m v v phi - rho V V (Weinhart et al.).
//
// Kernel: the product over the grid directions of a 1D kernel of standard deviation w
// (coarse_graining_kernel.h), spread evenly over the directions averaged out (their measure
// `extent`). Each node holds the average of the field over its cell rather than its value at the
// cell centre: the node sums of density and momentum times the cell volume are then the totals to
// rounding, for any width (w -> 0 is plain binning), and the node sum of sigma^c is sum f (x) l.
// Per axis, the cell average of phi is (F(b - x) - F(a - x)) / h over the cell [a, b], and along a
// leg the line integral is the exact difference of G (F and G the kernel's antiderivatives):
//   int_0^1 (F(b - x - s l) - F(a - x - s l)) ds / h
//     = (G(b - x) - G(b - x - l) - G(a - x) + G(a - x - l)) / (l h).
// On 2D and 3D grids the product of such factors has no closed line integral: legs are split at
// every point where a factor is not smooth (where an end of the kernel's support, or for Lucy's
// kernel its centre, crosses a cell edge) and each piece is integrated by Gauss-Legendre
// quadrature, exactly for Lucy's piecewise-polynomial kernel and to ~1e-13 for the Gaussian. The
// grid sum of sigma^c is exact (each point deposits the unit integral), and the momentum balance
// holds to round-off with either kernel (test_coarse_graining.cpp). The splits cost: a leg
// crosses a few kinks per cell it passes, each piece takes 4 to 8 points.
//
// Images: a particle reaches every node within the kernel's cutoff through every periodic image.
// In a Lees-Edwards box (sheared_images) the image one period up along y is displaced along x by
// the box offset and moves faster along x by shear_rate L_y; that enters when y is a periodic grid
// axis (the x shift on grids that also have x, the velocity jump in the momentum and, without a
// mean flow, in the kinetic stress; fluctuations about the mean flow are the same in every image).
#include <optional>
#include <span>
#include <vector>

#include "bagnold/homogenization/coarse_graining_kernel.h"
#include "bagnold/homogenization/snapshot.h"

namespace bagnold::homogenization {

// One direction the fields vary along.
struct GridAxis {
  int axis = 1;                     // 0, 1, 2 for x, y, z
  double lower = 0.0, upper = 1.0;  // extent along the axis, the period when periodic, m
  std::size_t points = 64;          // cells of width (upper - lower) / points, a node at each centre
  bool periodic = true;
  double spacing() const { return (upper - lower) / double(points); }
};

struct CoarseGrainingGrid {
  // One, two or three axes in increasing order of `axis`; nodes are numbered with the first axis
  // fastest, k = k_0 + points_0 (k_1 + points_1 k_2).
  std::vector<GridAxis> axes{GridAxis{}};
  // Measure of the directions averaged over: the area normal to a 1D grid's axis (m^2), the length
  // normal to a 2D grid's plane (m); 1 for a 3D grid.
  double extent = 1.0;
  std::size_t nodes() const;
  double cell_volume() const;  // of one node's cell, m^3
  Eigen::Vector3d node_position(std::size_t node) const;  // cell centre, 0 along the directions averaged over
};

// The Lees-Edwards images of a box periodic in y (the period is the y axis's extent).
struct ShearedImages {
  double offset = 0.0;    // x displacement of the image one period up, m
  double velocity = 0.0;  // its x velocity jump, shear_rate * L_y, m/s
};

struct CoarseGraining {
  CoarseGrainingGrid grid;
  CoarseGrainingKernel kernel;
  ShearedImages sheared_images;               // used when y is a periodic grid axis
  std::optional<SimpleShearFlow> mean_flow;   // v' about u(r_p); none: about the local velocity
  // OpenMP threads: the particles and contacts are shared out in this many blocks, each with its
  // own node buffer, summed in block order (the fields are the same for the same count).
  int threads = 1;
};

// What one snapshot deposits on the nodes: every field linear in the particles and contacts, so
// that snapshots average node by node (coarse_grained_average.h).
struct CoarseGrainedSample {
  std::vector<double> density;                    // kg/m^3
  std::vector<Eigen::Vector3d> momentum_density;  // kg/(m^2 s)
  // sum m v' v' phi about the mean flow, or sum m v v phi without one, Pa
  std::vector<Eigen::Matrix3d> momentum_flux;
  std::vector<Eigen::Matrix3d> contact_stress;    // Pa
  bool about_mean_flow = false;

  // Node-wise sums and scaling, for averages over runs of samples (the same grid and flow).
  CoarseGrainedSample& operator+=(const CoarseGrainedSample& o) {
    for (std::size_t k = 0; k < density.size(); ++k) {
      density[k] += o.density[k];
      momentum_density[k] += o.momentum_density[k];
      momentum_flux[k] += o.momentum_flux[k];
      contact_stress[k] += o.contact_stress[k];
    }
    return *this;
  }
  CoarseGrainedSample& operator*=(double f) {
    for (std::size_t k = 0; k < density.size(); ++k) {
      density[k] *= f;
      momentum_density[k] *= f;
      momentum_flux[k] *= f;
      contact_stress[k] *= f;
    }
    return *this;
  }
};

struct CoarseGrainedFields {
  std::vector<Eigen::Vector3d> position;          // nodes, m
  std::vector<double> density;                    // kg/m^3
  std::vector<Eigen::Vector3d> momentum_density;  // kg/(m^2 s)
  std::vector<Eigen::Vector3d> velocity;          // m/s (0 where the density vanishes)
  std::vector<Eigen::Matrix3d> kinetic_stress;    // Pa
  std::vector<Eigen::Matrix3d> contact_stress;    // Pa
};

// Throws std::invalid_argument for a grid of no axis, more than three, axes out of order, or an
// axis of no cell or no length.
CoarseGrainedSample coarse_grain_sample(std::span<const ParticleSample> particles,
                                        std::span<const ContactSample> contacts, const CoarseGraining& cg);

// The sample's fields: V = p / rho and sigma^k = flux (about the mean flow) or flux - rho V V.
CoarseGrainedFields fields_of(const CoarseGrainedSample& sample, const CoarseGrainingGrid& grid);

inline CoarseGrainedFields coarse_grain(std::span<const ParticleSample> particles,
                                        std::span<const ContactSample> contacts, const CoarseGraining& cg) {
  return fields_of(coarse_grain_sample(particles, contacts, cg), cg.grid);
}

}  // namespace bagnold::homogenization
