// Summary statistics of run figures (frame times, latencies) for stats files and logs.
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace duloc {

/// The q-quantile (0..1) of `values`, nearest rank on q (n - 1): 0 is the smallest, 1 the largest,
/// 0.5 the median of an odd count. 0 for no values.
inline double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const double clamped = std::clamp(q, 0.0, 1.0);
  const auto rank =
      static_cast<std::size_t>(clamped * static_cast<double>(values.size() - 1) + 0.5);
  const auto nth = values.begin() + static_cast<std::ptrdiff_t>(std::min(rank, values.size() - 1));
  std::nth_element(values.begin(), nth, values.end());
  return *nth;
}

/// The median (the upper middle value for an even count): percentile(values, 0.5). 0 for none.
inline double median(std::vector<double> values) { return percentile(std::move(values), 0.5); }

/// The mean of `values`; 0 for none.
inline double mean(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

}  // namespace duloc
