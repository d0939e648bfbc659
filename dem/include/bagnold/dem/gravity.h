#pragma once
// Uniform gravity (or any uniform acceleration field) as a body force F = m g on every movable
// particle; fixed particles (infinite mass) are skipped.
#include <cmath>

#include "bagnold/dem/fixed_particles.h"
#include "bagnold/dem/particles.h"

namespace bagnold::dem {

struct Gravity {
  Vec3 acceleration;  // g, m/s^2

  void apply(ParticleStore& p) const {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!is_fixed(p, i)) p.force[i] += p.mass[i] * acceleration;
  }
};

// Gravity of magnitude g on a slope inclined at theta, in the chute frame: x down the slope (flow),
// y normal to the bed (depth, upwards), z across the slope (vorticity):
//   g = g (sin theta, -cos theta, 0).
inline Gravity inclined_gravity(double g, double theta) {
  return {{g * std::sin(theta), -g * std::cos(theta), 0.0}};
}

}  // namespace bagnold::dem
