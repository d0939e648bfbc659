#pragma once
// Spatial ordering of particles: the order of the cells of a cell list (y slowest, then z, then x),
// particles in a cell kept in their previous relative order. Neighbours then sit close together in
// memory, and a contiguous block of particles (ThreadBlocks) is a slab normal to y, the gradient
// direction of the shear, which particles cross only by slow diffusion, so the order stays good
// between the neighbour-list rebuilds that renew it.
#include <cstdint>
#include <vector>

#include "bagnold/dem/particles.h"
#include "bagnold/dem/vec3.h"

namespace bagnold::dem {

// order[k] = index of the particle that goes to position k, for cells of width >= cell_width in a
// box of the given lengths (positions inside the box).
std::vector<std::uint32_t> cell_order(const ParticleStore& particles, const Vec3& box_lengths, double cell_width);

// new_index[order[k]] = k.
std::vector<std::uint32_t> inverse_permutation(const std::vector<std::uint32_t>& order);

}  // namespace bagnold::dem
