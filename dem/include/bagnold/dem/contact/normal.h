#pragma once
// Normal elastic sub-models. Each returns the elastic force and the stiffness S_n = dF/d(delta).
#include <cmath>

#include "bagnold/dem/contact/geometry.h"

namespace bagnold::dem::contact {

// Linear spring F = k delta (Cundall & Strack 1979).
struct HookeNormal {
  static constexpr const char* name = "linear";
  static constexpr int history_size = 0;
  double stiffness;  // k_n, N/m

  NormalResponse evaluate(const ContactGeometry& g) const { return {stiffness * g.overlap, stiffness}; }
};

// Hertz: F = (4/3) E* sqrt(R*) delta^(3/2) = (4/3) E* a delta with contact radius a = sqrt(R* delta);
// S_n = 2 E* a. E* = E / (2 (1 - nu^2)) for two bodies of one material.
struct HertzNormal {
  static constexpr const char* name = "hertz";
  static constexpr int history_size = 0;
  double effective_modulus;  // E*, Pa

  NormalResponse evaluate(const ContactGeometry& g) const {
    const double a = std::sqrt(g.r_eff * g.overlap);
    return {(4.0 / 3.0) * effective_modulus * a * g.overlap, 2.0 * effective_modulus * a};
  }
};

}  // namespace bagnold::dem::contact
