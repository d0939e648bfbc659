#pragma once
// Random unit vectors uniform on the sphere (a normalised 3D Gaussian), for tests of orientation
// statistics against their isotropic closed forms.
#include <random>

#include "bagnold/dem/vec3.h"

namespace bagnold::test {

inline dem::Vec3 isotropic_direction(std::mt19937_64& generator) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  const dem::Vec3 g{gauss(generator), gauss(generator), gauss(generator)};
  return (1.0 / dem::norm(g)) * g;
}

}  // namespace bagnold::test
