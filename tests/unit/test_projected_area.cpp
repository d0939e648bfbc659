// Shadows of cylinders, spherocylinders and spheres in known orientations, and Cauchy's formula for
// the isotropic average.
#include "bagnold/homogenization/projected_area.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace bagnold::homogenization {
namespace {

constexpr double pi = std::numbers::pi;

ParticleSample body(ShapeKind shape, double length, double diameter, const Vec3& axis) {
  ParticleSample p;
  p.shape = shape;
  p.length = length;
  p.diameter = diameter;
  p.axis = axis;
  return p;
}

// Axis in the flow-gradient plane at theta to the flow direction x.
Vec3 tilted(double theta) { return {std::cos(theta), std::sin(theta), 0.0}; }

TEST(ProjectedArea, CylinderInKnownOrientations) {
  const double r = 0.5, length = 3.0;
  const Vec3 x{1, 0, 0};
  EXPECT_NEAR(projected_area(body(ShapeKind::cylinder, length, 2 * r, x), x), pi * r * r, 1e-15);  // end on
  EXPECT_NEAR(projected_area(body(ShapeKind::cylinder, length, 2 * r, {0, 0, 1}), x), 2 * r * length, 1e-15);
  const double theta = pi / 3;  // end ellipse pi r^2 / 2 plus side 2 r L sqrt(3)/2
  EXPECT_NEAR(projected_area(body(ShapeKind::cylinder, length, 2 * r, tilted(theta)), x),
              0.5 * pi * r * r + std::sqrt(3.0) * r * length, 1e-14);
  // An axis pointing against the flow casts the same shadow.
  EXPECT_NEAR(projected_area(body(ShapeKind::cylinder, length, 2 * r, tilted(theta + pi)), x),
              0.5 * pi * r * r + std::sqrt(3.0) * r * length, 1e-14);
}

TEST(ProjectedArea, SpherocylinderAndSphereInKnownOrientations) {
  const double r = 0.5, length = 3.0, cylinder = length - 2 * r;
  const Vec3 x{1, 0, 0};
  EXPECT_NEAR(projected_area(body(ShapeKind::spherocylinder, length, 2 * r, x), x), pi * r * r, 1e-15);
  EXPECT_NEAR(projected_area(body(ShapeKind::spherocylinder, length, 2 * r, tilted(pi / 6)), x),
              pi * r * r + r * cylinder, 1e-14);  // sin 30 deg = 1/2
  EXPECT_NEAR(projected_area(body(ShapeKind::sphere, 2 * r, 2 * r, tilted(0.7)), x), pi * r * r, 1e-15);
}

TEST(ProjectedArea, EqualVolumeDiameters) {
  // Cylinder d = 1, L = 2: V = pi/2 = pi d_v^3 / 6, d_v = 3^(1/3).
  EXPECT_NEAR(equal_volume_diameter(body(ShapeKind::cylinder, 2.0, 1.0, {1, 0, 0})), std::cbrt(3.0), 1e-14);
  // Spherocylinder d = 1, L = 2 end to end: V = pi/4 + pi/6 = 5 pi / 12, d_v = (5/2)^(1/3).
  EXPECT_NEAR(equal_volume_diameter(body(ShapeKind::spherocylinder, 2.0, 1.0, {1, 0, 0})), std::cbrt(2.5), 1e-14);
  EXPECT_NEAR(equal_volume_diameter(body(ShapeKind::sphere, 1.0, 1.0, {1, 0, 0})), 1.0, 1e-15);
}

TEST(EffectiveProjectedArea, AlignedCylindersAcrossAndAlongTheFlow) {
  const double length = 2.0, d_v = std::cbrt(3.0);  // d = 1
  const std::vector<ParticleSample> along(3, body(ShapeKind::cylinder, length, 1.0, {1, 0, 0}));
  const std::vector<ParticleSample> across(3, body(ShapeKind::cylinder, length, 1.0, {0, 1, 0}));
  EXPECT_NEAR(effective_projected_area(along), (pi / 4) / (pi * d_v * d_v / 4), 1e-14);
  EXPECT_NEAR(effective_projected_area(across), length / (pi * d_v * d_v / 4), 1e-14);
}

// Isotropic axes sampled by the midpoint rule in mu = cos theta, uniform on [0, 1] for an isotropic
// distribution (the azimuth does not change the shadow). The integrand has a square-root kink at
// mu = 1, so the rule converges like K^-1.5: measured 3e-9 relative for K = 1e5.
std::vector<ParticleSample> isotropic_quadrature(ShapeKind shape, double length, double diameter, int k_points) {
  std::vector<ParticleSample> particles;
  for (int k = 0; k < k_points; ++k) {
    const double mu = (k + 0.5) / k_points;
    particles.push_back(body(shape, length, diameter, {mu, std::sqrt(1 - mu * mu), 0.0}));
  }
  return particles;
}

TEST(EffectiveProjectedArea, IsotropicAverageIsCauchysQuarterSurface) {
  const double d = 1.0, r = 0.5, length = 4.0;
  // A_eff = (S/4) / (pi d_v^2 / 4) = S / (pi d_v^2).
  const double cylinder_surface = 2 * pi * r * r + 2 * pi * r * length;
  const double cylinder_d_v = equal_volume_diameter(body(ShapeKind::cylinder, length, d, {1, 0, 0}));
  EXPECT_NEAR(effective_projected_area(isotropic_quadrature(ShapeKind::cylinder, length, d, 100000)),
              cylinder_surface / (pi * cylinder_d_v * cylinder_d_v), 1e-7);
  const double spherocylinder_surface = 4 * pi * r * r + 2 * pi * r * (length - d);
  const double spherocylinder_d_v = equal_volume_diameter(body(ShapeKind::spherocylinder, length, d, {1, 0, 0}));
  EXPECT_NEAR(effective_projected_area(isotropic_quadrature(ShapeKind::spherocylinder, length, d, 100000)),
              spherocylinder_surface / (pi * spherocylinder_d_v * spherocylinder_d_v), 1e-7);
}

}  // namespace
}  // namespace bagnold::homogenization
