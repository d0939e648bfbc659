#pragma once
// Spatial ordering of particles: the order of the cells of a cell list (y slowest, then z, then x),
// particles in a cell kept in their previous relative order. Neighbours then sit close together in
// memory, and a contiguous block of particles (ThreadBlocks) is a slab normal to y, the gradient
// direction of the shear, which particles cross only by slow diffusion, so the order stays good
// between the neighbour-list rebuilds that renew it.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "bagnold/dem/lees_edwards_box.h"
#include "bagnold/dem/neighbor_list.h"
#include "bagnold/dem/particles.h"
#include "bagnold/dem/vec3.h"

namespace bagnold::dem {

// order[k] = index of the particle that goes to position k, for cells of width >= cell_width in a
// box of the given lengths (positions inside the box).
std::vector<std::uint32_t> cell_order(const ParticleStore& particles, const Vec3& box_lengths, double cell_width);

// new_index[order[k]] = k.
std::vector<std::uint32_t> inverse_permutation(const std::vector<std::uint32_t>& order);

// A neighbour-list rebuild in spatial order, shared by every particle kind: reorder(order) puts
// the particles (p, and whatever columns follow them) in cell order, the list's pair histories are
// renumbered to match, and the list is built afresh. With spatial = false, the build alone.
template <class Reorder>
void rebuild_in_spatial_order(NeighborList& list, const ParticleStore& p, const LeesEdwardsBox& box, bool spatial,
                              Reorder&& reorder) {
  if (spatial && !p.radius.empty()) {
    const double r_max = *std::max_element(p.radius.begin(), p.radius.end());
    const std::vector<std::uint32_t> order = cell_order(p, box.lengths(), 2.0 * r_max + list.skin());
    reorder(order);
    if (list.rows() == p.size() && list.builds() > 0) list.renumber(inverse_permutation(order));
  }
  list.build(p, box);
}

}  // namespace bagnold::dem
