#pragma once
// Angles in the flow-gradient (x-y) plane of directions that have no sign (axes, contact normals):
// such an angle is defined modulo a half turn.
#include <cmath>
#include <numbers>

namespace bagnold::homogenization {

// The representative of an angle modulo pi in [-pi/2, pi/2).
inline double fold_half_turn(double angle) {
  constexpr double pi = std::numbers::pi;
  return angle - pi * std::floor((angle + 0.5 * pi) / pi);
}

}  // namespace bagnold::homogenization
