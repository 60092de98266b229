// Fast standard-normal samples for LiDAR range noise: the inverse normal CDF tabulated on 4096
// cells and interpolated linearly, rescaled to unit variance (tails cut at about 3.6 sigma).
// A lookup costs a few ns, against ~30 ns for Box-Muller, and a sweep draws ~30k samples.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace duloc::sim::detail {

class NormalTable {
 public:
  static constexpr int kCells = 4096;

  /// The one immutable table (built on first use, thread-safe).
  static const NormalTable& get() {
    static const NormalTable table;
    return table;
  }

  /// A sample from 64 random bits: 12 pick the cell, 24 interpolate inside it.
  float sample(std::uint64_t bits) const {
    const auto cell = static_cast<std::size_t>(bits >> 52);
    const float f = static_cast<float>((bits >> 28) & 0xFFFFFFU) * 0x1.0p-24F;
    return values_[cell] + f * (values_[cell + 1] - values_[cell]);
  }

 private:
  NormalTable() {
    std::array<double, kCells + 1> x{};
    for (int j = 0; j <= kCells; ++j) {
      const double u =
          std::clamp(static_cast<double>(j) / kCells, 0.25 / kCells, 1.0 - 0.25 / kCells);
      x[static_cast<std::size_t>(j)] = inverseCdf(u);
    }
    // Each cell is uniform between its ends with probability 1/kCells: E[x^2] = (a^2 + ab + b^2)
    // / 3.
    double second_moment = 0.0;
    for (std::size_t j = 0; j < static_cast<std::size_t>(kCells); ++j) {
      const double a = x[j];
      const double b = x[j + 1];
      second_moment += (a * a + a * b + b * b) / 3.0;
    }
    const double scale = 1.0 / std::sqrt(second_moment / kCells);
    for (std::size_t j = 0; j < x.size(); ++j) values_[j] = static_cast<float>(x[j] * scale);
  }

  /// Bisection on Phi(x) = erfc(-x / sqrt 2) / 2: slow but exact, and run once.
  static double inverseCdf(double u) {
    double lo = -10.0;
    double hi = 10.0;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (0.5 * std::erfc(-mid / std::sqrt(2.0)) < u ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }

  std::array<float, kCells + 1> values_{};
};

}  // namespace duloc::sim::detail
