// Order tensor, order parameter and director of hand-built and isotropic sets of axes.
#include "bagnold/homogenization/orientation_order.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "../support/isotropic_directions.h"

namespace bagnold::homogenization {
namespace {

constexpr double pi = std::numbers::pi;

std::vector<ParticleSample> with_axes(const std::vector<Vec3>& axes) {
  std::vector<ParticleSample> particles(axes.size());
  for (std::size_t k = 0; k < axes.size(); ++k) particles[k].axis = axes[k];
  return particles;
}

std::vector<ParticleSample> isotropic_axes(std::size_t n, std::mt19937_64& generator) {
  std::vector<ParticleSample> particles(n);
  for (ParticleSample& p : particles) p.axis = test::isotropic_direction(generator);
  return particles;
}

TEST(OrientationOrder, AlignedAxesGiveOneAndTheirDirection) {
  // Half the axes point the other way: Q does not see the sign.
  const Vec3 u{0.48, 0.6, 0.64};
  const OrientationOrder order = orientation_order(with_axes({u, -1.0 * u, u, u, -1.0 * u}));
  EXPECT_NEAR(order.order_parameter, 1.0, 1e-14);
  EXPECT_NEAR(std::abs(order.director.dot(to_eigen(u))), 1.0, 1e-14);
  EXPECT_NEAR(order.director_angle, std::atan2(0.6, 0.48), 1e-14);
  EXPECT_NEAR(order.order_tensor.trace(), 0.0, 1e-14);
}

TEST(OrientationOrder, SymmetricSpreadAboutATiltGivesTheTiltAndCosineSquared) {
  // Axes at alpha +- beta in the flow-gradient plane: in the frame of the tilt <u u> =
  // diag(cos^2 beta, sin^2 beta, 0), so S = 3/2 cos^2 beta - 1/2 along the tilt alpha.
  const double alpha = -0.3, beta = 0.4;
  const OrientationOrder order = orientation_order(with_axes(
      {{std::cos(alpha + beta), std::sin(alpha + beta), 0.0}, {std::cos(alpha - beta), std::sin(alpha - beta), 0.0}}));
  EXPECT_NEAR(order.order_parameter, 1.5 * std::cos(beta) * std::cos(beta) - 0.5, 1e-14);
  EXPECT_NEAR(order.director_angle, alpha, 1e-14);
}

TEST(OrientationOrder, DirectorAngleIsFoldedIntoAHalfTurn) {
  // An axis at 120 degrees is the same as one at -60 degrees.
  const OrientationOrder order = orientation_order(with_axes({{std::cos(2 * pi / 3), std::sin(2 * pi / 3), 0.0}}));
  EXPECT_NEAR(order.director_angle, -pi / 3, 1e-14);
}

TEST(OrientationOrder, AxesAlongTwoPerpendicularDirectionsGiveAQuarter) {
  // <u u> = (e_x e_x + e_y e_y)/2: eigenvalues of Q are 1/4, 1/4, -1/2.
  const OrientationOrder order = orientation_order(with_axes({{1, 0, 0}, {0, 1, 0}}));
  EXPECT_NEAR(order.order_parameter, 0.25, 1e-15);
  EXPECT_NEAR(order.director.z(), 0.0, 1e-15);
}

TEST(OrientationOrder, IsotropicAxesGiveOrderShrinkingLikeInverseRootN) {
  // Mean S over 400 snapshots of N isotropic axes, for N = 100, 1000, 10000. The least-squares
  // slope of log <S> against log N must be -1/2: each <S> has a relative standard error of about
  // 2% (measured spread of S: 33-37% / sqrt 400), which makes the slope uncertain by about 0.01;
  // measured sqrt(N) <S> = 0.810, 0.801, 0.811 and slope -0.500.
  std::mt19937_64 generator(2024);
  std::vector<double> log_n, log_s;
  for (std::size_t n : {100, 1000, 10000}) {
    double sum = 0.0;
    for (int snapshot = 0; snapshot < 400; ++snapshot)
      sum += orientation_order(isotropic_axes(n, generator)).order_parameter;
    log_n.push_back(std::log(double(n)));
    log_s.push_back(std::log(sum / 400.0));
  }
  const double mean_x = (log_n[0] + log_n[1] + log_n[2]) / 3, mean_y = (log_s[0] + log_s[1] + log_s[2]) / 3;
  double sxy = 0.0, sxx = 0.0;
  for (int k = 0; k < 3; ++k) {
    sxy += (log_n[k] - mean_x) * (log_s[k] - mean_y);
    sxx += (log_n[k] - mean_x) * (log_n[k] - mean_x);
  }
  EXPECT_NEAR(sxy / sxx, -0.5, 0.04);
  EXPECT_LT(std::exp(log_s[2]), 0.03);  // S ~ 0 for a large isotropic snapshot
}

TEST(OrientationDensity, IsotropicAxesGiveUniformInPlaneAndSinePolarAngles) {
  std::mt19937_64 generator(7);
  const std::size_t n = 200000, bins = 10;
  const std::vector<ParticleSample> particles = isotropic_axes(n, generator);
  const AngleDensity in_plane = flow_plane_angle_density(particles, bins);
  const AngleDensity polar = flow_polar_angle_density(particles, bins);
  for (std::size_t k = 0; k < bins; ++k) {
    // Each bin holds a binomial count: relative standard deviation sqrt((1-p)/(n p)); allow 5.
    const double p_flat = 1.0 / bins;
    EXPECT_NEAR(in_plane.density[k], 1.0 / pi, 5.0 / pi * std::sqrt((1 - p_flat) / (n * p_flat)));
    // Probability of a polar bin [a, b): cos a - cos b.
    const double a = k * polar.bin_width(), b = a + polar.bin_width();
    const double p_polar = std::cos(a) - std::cos(b);
    EXPECT_NEAR(polar.density[k] * polar.bin_width(), p_polar, 5.0 * std::sqrt(p_polar * (1 - p_polar) / n));
  }
}

TEST(OrientationDensity, AxesAlongTheFlowFallInTheFirstBin) {
  const std::vector<ParticleSample> particles = with_axes({{1, 0, 0}, {-1, 0, 0}});
  const AngleDensity polar = flow_polar_angle_density(particles, 4);
  EXPECT_NEAR(polar.density[0] * polar.bin_width(), 1.0, 1e-15);
  const AngleDensity in_plane = flow_plane_angle_density(particles, 4);
  EXPECT_NEAR(in_plane.density[2] * in_plane.bin_width(), 1.0, 1e-15);  // angle 0 opens bin [0, pi/4)
}

}  // namespace
}  // namespace bagnold::homogenization
