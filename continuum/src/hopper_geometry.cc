// The hopper's wedge height (hopper_flow.h), kept apart from the deal.II hopper scene so that parameter
// checking can use it without deal.II.
#include <cmath>
#include <numbers>

#include "bagnold/continuum/hopper_flow.h"

namespace bagnold::continuum {

double hopper_wedge_height(const HopperSettings& s) {
  if (s.half_angle >= 90.0) return 0.0;
  return 0.5 * (s.width - s.orifice_width) / std::tan(s.half_angle * std::numbers::pi / 180.0);
}

}  // namespace bagnold::continuum
