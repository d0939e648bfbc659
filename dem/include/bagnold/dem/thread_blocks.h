#pragma once
// The split of the particles into contiguous blocks, one per thread, for the loops of a step
// (half-kicks, drift, the rows of the pair loop). Because the particles are kept in spatial order
// (spatial_order.h), a block is a slab of the box: a thread then reads and writes mostly its own
// particles, and the data stay in its core's cache from one loop to the next. With blocks that
// changed from loop to loop, every step would move most cache lines between the cores. The pair
// loop balances its blocks by pair count and the per-particle loops by particle count (a half list
// stores each pair in its lower row, so the last block of rows holds more particles: 10% at N = 10k): the two
// partitions differ only near the slabs' boundaries.
#include <omp.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace bagnold::dem {

struct ThreadBlocks {
  std::vector<std::uint32_t> begin{0, 0};  // block b holds particles [begin[b], begin[b + 1])

  int count() const { return int(begin.size()) - 1; }
  std::uint32_t first(int b) const { return begin[std::size_t(b)]; }
  std::uint32_t last(int b) const { return begin[std::size_t(b) + 1]; }
  std::size_t particles() const { return begin.back(); }
};

// n particles in `blocks` blocks of (nearly) equal size.
inline ThreadBlocks equal_blocks(std::size_t n, int blocks) {
  ThreadBlocks b;
  b.begin.resize(std::size_t(blocks) + 1);
  for (int t = 0; t <= blocks; ++t) b.begin[std::size_t(t)] = std::uint32_t(n * std::size_t(t) / std::size_t(blocks));
  return b;
}

// Runs body(b) for every block inside one parallel region. Each thread takes blocks t, t + T, ...,
// so every block runs even when the runtime grants fewer threads than blocks; with the requested
// number of threads each thread takes exactly one block. `body` must not contain a barrier: loops
// that need one use for_each_block_phases.
template <class Body>
void for_each_block(const ThreadBlocks& blocks, Body&& body) {
#pragma omp parallel num_threads(blocks.count())
  {
    const int stride = omp_get_num_threads();
    for (int b = omp_get_thread_num(); b < blocks.count(); b += stride) body(b);
  }
}

// Phases over all blocks with a barrier between two phases: phase k + 1 of any block starts only
// after phase k has finished for every block.
template <class... Phases>
void for_each_block_phases(const ThreadBlocks& blocks, Phases&&... phases) {
#pragma omp parallel num_threads(blocks.count())
  {
    const int stride = omp_get_num_threads();
    bool first = true;
    const auto run = [&](auto& phase) {
      if (!first) {
#pragma omp barrier
      }
      first = false;
      for (int b = omp_get_thread_num(); b < blocks.count(); b += stride) phase(b);
    };
    (run(phases), ...);
  }
}

// Throws if `blocks` does not cover exactly n particles (a caller forgot to re-partition after the
// particle count changed).
inline void require_blocks_cover(const ThreadBlocks& blocks, std::size_t n) {
  if (blocks.particles() != n || blocks.first(0) != 0)
    throw std::logic_error("ThreadBlocks cover a different number of particles than the store holds");
}

}  // namespace bagnold::dem
