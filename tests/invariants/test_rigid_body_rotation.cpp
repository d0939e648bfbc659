// Rigid-body rotation (NO_SQUISH) against closed-form solutions of Euler's equations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <cmath>
#include <numbers>
#include <vector>

#include "bagnold/dem/rigid_body_rotation.h"

namespace bagnold::dem {
namespace {

// The series used for the sub-rotations' half-angles agrees with the library to round-off where it
// is used (|x| <= 0.01), and hands over to it beyond.
TEST(RigidBodyRotation, SmallAngleCosineAndSineMatchTheLibrary) {
  for (int k = -1000; k <= 1000; ++k) {
    const double x = 1.2e-2 * k / 1000.0;
    double c, s;
    detail::small_angle_cos_sin(x, c, s);
    EXPECT_NEAR(c, std::cos(x), 2.3e-16) << x;
    EXPECT_NEAR(s, std::sin(x), 2.3e-16 * std::abs(std::sin(x)) + 1e-300) << x;
  }
}

// Measured accuracies go into the test report (ctest --output-junit / gtest --gtest_output=xml).
std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", value);
  return text;
}

constexpr Vec3 e1{1, 0, 0}, e2{0, 1, 0}, e3{0, 0, 1};

// An asymmetric body I1 < I2 < I3, turned away from the world axes so that no component is trivial.
const PrincipalInertia asymmetric{{1.0, 2.0, 3.0}};
const Quaternion tilted = normalized(Quaternion{0.9, 0.2, -0.3, 0.25});

Vec3 angular_momentum_for(const Quaternion& q, const Vec3& body_omega, const PrincipalInertia& inertia) {
  const Vec3 l_body{inertia.moments.x * body_omega.x, inertia.moments.y * body_omega.y,
                    inertia.moments.z * body_omega.z};
  return rotate(q, l_body);
}

TEST(RigidBodyRotation, TorqueFreeAsymmetricBodyConservesEnergyAndAngularMomentum) {
  Quaternion q = tilted;
  const Vec3 l = angular_momentum_for(q, {0.6, -0.4, 0.8}, asymmetric);
  const double energy0 = rotational_kinetic_energy(q, l, asymmetric);
  const double dt = 1e-3;  // |ω| dt ~ 1e-3
  double max_energy_error = 0.0, max_body_l_error = 0.0;
  for (int step = 0; step < 100000; ++step) {
    rotate_freely(q, l, asymmetric, dt);
    max_energy_error = std::max(max_energy_error, std::abs(rotational_kinetic_energy(q, l, asymmetric) / energy0 - 1.0));
    // |L| seen from the body frame checks that q stays a unit quaternion.
    max_body_l_error = std::max(max_body_l_error, std::abs(norm(rotate_inverse(q, l)) / norm(l) - 1.0));
  }
  RecordProperty("max_relative_energy_error", scientific(max_energy_error));
  RecordProperty("max_relative_body_angular_momentum_error", scientific(max_body_l_error));
  EXPECT_LT(max_energy_error, 1e-6);
  EXPECT_LT(max_body_l_error, 1e-12);
}

// Landau & Lifshitz, Mechanics §37: for I1 < I2 < I3 and L^2 > 2 E I2 the body components are
//   ω2 = A sn(λ t, k),   λ^2 = (I3 - I2)(L^2 - 2 E I1) / (I1 I2 I3),
//   k^2 = (I2 - I1)(2 E I3 - L^2) / ((I3 - I2)(L^2 - 2 E I1)),
// (for L^2 < 2 E I2 swap the indices 1 and 3), so ω2 changes sign every 2 K(k) / λ: the
// intermediate-axis (Dzhanibekov) flip. Started close to axis 2, k is close to 1 and the flip is
// abrupt: ω2 sits near +|ω| for a long time, then turns to -|ω| within a short time.
TEST(RigidBodyRotation, IntermediateAxisFlipsWithTheEllipticFunctionPeriod) {
  const double i1 = asymmetric.moments.x, i2 = asymmetric.moments.y, i3 = asymmetric.moments.z;
  Quaternion q = tilted;
  const Vec3 omega0{0.01, 1.0, 0.02};
  const Vec3 l = angular_momentum_for(q, omega0, asymmetric);
  const double energy = rotational_kinetic_energy(q, l, asymmetric), l2 = norm2(l);
  const bool near_axis3 = l2 > 2.0 * energy * i2;
  const double ia = near_axis3 ? i1 : i3, ib = near_axis3 ? i3 : i1;  // L&L's I1 and I3, swapped if needed
  const double lambda = std::sqrt((ib - i2) * (l2 - 2.0 * energy * ia) / (i1 * i2 * i3));
  const double k = std::sqrt((i2 - ia) * (2.0 * energy * ib - l2) / ((ib - i2) * (l2 - 2.0 * energy * ia)));
  const double flip_interval = 2.0 * std::comp_ellint_1(k) / lambda;

  const double dt = 1e-3;
  std::vector<double> sign_changes;
  double previous = body_angular_velocity(q, l, asymmetric).y;
  double min_axis_alignment = 1.0;  // e2 (world) . L / |L|
  for (int step = 1; step <= 200000; ++step) {
    rotate_freely(q, l, asymmetric, dt);
    const double omega2 = body_angular_velocity(q, l, asymmetric).y;
    if ((omega2 < 0) != (previous < 0)) sign_changes.push_back(dt * (step - omega2 / (omega2 - previous)));
    min_axis_alignment = std::min(min_axis_alignment, dot(rotate(q, e2), l) / std::sqrt(l2));
    previous = omega2;
  }
  ASSERT_GE(sign_changes.size(), 3u);
  EXPECT_LT(min_axis_alignment, -0.99);  // the intermediate axis really turns over
  double worst = 0.0;
  for (std::size_t n = 1; n < sign_changes.size(); ++n)
    worst = std::max(worst, std::abs((sign_changes[n] - sign_changes[n - 1]) / flip_interval - 1.0));
  RecordProperty("flip_interval", scientific(flip_interval));
  RecordProperty("worst_relative_interval_error", scientific(worst));
  EXPECT_LT(worst, 1e-5);
}

// Spin about a principal axis is a steady solution; about the axes of largest and smallest inertia
// it is stable, so it stays put for any length of run.
TEST(RigidBodyRotation, RotationAboutStablePrincipalAxesStaysPut) {
  for (const Vec3& axis : {e1, e3}) {
    Quaternion q = tilted;
    const Vec3 l = angular_momentum_for(q, 1.5 * axis, asymmetric);
    const Vec3 axis_world0 = rotate(q, axis);
    double max_drift = 0.0;
    for (int step = 0; step < 100000; ++step) {
      rotate_freely(q, l, asymmetric, 1e-3);
      max_drift = std::max(max_drift, norm(rotate(q, axis) - axis_world0));
    }
    EXPECT_LT(max_drift, 1e-12);
  }
}

// About the intermediate axis the steady spin is unstable: round-off grows like exp(σ t),
// σ = ω sqrt((I2 - I1)(I3 - I2) / (I1 I3)) = 0.58 ω here, so it stays put only while 1e-16 e^{σt}
// is small; over σ t = 9 the drift must stay below 1e-10.
TEST(RigidBodyRotation, RotationAboutTheIntermediateAxisStaysPutUntilRoundOffGrows) {
  Quaternion q = tilted;
  const Vec3 l = angular_momentum_for(q, 1.5 * e2, asymmetric);
  const Vec3 axis_world0 = rotate(q, e2);
  for (int step = 0; step < 10000; ++step) rotate_freely(q, l, asymmetric, 1e-3);
  EXPECT_LT(norm(rotate(q, e2) - axis_world0), 1e-10);
}

// Axisymmetric top (I1 = I2): the symmetry axis precesses about the fixed L at the rate |L| / I1
// (L&L §33), keeping a constant angle to L, and spins about itself at Ω = L3 (1/I3 - 1/I1).
// rotate_freely takes the exact solution for this case, so the error is round-off at any time
// step, also at steps far too coarse for the splitting (0.1 rad per step here), and the whole
// orientation, not only the axis, matches the closed form.
double symmetric_top_orientation_error(double dt, double duration) {
  const PrincipalInertia top{{1.0, 1.0, 2.5}};
  Quaternion q = tilted;
  const Vec3 l = angular_momentum_for(q, {0.7, 0.0, 1.1}, top);
  const Vec3 l_hat = (1.0 / norm(l)) * l;
  const double spin = dot(l, rotate(q, e3)) * (1.0 / top.moments.z - 1.0 / top.moments.x);
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int step = 0; step < steps; ++step) rotate_freely(q, l, top, dt);
  const Quaternion expected = quaternion_from_axis_angle(l_hat, norm(l) / top.moments.x * duration) * tilted *
                              quaternion_from_axis_angle(e3, spin * duration);
  const Quaternion d = dot(q, expected) < 0.0 ? q + expected : q + (-1.0) * expected;  // q and -q: one orientation
  return std::sqrt(dot(d, d));
}

TEST(RigidBodyRotation, SymmetricTopFollowsTheClosedFormToRoundOffAtAnyTimeStep) {
  const double fine = symmetric_top_orientation_error(1e-3, 20.0), coarse = symmetric_top_orientation_error(0.1, 20.0);
  RecordProperty("orientation_error_dt_1e-3", scientific(fine));
  RecordProperty("orientation_error_dt_0.1", scientific(coarse));
  EXPECT_LT(fine, 1e-12);
  EXPECT_LT(coarse, 1e-12);
}

// A constant torque along a principal axis, from rest: L = T t, the body turns about that axis by
// θ = T t^2 / (2 I). The kick-rotate-kick step is exact for this quadratic motion.
TEST(RigidBodyRotation, ConstantTorqueAboutAPrincipalAxisGivesTheQuadraticAngle) {
  Quaternion q = tilted;
  const Vec3 axis_world = rotate(q, e3);
  const Vec3 torque = 0.2 * axis_world;
  Vec3 l{};
  const double dt = 1e-3;
  const int steps = 50000;
  for (int step = 0; step < steps; ++step) {
    l += (0.5 * dt) * torque;
    rotate_freely(q, l, asymmetric, dt);
    l += (0.5 * dt) * torque;
  }
  const double t = dt * steps;
  const double angle = 0.2 * t * t / (2.0 * asymmetric.moments.z);
  const Quaternion expected = quaternion_from_axis_angle(axis_world, angle) * tilted;
  EXPECT_NEAR(std::abs(dot(q, expected)), 1.0, 1e-12);
  const Vec3 omega_expected = (0.2 * t / asymmetric.moments.z) * axis_world;
  EXPECT_LT(norm(world_angular_velocity(q, l, asymmetric) - omega_expected) / norm(omega_expected), 1e-11);
}

}  // namespace
}  // namespace bagnold::dem
