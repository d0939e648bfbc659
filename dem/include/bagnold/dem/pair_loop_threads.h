#pragma once
// The threading of a pair loop over a half neighbour list, shared by every particle kind.
//
// The rows are split into contiguous blocks (ThreadBlocks), balanced by pair count, one per thread.
// A block owns the force and torque entries of its own particles and writes them in place; a
// contribution to a particle of another block (the j of a pair that straddles a block boundary)
// goes to the block's private buffer instead. After a barrier the other blocks' contributions are
// added to each particle, in block order, and those buffer entries cleared. With
// particles in spatial order only the pairs near a block boundary take that path, so the threads
// share almost no cache lines. For a given thread count every sum is carried out in the same order,
// so results are bitwise reproducible; another thread count changes the order of additions only
// (round-off).
#include <algorithm>
#include <type_traits>
#include <utility>
#include <vector>

#include "bagnold/dem/block_chunks.h"
#include "bagnold/dem/contact_sums.h"
#include "bagnold/dem/neighbor_list.h"
#include "bagnold/dem/particles.h"
#include "bagnold/dem/thread_blocks.h"

namespace bagnold::dem {

// A force or torque array as one block's pair loop sees it: the block's own particles map to the
// particle array, all others to the block's buffer.
class BlockAccumulator {
 public:
  BlockAccumulator(Vec3* own, Vec3* other, std::uint32_t first, std::uint32_t last)
      : own_(own), other_(other), first_(first), size_(last - first) {}
  Vec3& operator[](std::uint32_t j) const { return j - first_ < size_ ? own_[j] : other_[j]; }

 private:
  Vec3* own_;
  Vec3* other_;
  std::uint32_t first_, size_;
};

// The partition and the per-block buffers, kept between steps and renewed when the list is rebuilt.
class ForceScratch {
 public:
  // Re-partitions (rows balanced by pair count, and the particles in equal blocks for the
  // per-particle loops) when the list was rebuilt or the thread count or particle count changed. Cheap when nothing changed: callers may call it before every loop.
  void prepare(int threads, std::size_t particles, const NeighborList& list) {
    if (builds_seen_ == list.builds() && blocks_.count() == threads && blocks_.particles() == particles) return;
    blocks_.begin.assign(std::size_t(threads) + 1, std::uint32_t(particles));
    blocks_.begin[0] = 0;
    const std::uint32_t* rb = list.row_begin_data();
    std::size_t row = 0;
    for (int t = 1; t < threads; ++t) {
      const std::size_t target = list.pairs() * std::size_t(t) / std::size_t(threads);
      while (row < particles && rb[row] < target) ++row;
      blocks_.begin[std::size_t(t)] = std::uint32_t(row);
    }
    // One block has no other block to buffer for: a single thread needs no buffers (1.9 MB at N = 40k).
    const std::size_t buffer = threads > 1 ? particles : 0;
    if (force_.size() != std::size_t(threads) || (threads > 0 && force_[0].size() != buffer)) {
      force_.assign(std::size_t(threads), std::vector<Vec3>(buffer));
      torque_.assign(std::size_t(threads), std::vector<Vec3>(buffer));
    }
    particle_blocks_ = equal_blocks(particles, threads);
    outside_.resize(std::size_t(threads));
    outside_current_ = false;
    builds_seen_ = list.builds();
  }

  // Whether the outside lists belong to the current partition; the pair loop renews them if not.
  bool outside_current() const { return outside_current_; }
  void mark_outside_current() { outside_current_ = true; }

  // The particles outside block b that b's rows touch, sorted.
  void find_outside(int b, const NeighborList& list) {
    std::vector<std::uint32_t>& out = outside_[std::size_t(b)];
    out.clear();
    const std::uint32_t first = blocks_.first(b), last = blocks_.last(b);
    const std::uint32_t* nb = list.neighbor_data();
    for (std::uint32_t k = list.row_begin_data()[first]; k < list.row_begin_data()[last]; ++k)
      if (nb[k] < first || nb[k] >= last) out.push_back(nb[k]);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

  BlockAccumulator force(int b, Vec3* own) { return {own, force_[std::size_t(b)].data(), blocks_.first(b), blocks_.last(b)}; }
  BlockAccumulator torque(int b, Vec3* own) { return {own, torque_[std::size_t(b)].data(), blocks_.first(b), blocks_.last(b)}; }

  // Adds the blocks' buffered contributions to particles [first, last), in block order, and clears
  // them (the buffers are all zero again once every particle has been gathered). A block buffers
  // only particles outside it, so each particle gets exactly the other blocks' contributions, and
  // any thread may gather any range.
  void gather_range(std::uint32_t first, std::uint32_t last, Vec3* force, Vec3* torque) {
    for (int s = 0; s < blocks_.count(); ++s) {
      const std::vector<std::uint32_t>& out = outside_[std::size_t(s)];
      Vec3* fs = force_[std::size_t(s)].data();
      Vec3* ts = torque_[std::size_t(s)].data();
      for (auto it = std::lower_bound(out.begin(), out.end(), first); it != out.end() && *it < last; ++it) {
        force[*it] += fs[*it];
        torque[*it] += ts[*it];
        fs[*it] = Vec3{};
        ts[*it] = Vec3{};
      }
    }
  }

  // The pair loop's blocks (balanced by pair count).
  const ThreadBlocks& blocks() const { return blocks_; }
  // Equal blocks of particles, for the loops whose cost is per particle (half-kicks and drift).
  const ThreadBlocks& particle_blocks() const { return particle_blocks_; }

 private:
  ThreadBlocks blocks_, particle_blocks_;
  std::vector<std::vector<Vec3>> force_, torque_;  // per block, indexed by particle, zero between steps
  std::vector<std::vector<std::uint32_t>> outside_;
  bool outside_current_ = false;
  std::size_t builds_seen_ = ~std::size_t(0);
};

// The `finish` of a pair loop that has none.
struct NoFinish {
  void operator()(std::size_t, std::size_t) const {}
};

// Runs row(i, F, T, local) for every row i of the neighbour list, where F and T are the calling
// block's BlockAccumulators over p.force and p.torque (zeroed first) and `local` its ContactSums;
// then, after a barrier, gathers the blocks' buffered contributions, and the sums into *sums
// (gather only). With a `finish`, the gather and then finish(first, last) run on chunks of
// particles, each thread on its own block first (BlockChunks): e.g. the second half-kick, while the
// forces are still in that core's cache. `finish` must give the same result whichever thread runs
// a chunk.
template <bool gather, class Row, class Finish = NoFinish>
void for_each_row_in_parallel(ParticleStore& p, const NeighborList& list, int threads, ForceScratch& scratch,
                              ContactSums* sums, Row&& row, Finish&& finish = {}) {
  scratch.prepare(threads, p.size(), list);
  const bool renew = !scratch.outside_current();
  const ThreadBlocks& blocks = scratch.blocks();
  std::vector<ContactSums> block_sums(gather ? std::size_t(threads) : 0);
  Vec3* force = p.force.data();
  Vec3* torque = p.torque.data();
  const auto pairs = [&](int b) {
    if (renew) scratch.find_outside(b, list);
    const std::uint32_t first = blocks.first(b), last = blocks.last(b);
    std::fill(force + first, force + last, Vec3{});
    std::fill(torque + first, torque + last, Vec3{});
    const BlockAccumulator F = scratch.force(b, force), T = scratch.torque(b, torque);
    ContactSums local;
    for (std::uint32_t i = first; i < last; ++i) row(i, F, T, local);
    if constexpr (gather) block_sums[std::size_t(b)] = local;
  };
  if constexpr (std::is_same_v<std::decay_t<Finish>, NoFinish>) {
    for_each_block_phases(blocks, pairs, [&](int b) { scratch.gather_range(blocks.first(b), blocks.last(b), force, torque); });
  } else {
    BlockChunks chunks(blocks);
    for_each_block_phases(blocks, pairs, [&](int b) {
      chunks.run(b, [&](std::size_t first, std::size_t last) {
        scratch.gather_range(std::uint32_t(first), std::uint32_t(last), force, torque);
        finish(first, last);
      });
    });
  }
  scratch.mark_outside_current();
  if constexpr (gather) {
    *sums = ContactSums{};
    for (const auto& s : block_sums) sums->merge(s);
  }
}

}  // namespace bagnold::dem
