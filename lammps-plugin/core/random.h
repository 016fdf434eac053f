// Portable seeded random numbers: std::mt19937_64 is specified bit-for-bit by the standard, the
// <random> distributions are not, so uniform doubles are made here from the raw 64-bit stream.
// The same seed gives the same base and fill on every machine and any number of MPI ranks.
#pragma once
#include <cstdint>
#include <random>

namespace chutecorr {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace chutecorr
