#pragma once
// Seeded random numbers with a fixed conversion to doubles, so that a seed gives the same packing
// on every standard library (std::uniform_real_distribution is implementation-defined).
#include <cstdint>
#include <random>

namespace bagnold::dem {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return double(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace bagnold::dem
