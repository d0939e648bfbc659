#pragma once
// A random granular gas in a periodic box, for conservation and neighbour-list tests.
#include "bagnold/dem/packing.h"
#include "bagnold/dem/random.h"

namespace bagnold::test {

inline dem::Packing random_gas(std::size_t n, double nu, double diameter, double speed, std::uint64_t seed) {
  dem::PackingRequest q;
  q.number = n;
  q.diameter = diameter;
  q.solid_fraction = nu;
  q.seed = seed;
  dem::Packing p = dem::generate_packing(q);
  dem::Random rng(seed + 17);
  dem::Vec3 mean{};
  for (auto& v : p.particles.velocity) {
    v = speed * dem::Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    mean += v;
  }
  for (auto& v : p.particles.velocity) v -= (1.0 / double(n)) * mean;
  return p;
}

}  // namespace bagnold::test
