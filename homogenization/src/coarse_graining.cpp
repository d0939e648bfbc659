#include "bagnold/homogenization/coarse_graining.h"

#include <cmath>
#include <numbers>

namespace bagnold::homogenization {

namespace {
// The Gaussian kernel of one grid, summed over the periodic images that reach a node.
class GaussianKernel {
 public:
  explicit GaussianKernel(const CoarseGrainingGrid& grid)
      : w_(grid.kernel_width),
        area_(grid.cross_section),
        period_(grid.upper - grid.lower),
        images_(grid.periodic ? int(std::ceil(8.0 * w_ / period_)) + 1 : 0) {}

  // phi(s) over all images s + k L.
  double value(double s) const {
    double sum = 0.0;
    for (int k = -images_; k <= images_; ++k) {
      const double u = (s + k * period_) / w_;
      sum += std::exp(-0.5 * u * u);
    }
    return sum / (std::sqrt(2.0 * std::numbers::pi) * w_ * area_);
  }

  // int_0^1 phi(s - t l) dt over all images: (Phi(s/w) - Phi((s - l)/w)) / l with Phi the normal
  // distribution function; for a branch much shorter than w the kernel at its middle (the
  // difference of Phi would lose digits).
  double along_branch(double s, double l) const {
    if (std::abs(l) < 1e-6 * w_) return value(s - 0.5 * l);
    double sum = 0.0;
    for (int k = -images_; k <= images_; ++k) {
      const double u = (s + k * period_) / w_;
      sum += normal_distribution(u) - normal_distribution(u - l / w_);
    }
    return sum / (l * area_);
  }

 private:
  static double normal_distribution(double u) { return 0.5 * std::erfc(-u / std::numbers::sqrt2); }
  double w_, area_, period_;
  int images_;
};
}  // namespace

CoarseGrainedFields coarse_grain(std::span<const ParticleSample> particles, std::span<const ContactSample> contacts,
                                 const CoarseGrainingGrid& grid) {
  const GaussianKernel kernel(grid);
  const int a = grid.axis;
  CoarseGrainedFields f;
  f.position.resize(grid.points);
  f.density.assign(grid.points, 0.0);
  f.momentum_density.assign(grid.points, Eigen::Vector3d::Zero());
  f.velocity.assign(grid.points, Eigen::Vector3d::Zero());
  f.kinetic_stress.assign(grid.points, Eigen::Matrix3d::Zero());
  f.contact_stress.assign(grid.points, Eigen::Matrix3d::Zero());
  for (std::size_t k = 0; k < grid.points; ++k) {
    const double y = grid.lower + (double(k) + 0.5) * grid.spacing();
    f.position[k] = y;
    Eigen::Matrix3d momentum_flux = Eigen::Matrix3d::Zero();  // sum m v v phi
    for (const ParticleSample& p : particles) {
      const double phi = kernel.value(y - p.position[a]);
      const Eigen::Vector3d v = to_eigen(p.velocity);
      f.density[k] += p.mass * phi;
      f.momentum_density[k] += p.mass * phi * v;
      momentum_flux += p.mass * phi * v * v.transpose();
    }
    if (f.density[k] > 0.0) {
      f.velocity[k] = f.momentum_density[k] / f.density[k];
      f.kinetic_stress[k] = momentum_flux - f.density[k] * f.velocity[k] * f.velocity[k].transpose();
    }
    for (const ContactSample& c : contacts)
      if (c.kind == InteractionKind::contact)
        f.contact_stress[k] += kernel.along_branch(y - particles[c.j].position[a], c.branch[a]) *
                               (to_eigen(c.force) * to_eigen(c.branch).transpose());
  }
  return f;
}

}  // namespace bagnold::homogenization
