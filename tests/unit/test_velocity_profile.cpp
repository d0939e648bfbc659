// Velocity profiles of homogeneous and banded shear.
#include "bagnold/homogenization/velocity_profile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace bagnold::homogenization {
namespace {

// n particles uniform in y on [0, 1) moving with v_x = profile(y) plus Gaussian noise of deviation
// `noise`.
template <class Profile>
std::vector<ParticleSample> flowing(std::size_t n, Profile profile, double noise, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, noise);
  std::vector<ParticleSample> particles(n);
  for (ParticleSample& p : particles) {
    p.mass = 2.0;
    p.position = {uniform(generator), uniform(generator), uniform(generator)};
    p.velocity = {profile(p.position.y) + (noise > 0 ? gauss(generator) : 0.0), 0.0, 0.0};
  }
  return particles;
}

TEST(VelocityProfile, LinearShearIsFittedExactly) {
  const auto shear = [](double y) { return 3.0 * (y - 0.25); };
  const VelocityProfile v = velocity_profile(flowing(5000, shear, 0.0, 1), 0.0, 1.0, 10, 0.05);
  EXPECT_NEAR(v.fitted_shear_rate, 3.0, 1e-12);
  EXPECT_NEAR(v.fitted_velocity_at_centre, 0.75, 1e-12);
  // The point (mean height, mean v_x) of each bin lies on the line.
  EXPECT_LT(v.relative_deviation, 1e-12);
  EXPECT_FALSE(v.shear_banded);
}

TEST(VelocityProfile, NoisyLinearShearIsNotBanded) {
  // 2e4 particles with v_x noise 0.1: the slope has a standard error of 0.1 / sqrt(2e4 / 12) =
  // 0.0024, and a bin of 2000 particles a mean within 0.1 / sqrt(2000) = 0.0022 (0.2% of the
  // velocity difference 1 across the cell). A threshold of 2% is 9 of these.
  const VelocityProfile v = velocity_profile(flowing(20000, [](double y) { return y - 0.5; }, 0.1, 2), 0.0, 1.0, 10, 0.02);
  EXPECT_NEAR(v.fitted_shear_rate, 1.0, 5 * 0.0024);
  EXPECT_FALSE(v.shear_banded);
}

TEST(VelocityProfile, ShearLocalisedInAThinLayerIsBanded) {
  // All the velocity difference across the middle fifth: the profile is an S, far from any line.
  const auto band = [](double y) { return std::clamp((y - 0.4) / 0.2, 0.0, 1.0); };
  const VelocityProfile v = velocity_profile(flowing(20000, band, 0.1, 3), 0.0, 1.0, 10, 0.02);
  EXPECT_TRUE(v.shear_banded);
  EXPECT_GT(v.relative_deviation, 0.1);
}

}  // namespace
}  // namespace bagnold::homogenization
