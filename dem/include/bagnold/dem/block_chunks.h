#pragma once
// Per-particle work over the blocks of a ThreadBlocks, shared out at run time but kept local: each
// thread takes chunks from the front of its own block, and once that is empty, from the back of the
// other blocks that still have work (the next block first). Every particle is processed exactly once,
// by whichever thread claims it.
//
// Why: a static split balances the work it can count, not the cache misses. Particles near a block's
// border are read by the neighbouring block's thread in the pair loop, so the owner's next write to
// them has to take the cache lines back from the other core: in a dense packing of 40k spheres on 2
// threads that made one block's half-kick and drift 20-60% slower than the other's with the same
// particle count, and the faster thread waited. A loop whose result per particle does not depend on
// which thread computes it (a kick, a drift, an exact max) gives bitwise the same result with this
// sharing as with the static split.
#include <atomic>
#include <cstdint>
#include <vector>

#include "bagnold/dem/thread_blocks.h"

namespace bagnold::dem {

class BlockChunks {
 public:
  // 512 particles: a few dozen claims per block and step at N = 10k-40k, small enough that the
  // last chunks even out the threads.
  explicit BlockChunks(const ThreadBlocks& blocks, std::uint32_t chunk = 512)
      : ranges_(std::size_t(blocks.count())), chunk_(chunk) {
    for (int b = 0; b < blocks.count(); ++b) ranges_[std::size_t(b)].r.store(pack(blocks.first(b), blocks.last(b)));
  }

  // Called by the thread that owns block b (inside a parallel region): runs body(first, last) on
  // chunks of b from its front, then on chunks from the back of the blocks b + 1, b + 2, ... (cyclic)
  // until no block has work left.
  template <class Body>
  void run(int b, Body&& body) {
    std::uint32_t first, last;
    while (claim(b, true, first, last)) body(std::size_t(first), std::size_t(last));
    const int n = int(ranges_.size());
    for (int k = 1; k < n; ++k)
      while (claim((b + k) % n, false, first, last)) body(std::size_t(first), std::size_t(last));
  }

 private:
  static std::uint64_t pack(std::uint32_t front, std::uint32_t back) { return std::uint64_t(back) << 32 | front; }

  // Claims up to chunk_ particles of block b from its front or its back; false when it is empty.
  bool claim(int b, bool front, std::uint32_t& first, std::uint32_t& last) {
    std::atomic<std::uint64_t>& r = ranges_[std::size_t(b)].r;
    std::uint64_t now = r.load(std::memory_order_relaxed);
    while (true) {
      const std::uint32_t f = std::uint32_t(now), e = std::uint32_t(now >> 32);
      if (f >= e) return false;
      const std::uint32_t take = e - f < chunk_ ? e - f : chunk_;
      first = front ? f : e - take;
      last = first + take;
      const std::uint64_t next = front ? pack(f + take, e) : pack(f, e - take);
      if (r.compare_exchange_weak(now, next, std::memory_order_acq_rel, std::memory_order_relaxed)) return true;
    }
  }

  struct alignas(64) Range {  // [front, back) of a block's unclaimed particles, one cache line each
    std::atomic<std::uint64_t> r;
  };
  std::vector<Range> ranges_;
  std::uint32_t chunk_;
};

}  // namespace bagnold::dem
