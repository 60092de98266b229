// The maps' allocator: large arrays are 2 MB-aligned (so the kernel can back them with huge pages),
// small ones ordinary, and a growing vector keeps its contents across both kinds.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "duloc/common/huge_page_allocator.hpp"

namespace duloc {
namespace {

struct alignas(64) Line {
  std::uint64_t value[8];
};

TEST(HugePageAllocator, LargeArraysAreHugePageAlignedAndSmallOnesKeepTheirAlignment) {
  constexpr std::size_t kHuge = HugePageAllocator<float>::kHugePage;
  std::vector<float, HugePageAllocator<float>> big(kHuge / sizeof(float) + 1, 1.5F);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(big.data()) % kHuge, 0u);
  std::vector<Line, HugePageAllocator<Line>> small(3);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(small.data()) % alignof(Line), 0u);
  EXPECT_EQ(big.back(), 1.5F);
}

TEST(HugePageAllocator, AGrowingVectorKeepsItsContents) {
  std::vector<std::uint32_t, HugePageAllocator<std::uint32_t>> values;
  for (std::uint32_t i = 0; i < 3'000'000; ++i)
    values.push_back(i * 7U);  // 12 MB, through both kinds
  for (std::uint32_t i = 0; i < values.size(); i += 997) ASSERT_EQ(values[i], i * 7U);
  values.clear();
  values.shrink_to_fit();
  EXPECT_EQ(values.capacity(), 0u);
}

}  // namespace
}  // namespace duloc
