#pragma once
// The threading of a pair loop over a half neighbour list, shared by every particle kind: rows are
// split into as many contiguous blocks as threads, balanced by pair count (ForceScratch); each
// thread accumulates into its own force/torque arrays, summed in thread order afterwards. For a
// given thread count every sum is carried out in the same order, so results are bitwise
// reproducible; another thread count changes the order of additions only (round-off).
#include <omp.h>

#include <algorithm>
#include <vector>

#include "bagnold/dem/contact_force_loop.h"
#include "bagnold/dem/neighbor_list.h"
#include "bagnold/dem/particles.h"

namespace bagnold::dem {

// Runs row(i, F, T, local) for every row i of the neighbour list, where F and T are the force and
// torque arrays of the calling thread (zeroed first) and `local` its ContactSums; then sums the
// threads' arrays into p.force and p.torque in thread order, and the sums into *sums (gather only).
template <bool gather, class Row>
void for_each_row_in_parallel(ParticleStore& p, const NeighborList& list, int threads, ForceScratch& scratch,
                              ContactSums* sums, Row&& row) {
  const std::size_t n = p.size();
  scratch.prepare(threads, n, list);
  std::vector<ContactSums> thread_sums(gather ? threads : 0);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    Vec3* F = t == 0 ? p.force.data() : scratch.force_[t - 1].data();
    Vec3* T = t == 0 ? p.torque.data() : scratch.torque_[t - 1].data();
    std::fill_n(F, n, Vec3{});
    std::fill_n(T, n, Vec3{});
#pragma omp barrier
    ContactSums local;
    for (std::uint32_t i = scratch.block_begin_[t]; i < scratch.block_begin_[t + 1]; ++i) row(i, F, T, local);
    if constexpr (gather) thread_sums[t] = local;
#pragma omp barrier
    // Sum the other threads' buffers into the particle arrays, in thread order.
    if (threads > 1) {
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        for (int s = 0; s < threads - 1; ++s) {
          p.force[i] += scratch.force_[s][i];
          p.torque[i] += scratch.torque_[s][i];
        }
    }
  }
  if constexpr (gather) {
    *sums = ContactSums{};
    for (const auto& s : thread_sums) sums->merge(s);
  }
}

}  // namespace bagnold::dem
