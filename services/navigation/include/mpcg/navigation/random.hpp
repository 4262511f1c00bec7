// A seeded random source whose numbers are the same on every platform.
#pragma once

#include <cstdint>
#include <random>

namespace mpcg::navigation {

/// std::mt19937_64 is specified bit for bit by the standard, its
/// distributions are not (libstdc++ and libc++ differ), so the uniform and
/// normal draws are done here: a run with a given seed is reproducible
/// anywhere.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), 53 random bits.
  double uniform();
  /// Uniform in [low, high).
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  /// Standard normal (Box-Muller; the second value of each pair is kept).
  double normal();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace mpcg::navigation
