// Small, fast, portable pseudo-random numbers (SplitMix64) for world generation, day changes,
// actors and LiDAR noise: the same seed gives the same numbers on every platform and library.
#pragma once

#include <cmath>
#include <cstdint>

namespace duloc::sim::detail {

inline std::uint64_t splitMix64(std::uint64_t& state) {
  state += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// A seed from two others, e.g. (world seed, slot index) or (noise seed, sweep stamp).
inline std::uint64_t mixSeeds(std::uint64_t a, std::uint64_t b) {
  std::uint64_t state = a ^ (b * 0xD1B54A32D192ED03ULL + 0x632BE59BD9B4E019ULL);
  splitMix64(state);
  return splitMix64(state);
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() { return splitMix64(state_); }
  /// [0, 1)
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  /// [low, high], both inclusive.
  int uniformInt(int low, int high) {
    const auto span = static_cast<std::uint64_t>(high - low) + 1U;
    return low + static_cast<int>(next() % span);
  }
  std::size_t index(std::size_t count) { return static_cast<std::size_t>(next() % count); }
  bool chance(double probability) { return uniform() < probability; }
  /// Standard normal (Box-Muller, both values used).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]: log stays finite
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * M_PI * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  std::uint64_t state_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace duloc::sim::detail
