#pragma once
// A rigid packing of 200 bodies at nu = 0.3 whose bodies move at random, for the pair-loop tests that
// follow a sheared gas: velocities uniform in [-speed, speed]^3, angular velocities in
// [-speed/d, speed/d]^3 (d the size scale).
#include <cstdint>

#include "bagnold/dem/random.h"
#include "bagnold/dem/rigid/rigid_packing.h"

namespace bagnold::test {

template <class Shape>
dem::RigidPacking moving_rigid_gas(const Shape& shape, double density, double d, double speed,
                                   std::uint64_t packing_seed, std::uint64_t velocity_seed) {
  dem::RigidPackingRequest q;
  q.number = 200;
  q.density = density;
  q.solid_fraction = 0.3;
  q.seed = packing_seed;
  dem::RigidPacking p = dem::generate_rigid_packing(shape, q);
  dem::Random rng(velocity_seed);
  for (std::size_t k = 0; k < p.bodies.size(); ++k) {
    p.bodies.bodies.velocity[k] = speed * dem::Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    p.bodies.set_angular_velocity(k, (speed / d) * dem::Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
  }
  return p;
}

}  // namespace bagnold::test
