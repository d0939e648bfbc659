#include "bagnold/dem/velocity_verlet.h"

#include <algorithm>

#include "bagnold/dem/block_chunks.h"

namespace bagnold::dem {

void velocity_verlet_first_half(ParticleStore& p, const LeesEdwardsBox& box, NeighborList& list, double dt,
                                const ThreadBlocks& blocks) {
  require_blocks_cover(blocks, p.size());
  Vec3* u = list.nonaffine_displacement().data();
  std::vector<double> thread_max_u2(std::size_t(blocks.count()), 0.0);  // a max: exact in any order
  BlockChunks chunks(blocks, 512);
  for_each_block(blocks, [&](int b) {
    double max_u2 = 0.0;  // in a register: the threads' entries of thread_max_u2 share a cache line
    chunks.run(b, [&](std::size_t first, std::size_t last) {
      for (std::size_t i = first; i < last; ++i) max_u2 = std::max(max_u2, first_half_kick_and_drift(p, u, box, dt, i));
    });
    double& m = thread_max_u2[std::size_t(omp_get_thread_num())];
    m = std::max(m, max_u2);
  });
  list.set_max_displacement_squared(*std::max_element(thread_max_u2.begin(), thread_max_u2.end()));
}

void velocity_verlet_second_half(ParticleStore& p, double dt, const ThreadBlocks& blocks) {
  require_blocks_cover(blocks, p.size());
  BlockChunks chunks(blocks, 512);
  for_each_block(blocks, [&](int b) {
    chunks.run(b, [&](std::size_t first, std::size_t last) { second_half_kick(p, dt, first, last); });
  });
}

}  // namespace bagnold::dem
