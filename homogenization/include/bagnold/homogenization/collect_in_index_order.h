#pragma once
// Per-index items gathered on several threads and returned in exactly the order a serial loop over
// the indices gives: each thread collects a contiguous range of indices into a vector of its own,
// and the vectors are joined in range order. The result is therefore the same for every thread
// count, bit for bit, which lets the per-sample passes of a run (particle and contact samples, pair
// distances) share its threads without touching its determinism.
#include <omp.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace bagnold::homogenization {

// body(first, last, out) appends the items of the indices [first, last) to out, in index order (it
// runs once per thread's range, so per-range scratch lives in it); `items_per_index` (when known, as
// for one item per index) reserves the vectors up front.
template <class T, class Body>
std::vector<T> collect_in_index_order(std::size_t n, int threads, Body&& body, std::size_t items_per_index = 0) {
  const std::size_t blocks = threads > 1 ? std::size_t(threads) : 1;
  std::vector<std::vector<T>> parts(blocks);
#pragma omp parallel num_threads(int(blocks)) if (blocks > 1)
  {
    const std::size_t stride = std::size_t(omp_get_num_threads());
    for (std::size_t b = std::size_t(omp_get_thread_num()); b < blocks; b += stride) {
      const std::size_t first = n * b / blocks, last = n * (b + 1) / blocks;
      // The first part becomes the result: it is reserved for all of it.
      parts[b].reserve(items_per_index * (b == 0 ? n : last - first));
      body(first, last, parts[b]);
    }
  }
  std::size_t total = 0;
  for (const auto& part : parts) total += part.size();
  std::vector<T> out = std::move(parts[0]);
  out.reserve(total);
  for (std::size_t b = 1; b < blocks; ++b) {
    out.insert(out.end(), parts[b].begin(), parts[b].end());
    parts[b] = std::vector<T>();  // freed as it is joined: the peak stays near one full copy
  }
  return out;
}

}  // namespace bagnold::homogenization
