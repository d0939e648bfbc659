#include "bagnold/dem/velocity_verlet.h"

#include <algorithm>

#include "bagnold/dem/block_chunks.h"

namespace bagnold::dem {

void velocity_verlet_first_half(ParticleStore& p, const LeesEdwardsBox& box, NeighborList& list, double dt,
                                const ThreadBlocks& blocks) {
  require_blocks_cover(blocks, p.size());
  Vec3* u = list.nonaffine_displacement().data();
  // Per block, over the chunks its thread ran (its own and any it took over): a max, exact in any order.
  std::vector<double> block_max_u2(std::size_t(blocks.count()), 0.0);
  BlockChunks chunks(blocks);
  for_each_block(blocks, [&](int b) {
    double max_u2 = 0.0;
    chunks.run(b, [&](std::size_t first, std::size_t last) {
      for (std::size_t i = first; i < last; ++i) max_u2 = std::max(max_u2, first_half_kick_and_drift(p, u, box, dt, i));
    });
    block_max_u2[std::size_t(b)] = max_u2;
  });
  list.set_max_displacement_squared(*std::max_element(block_max_u2.begin(), block_max_u2.end()));
}

void velocity_verlet_second_half(ParticleStore& p, double dt, const ThreadBlocks& blocks) {
  require_blocks_cover(blocks, p.size());
  BlockChunks chunks(blocks);
  for_each_block(blocks, [&](int b) {
    chunks.run(b, [&](std::size_t first, std::size_t last) { second_half_kick(p, dt, first, last); });
  });
}

}  // namespace bagnold::dem
