// A short DEM chute (seconds): spheres on a rough base inclined at 26 degrees, from rest. Whatever
// the approach to the steady state, gravity drives the layer against a base that does not move, so
// the mean velocity must increase with height through the layer; the base and the lid must hold,
// and no overlap may exceed Hertz's at the fastest possible impact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bagnold/dem/time_step.h"
#include "dem_chute.h"

namespace {

using namespace bagnold::app;

TEST(DemChute, VelocityIncreasesWithHeightThroughTheLayer) {
  DemChuteSettings s;
  s.material.young_modulus = 5e6;  // soft grains keep the run short
  s.material.restitution = 0.88;
  s.material.friction = 0.5;
  s.inclination = 26.0 * std::numbers::pi / 180.0;
  s.depth = 6.0;
  s.length = s.width = 6.0;
  s.time_step_factor = 0.05;
  s.settle_time = 5.0;
  s.flow_time = 30.0;
  s.average_time = 10.0;
  s.sample_interval = 0.5;
  const DemChuteResult r = run_dem_chute(s);
  // No impact is faster than the free fall from the lid, the speed the time step was chosen for.
  const double m = s.material.density * std::numbers::pi / 6.0 * std::pow(s.diameter, 3);
  const double e_star = bagnold::dem::contact::effective_modulus(s.material);
  EXPECT_LT(r.max_overlap,
            bagnold::dem::hertz_max_overlap(0.5 * m, 0.25 * s.diameter, e_star, r.impact_speed_scale) / s.diameter);
  ASSERT_GE(r.bin_velocity_x.size(), 4u);
  // Bins inside the layer: at least half as full as the fullest (the free surface thins out above).
  const double fullest = *std::max_element(r.bin_particles.begin(), r.bin_particles.end());
  std::vector<double> u;
  for (std::size_t b = 0; b < r.bin_velocity_x.size(); ++b)
    if (r.bin_particles[b] >= 0.5 * fullest) u.push_back(r.bin_velocity_x[b]);
  ASSERT_GE(u.size(), 4u);
  EXPECT_GT(u.front(), 0.0);
  for (std::size_t k = 1; k < u.size(); ++k) EXPECT_GT(u[k], u[k - 1]) << "bin " << k;
  // Nothing went below the base or above the lid: beyond four kernel widths no solid is left.
  const double tail = 4 * s.kernel_width * s.diameter;
  for (std::size_t k = 0; k < r.height.size(); ++k) {
    if (r.height[k] > r.lid_height + tail || r.height[k] < -s.diameter - tail) {
      EXPECT_LT(r.solid_fraction[k], 1e-3) << "height " << r.height[k];
    }
  }
}

}  // namespace
