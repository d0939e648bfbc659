#pragma once
// A uniformly random orientation (Shoemake 1992, Graphics Gems III): a unit quaternion from three
// uniforms, for packings and insertions of rigid bodies.
#include <cmath>
#include <numbers>

#include "bagnold/dem/quaternion.h"
#include "bagnold/dem/random.h"

namespace bagnold::dem {

inline Quaternion random_orientation(Random& rng) {
  const double u1 = rng.uniform(), u2 = 2.0 * std::numbers::pi * rng.uniform(), u3 = 2.0 * std::numbers::pi * rng.uniform();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  return {a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3)};
}

}  // namespace bagnold::dem
