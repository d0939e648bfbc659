#pragma once
// Per-sample records of a run kept in bounded memory. Consecutive samples are averaged into chunks
// of chunk_size samples; once 2 x max_chunks chunks are complete, neighbours are merged pairwise and
// the chunk size doubles. The chunk means are then the samples of a blocking analysis from that
// level on: Flyvbjerg-Petersen blocking merges neighbours pairwise too, so the standard errors keep
// their meaning while memory stays O(max_chunks) however long the run (a field on 70 nodes is 12 kB
// per sample: 100 strain units of samples at 0.01 would hold 120 MB).
//
// A window [first, samples) starts at the first chunk boundary at or after `first` and leaves out
// the samples of the chunk still open, so it equals the per-sample window exactly only while the
// chunk size is 1 (runs of fewer than 2 x max_chunks samples); later it is shorter by less than two
// chunks, i.e. by less than 2 / max_chunks of the run.
//
// T needs T& operator+=(const T&) and T& operator*=(double).
#include <cstddef>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

namespace bagnold::app {

template <class T>
class SampleChunks {
 public:
  explicit SampleChunks(std::size_t max_chunks = 32) : max_chunks_(max_chunks) {
    if (max_chunks == 0) throw std::invalid_argument("SampleChunks: max_chunks must be positive");
  }

  void add(T sample) {
    if (open_samples_ == 0)
      open_ = std::move(sample);
    else
      open_ += sample;
    if (++open_samples_ < chunk_size_) return;
    if (chunk_size_ > 1) open_ *= 1.0 / double(chunk_size_);
    chunks_.push_back(std::move(open_));
    open_samples_ = 0;
    if (chunks_.size() == 2 * max_chunks_) merge_pairs();
  }

  std::size_t samples() const { return chunks_.size() * chunk_size_ + open_samples_; }
  std::size_t chunk_size() const { return chunk_size_; }
  bool empty() const { return samples() == 0; }

  // The complete chunks' means from the first chunk boundary at or after sample `first`; at least
  // the last complete chunk when the window is shorter than a chunk (none only before the first
  // chunk completes).
  std::span<const T> window(std::size_t first) const {
    const std::size_t c = std::min((first + chunk_size_ - 1) / chunk_size_, chunks_.size() - (chunks_.empty() ? 0 : 1));
    return std::span<const T>(chunks_).subspan(c);
  }

  // The stored state, for checkpoints: complete chunk means, the open chunk's sum and count.
  const std::vector<T>& chunks() const { return chunks_; }
  const T& open_sum() const { return open_; }
  std::size_t open_samples() const { return open_samples_; }

  // Restores a state written from chunks(), open_sum(), open_samples() and chunk_size().
  void restore(std::vector<T> chunks, T open, std::size_t open_samples, std::size_t chunk_size) {
    if (chunk_size == 0 || open_samples >= chunk_size || chunks.size() >= 2 * max_chunks_)
      throw std::invalid_argument("SampleChunks: inconsistent stored state");
    chunks_ = std::move(chunks);
    open_ = std::move(open);
    open_samples_ = open_samples;
    chunk_size_ = chunk_size;
  }

 private:
  void merge_pairs() {
    for (std::size_t k = 0; k < max_chunks_; ++k) {
      T merged = std::move(chunks_[2 * k]);
      merged += chunks_[2 * k + 1];
      merged *= 0.5;
      chunks_[k] = std::move(merged);
    }
    chunks_.resize(max_chunks_);
    chunk_size_ *= 2;
  }

  std::size_t max_chunks_;
  std::vector<T> chunks_;
  T open_{};
  std::size_t open_samples_ = 0;
  std::size_t chunk_size_ = 1;
};

}  // namespace bagnold::app
