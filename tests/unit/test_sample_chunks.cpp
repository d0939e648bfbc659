// SampleChunks (dem/app/sample_chunks.h): bounded memory, chunk means that are exact means of their
// samples, windows that start at chunk boundaries, and a stored state that restores the same records.
#include "sample_chunks.h"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

namespace {

using bagnold::app::SampleChunks;

// A sample with the arithmetic SampleChunks needs.
struct Value {
  double x = 0.0;
  Value& operator+=(const Value& o) { x += o.x; return *this; }
  Value& operator*=(double f) { x *= f; return *this; }
};

TEST(SampleChunks, KeepsEverySampleUntilTwiceTheChunkLimit) {
  SampleChunks<Value> s(4);
  for (int k = 0; k < 7; ++k) s.add({double(k)});
  EXPECT_EQ(s.chunk_size(), 1u);
  ASSERT_EQ(s.window(0).size(), 7u);
  EXPECT_EQ(s.window(3).size(), 4u);
  EXPECT_EQ(s.window(3).front().x, 3.0);
}

TEST(SampleChunks, MergesNeighboursPairwiseAndStaysBounded) {
  SampleChunks<Value> s(4);
  const std::size_t n = 1000;
  for (std::size_t k = 0; k < n; ++k) s.add({double(k)});
  EXPECT_EQ(s.samples(), n);
  EXPECT_LT(s.chunks().size(), 8u);           // never 2 x max_chunks complete chunks
  EXPECT_EQ(s.chunk_size(), 128u);            // 8 chunks at 64 merged into 4 at 128, then refilled
  // Each chunk is the exact mean of its consecutive samples: chunk c holds c*cs .. (c+1)*cs - 1.
  const double cs = double(s.chunk_size());
  for (std::size_t c = 0; c < s.chunks().size(); ++c)
    EXPECT_DOUBLE_EQ(s.chunks()[c].x, cs * double(c) + 0.5 * (cs - 1.0));
  // The open chunk holds the sum of the samples after the last complete chunk.
  const std::size_t done = s.chunks().size() * s.chunk_size();
  EXPECT_EQ(s.open_samples(), n - done);
  double open = 0.0;
  for (std::size_t k = done; k < n; ++k) open += double(k);
  EXPECT_DOUBLE_EQ(s.open_sum().x, open);
}

TEST(SampleChunks, WindowStartsAtTheFirstChunkBoundaryAtOrAfterTheFirstSample) {
  SampleChunks<Value> s(3);
  for (int k = 0; k < 30; ++k) s.add({double(k)});  // three merges: chunks [0,8) [8,16) [16,24), 6 open
  ASSERT_EQ(s.chunk_size(), 8u);
  ASSERT_EQ(s.chunks().size(), 3u);
  EXPECT_EQ(s.window(0).size(), 3u);
  EXPECT_EQ(s.window(8).size(), 2u);
  EXPECT_EQ(s.window(9).size(), 1u);
  EXPECT_DOUBLE_EQ(s.window(9).front().x, 19.5);
  // A window shorter than a chunk still gets the last complete chunk.
  EXPECT_EQ(s.window(29).size(), 1u);
  EXPECT_DOUBLE_EQ(s.window(29).front().x, 19.5);
}

TEST(SampleChunks, RestoredStateContinuesLikeTheOriginal) {
  SampleChunks<Value> a(3), b(3);
  for (int k = 0; k < 37; ++k) a.add({double(k * k)});
  b.restore(a.chunks(), a.open_sum(), a.open_samples(), a.chunk_size());
  for (int k = 37; k < 100; ++k) {
    a.add({double(k * k)});
    b.add({double(k * k)});
  }
  ASSERT_EQ(a.chunks().size(), b.chunks().size());
  for (std::size_t c = 0; c < a.chunks().size(); ++c) EXPECT_EQ(a.chunks()[c].x, b.chunks()[c].x);
  EXPECT_EQ(a.open_sum().x, b.open_sum().x);
  EXPECT_THROW(b.restore({}, {}, 4, 4), std::invalid_argument);  // open count must be below the chunk size
}

}  // namespace
