#pragma once
// Fixed particles (a chute's rough base, a hopper's roughened wall): immovable spheres that take
// part in contacts like any other. They are marked by infinite mass and moment of inertia, which
// needs no flag the re-sorting of particles could lose:
//  * velocity-Verlet kicks them by F / m = 0, so they keep their (zero) velocity and never move;
//  * the contact law sees the reduced mass m* = m_other (contact/effective_mass.h), which is the
//    right limit for an impact on an immovable body;
//  * body forces skip them (m g would be infinite), and so does the wall-contact loop.
// Two fixed particles must not overlap: an infinite reduced mass times a zero approach speed in the
// dashpot is NaN. The helpers that build bases guarantee it.
#include <cmath>
#include <limits>

#include "bagnold/dem/particles.h"

namespace bagnold::dem {

inline void fix_particle(ParticleStore& p, std::size_t i) {
  p.mass[i] = std::numeric_limits<double>::infinity();
  p.inertia[i] = std::numeric_limits<double>::infinity();
  p.velocity[i] = {};
  p.angular_velocity[i] = {};
}

inline bool is_fixed(const ParticleStore& p, std::size_t i) { return std::isinf(p.mass[i]); }

}  // namespace bagnold::dem
