#include "bagnold/homogenization/velocity_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bagnold::homogenization {

VelocityProfile velocity_profile(std::span<const ParticleSample> particles, double y_min, double y_max,
                                 std::size_t bins, double banding_threshold) {
  const double width = (y_max - y_min) / double(bins);
  VelocityProfile profile;
  profile.y.assign(bins, 0.0);
  profile.mean_velocity_x.assign(bins, 0.0);
  profile.particle_count.assign(bins, 0.0);
  std::vector<double> mass(bins, 0.0);
  for (const ParticleSample& p : particles) {
    if (p.position.y < y_min || p.position.y >= y_max) continue;
    const std::size_t k = std::min(std::size_t((p.position.y - y_min) / width), bins - 1);
    profile.y[k] += p.mass * p.position.y;
    profile.mean_velocity_x[k] += p.mass * p.velocity.x;
    mass[k] += p.mass;
    profile.particle_count[k] += 1.0;
  }
  for (std::size_t k = 0; k < bins; ++k)
    if (mass[k] == 0.0) {
      profile.y[k] = y_min + (double(k) + 0.5) * width;
    } else {
      profile.y[k] /= mass[k];
      profile.mean_velocity_x[k] /= mass[k];
    }
  fit_velocity_profile(profile, y_min, y_max, banding_threshold);
  return profile;
}

void fit_velocity_profile(VelocityProfile& profile, double y_min, double y_max, double banding_threshold) {
  // Count-weighted least squares of v = a + b (y - y_centre).
  const double y_centre = 0.5 * (y_min + y_max);
  double n = 0, sy = 0, sv = 0, syy = 0, syv = 0;
  std::size_t occupied = 0;
  for (std::size_t k = 0; k < profile.y.size(); ++k) {
    const double w = profile.particle_count[k], y = profile.y[k] - y_centre, v = profile.mean_velocity_x[k];
    if (w == 0.0) continue;
    n += w;
    sy += w * y;
    sv += w * v;
    syy += w * y * y;
    syv += w * y * v;
    ++occupied;
  }
  if (occupied < 2) throw std::invalid_argument("velocity_profile: fewer than two occupied bins");
  profile.fitted_shear_rate = (n * syv - sy * sv) / (n * syy - sy * sy);
  profile.fitted_velocity_at_centre = (sv - profile.fitted_shear_rate * sy) / n;
  double deviation = 0.0;
  for (std::size_t k = 0; k < profile.y.size(); ++k)
    if (profile.particle_count[k] > 0.0) {
      const double line = profile.fitted_velocity_at_centre + profile.fitted_shear_rate * (profile.y[k] - y_centre);
      deviation = std::max(deviation, std::abs(profile.mean_velocity_x[k] - line));
    }
  profile.relative_deviation = deviation / std::abs(profile.fitted_shear_rate * (y_max - y_min));
  profile.shear_banded = profile.relative_deviation > banding_threshold;
}

}  // namespace bagnold::homogenization
