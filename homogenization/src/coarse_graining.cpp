#include "bagnold/homogenization/coarse_graining.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bagnold::homogenization {

std::size_t CoarseGrainingGrid::nodes() const {
  std::size_t n = 1;
  for (const GridAxis& a : axes) n *= a.points;
  return n;
}

double CoarseGrainingGrid::cell_volume() const {
  double v = extent;
  for (const GridAxis& a : axes) v *= a.spacing();
  return v;
}

namespace {
constexpr double pi = std::numbers::pi;

// A point or a separation in the grid's directions (unused components stay 0).
using GridVector = std::array<double, 2>;

// The Gaussian kernel of one grid, summed over the periodic images that reach a node.
class GaussianKernel {
 public:
  explicit GaussianKernel(const CoarseGrainingGrid& grid) : grid_(grid), w_(grid.kernel_width) {
    const double d = double(grid.axes.size());
    norm_ = 1.0 / (std::pow(2.0 * pi, 0.5 * d) * std::pow(w_, d) * grid.extent);
    branch_norm_ = 1.0 / (std::pow(2.0 * pi, 0.5 * (d - 1)) * std::pow(w_, d - 1) * grid.extent);
    for (std::size_t a = 0; a < grid.axes.size(); ++a) {
      const GridAxis& axis = grid.axes[a];
      period_[a] = axis.upper - axis.lower;
      // After wrapping into [-L/2, L/2], images k L with |k| L - L/2 < 8 w reach the node.
      images_[a] = axis.periodic ? int(std::floor(8.0 * w_ / period_[a] + 0.5)) : 0;
    }
  }

  // phi(s) over all images.
  double value(const GridVector& s) const {
    double sum = 0.0;
    for_each_image(s, [&](const GridVector& u) { sum += std::exp(-0.5 * (u[0] * u[0] + u[1] * u[1]) / (w_ * w_)); });
    return norm_ * sum;
  }

  // int_0^1 phi(s - t l) dt over all images; for a branch much shorter than w the kernel at its
  // middle (the difference of Phi would lose digits).
  double along_branch(const GridVector& s, const GridVector& l) const {
    const double length = std::hypot(l[0], l[1]);
    if (length < 1e-6 * w_) return value({s[0] - 0.5 * l[0], s[1] - 0.5 * l[1]});
    const GridVector e{l[0] / length, l[1] / length};
    double sum = 0.0;
    for_each_image(s, [&](const GridVector& u) {
      const double along = u[0] * e[0] + u[1] * e[1];
      const double across2 = std::max(0.0, u[0] * u[0] + u[1] * u[1] - along * along);
      sum += std::exp(-0.5 * across2 / (w_ * w_)) * (normal_distribution(along / w_) - normal_distribution((along - length) / w_));
    });
    return branch_norm_ * sum / length;
  }

 private:
  static double normal_distribution(double u) { return 0.5 * std::erfc(-u / std::numbers::sqrt2); }

  // Calls f(s + k L) for every image k of the wrapped separation s.
  template <class F>
  void for_each_image(GridVector s, F f) const {
    for (std::size_t a = 0; a < grid_.axes.size(); ++a)
      if (grid_.axes[a].periodic) s[a] -= period_[a] * std::nearbyint(s[a] / period_[a]);
    for (int k0 = -images_[0]; k0 <= images_[0]; ++k0)
      for (int k1 = -images_[1]; k1 <= images_[1]; ++k1) f(GridVector{s[0] + k0 * period_[0], s[1] + k1 * period_[1]});
  }

  const CoarseGrainingGrid& grid_;
  double w_, norm_, branch_norm_;
  GridVector period_{0.0, 0.0};
  std::array<int, 2> images_{0, 0};
};

void check(const CoarseGrainingGrid& grid) {
  const auto& a = grid.axes;
  if (a.empty() || a.size() > 2 || (a.size() == 2 && a[0].axis >= a[1].axis))
    throw std::invalid_argument("coarse_grain: one grid axis, or two in increasing order");
}
}  // namespace

CoarseGrainedFields coarse_grain(std::span<const ParticleSample> particles, std::span<const ContactSample> contacts,
                                 const CoarseGrainingGrid& grid) {
  check(grid);
  const GaussianKernel kernel(grid);
  const std::size_t dims = grid.axes.size(), nodes = grid.nodes();
  // The grid-direction components of a 3-vector.
  const auto in_grid = [&](const Vec3& v) {
    GridVector g{0.0, 0.0};
    for (std::size_t a = 0; a < dims; ++a) g[a] = v[grid.axes[a].axis];
    return g;
  };
  CoarseGrainedFields f;
  f.position.assign(nodes, Eigen::Vector3d::Zero());
  f.density.assign(nodes, 0.0);
  f.momentum_density.assign(nodes, Eigen::Vector3d::Zero());
  f.velocity.assign(nodes, Eigen::Vector3d::Zero());
  f.kinetic_stress.assign(nodes, Eigen::Matrix3d::Zero());
  f.contact_stress.assign(nodes, Eigen::Matrix3d::Zero());
  for (std::size_t k = 0; k < nodes; ++k) {
    GridVector node{0.0, 0.0};
    for (std::size_t a = 0, rest = k; a < dims; rest /= grid.axes[a].points, ++a) {
      const GridAxis& axis = grid.axes[a];
      node[a] = axis.lower + (double(rest % axis.points) + 0.5) * axis.spacing();
      f.position[k](axis.axis) = node[a];
    }
    const auto from = [&](const Vec3& x) {
      const GridVector g = in_grid(x);
      return GridVector{node[0] - g[0], node[1] - g[1]};
    };
    Eigen::Matrix3d momentum_flux = Eigen::Matrix3d::Zero();  // sum m v v phi
    for (const ParticleSample& p : particles) {
      const double phi = kernel.value(from(p.position));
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
        f.contact_stress[k] += kernel.along_branch(from(particles[c.j].position), in_grid(c.branch)) *
                               (to_eigen(c.force) * to_eigen(c.branch).transpose());
  }
  return f;
}

}  // namespace bagnold::homogenization
