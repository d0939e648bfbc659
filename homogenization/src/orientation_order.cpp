#include "bagnold/homogenization/orientation_order.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "bagnold/homogenization/flow_plane_angle.h"

namespace bagnold::homogenization {

OrientationOrder orientation_order(std::span<const ParticleSample> particles) {
  if (particles.empty()) throw std::invalid_argument("orientation_order: no particles");
  OrientationOrder order;
  for (const ParticleSample& p : particles) {
    const Eigen::Vector3d u = to_eigen(p.axis);
    order.order_tensor += 1.5 * u * u.transpose();
  }
  order.order_tensor /= double(particles.size());
  order.order_tensor -= 0.5 * Eigen::Matrix3d::Identity();
  // Eigenvalues come in increasing order: the last is S.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(order.order_tensor);
  order.order_parameter = eigen.eigenvalues()(2);
  order.director = eigen.eigenvectors().col(2);
  order.director_angle = fold_half_turn(std::atan2(order.director.y(), order.director.x()));
  return order;
}

namespace {
template <class AngleOf>
AngleDensity angle_density(std::span<const ParticleSample> particles, std::size_t bins, double lower, double upper,
                           AngleOf angle_of) {
  AngleDensity d{lower, upper, std::vector<double>(bins, 0.0)};
  std::size_t counted = 0;
  for (const ParticleSample& p : particles) {
    const auto angle = angle_of(p.axis);
    if (!angle) continue;
    const auto k = std::size_t((*angle - lower) / d.bin_width());
    d.density[std::min(k, bins - 1)] += 1.0;  // the closed upper end joins the last bin
    ++counted;
  }
  for (double& x : d.density) x /= double(counted) * d.bin_width();
  return d;
}
}  // namespace

AngleDensity flow_plane_angle_density(std::span<const ParticleSample> particles, std::size_t bins) {
  constexpr double pi = std::numbers::pi;
  return angle_density(particles, bins, -0.5 * pi, 0.5 * pi, [](const Vec3& u) -> std::optional<double> {
    if (u.x == 0.0 && u.y == 0.0) return std::nullopt;
    return fold_half_turn(std::atan2(u.y, u.x));
  });
}

AngleDensity flow_polar_angle_density(std::span<const ParticleSample> particles, std::size_t bins) {
  return angle_density(particles, bins, 0.0, 0.5 * std::numbers::pi, [](const Vec3& u) -> std::optional<double> {
    return std::acos(std::min(1.0, std::abs(u.x)));
  });
}

}  // namespace bagnold::homogenization
