#pragma once
// Coordination number and rattlers. Z = 2 N_c / N counts each contact at both its particles. A
// rattler carries too few contacts to be mechanically stable: fewer than 2 for frictional
// particles, fewer than d + 1 = 4 for frictionless ones in 3D. Removing a rattler removes its
// contacts, which can make a neighbour a rattler, so rattlers are removed until none is left; the
// remaining particles form the load-bearing network. Only contacts count (not bonds or cohesion).
#include <cstddef>
#include <span>

#include "bagnold/homogenization/snapshot.h"

namespace bagnold::homogenization {

inline constexpr std::size_t frictional_rattler_threshold = 2;
inline constexpr std::size_t frictionless_rattler_threshold = 4;

struct Coordination {
  double mean_contacts = 0.0;           // Z = 2 N_c / N over all particles
  double rattler_fraction = 0.0;        // rattlers / N
  double network_mean_contacts = 0.0;   // Z of the load-bearing network, rattlers removed (0 if empty)
};

// Particles with fewer than `rattler_threshold` contacts are rattlers.
Coordination coordination(std::size_t particle_count, std::span<const ContactSample> contacts,
                          std::size_t rattler_threshold);

}  // namespace bagnold::homogenization
