#pragma once
// A rough base for chutes: one disordered layer of fixed spheres (fixed_particles.h), as in Silbert
// et al. (2001, Phys. Rev. E 64:051302), whose base is a random layer of immobile grains.
//
// Built by random sequential addition of spheres with centres in the slab y in
// [height, height + thickness], periodic in x and z with the box's periods, until saturation (many
// failed attempts in a row). Saturation leaves no hole that could take another sphere of the slab,
// so a flowing sphere of the same diameter cannot fall through, and the spheres never overlap one
// another (two fixed spheres may not overlap: fixed_particles.h). Their heights scattered over the
// slab make the surface bumpy on the grain scale, which is what makes the base rough.
#include <cstdint>

#include "bagnold/dem/particles.h"

namespace bagnold::dem {

struct RoughBaseRequest {
  double length_x = 0.02, length_z = 0.02;  // periods of the box, m
  double diameter = 1e-3;                   // m
  double density = 2500;                    // kg/m^3 (for the record; fixed spheres have infinite mass)
  double height = 0.5e-3;                   // lowest centre height, m
  double thickness = 0.5e-3;                // spread of the centre heights, m
  std::uint32_t type = 1;                   // particle type of the base
  std::uint64_t seed = 1;
};

// Appends the base's fixed spheres to p and returns how many were added. Throws
// std::invalid_argument for periods shorter than two diameters.
std::size_t add_rough_base(ParticleStore& p, const RoughBaseRequest& request);

}  // namespace bagnold::dem
