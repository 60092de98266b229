// percentile(): nearest rank on q (n - 1), whatever the input order; median() and mean().
#include <gtest/gtest.h>

#include <vector>

#include "duloc/common/statistics.hpp"

namespace duloc {
namespace {

TEST(Percentile, NearestRankOfTheSortedValues) {
  const std::vector<double> values = {5.0, 1.0, 4.0, 2.0, 3.0};
  EXPECT_EQ(percentile(values, 0.0), 1.0);
  EXPECT_EQ(percentile(values, 0.5), 3.0);
  EXPECT_EQ(percentile(values, 1.0), 5.0);
  EXPECT_EQ(percentile(values, 0.6), 3.0);   // rank 2.4 -> 2
  EXPECT_EQ(percentile(values, 0.65), 4.0);  // rank 2.6 -> 3
  EXPECT_EQ(percentile(values, 2.0), 5.0);   // clamped
  EXPECT_EQ(percentile({}, 0.5), 0.0);
  std::vector<double> many(1000);
  for (std::size_t i = 0; i < many.size(); ++i) many[i] = static_cast<double>(999 - i);
  EXPECT_EQ(percentile(many, 0.99), 989.0);  // rank 989.01 -> 989
}

TEST(Statistics, MedianIsTheUpperMiddleAndMeanTheAverage) {
  EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 3.0);  // the upper middle of an even count
  EXPECT_EQ(median({}), 0.0);
  EXPECT_DOUBLE_EQ(mean({1.0, 2.0, 6.0}), 3.0);
  EXPECT_EQ(mean({}), 0.0);
}

}  // namespace
}  // namespace duloc
