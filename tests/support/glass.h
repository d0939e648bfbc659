#pragma once
// The glass-bead material of the contact tests (E = 8.7 GPa, nu = 0.3), with a chosen restitution
// and friction.
#include "bagnold/dem/contact/presets.h"

namespace bagnold::test {

inline dem::contact::Material glass(double restitution, double friction, double density = 2500.0) {
  dem::contact::Material mat;
  mat.young_modulus = 8.7e9;
  mat.poisson_ratio = 0.3;
  mat.restitution = restitution;
  mat.friction = friction;
  mat.density = density;
  return mat;
}

}  // namespace bagnold::test
