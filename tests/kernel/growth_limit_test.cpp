// The growth limit the CLI refuses at and the GUI asks at: by hexes, and by memory.

#include <gtest/gtest.h>

#include "hexforge/kernel/growth_limit.hpp"

namespace hexforge::kernel {
namespace {

TEST(GrowthLimit, ByHexesAndByTheShareOfFreeMemory) {
  const WorkEstimate small{.newHexes = 1000, .newVertices = 1000, .liveHexesAfter = 1001};
  const WorkEstimate many{.newHexes = 14'348'907, .newVertices = 0, .liveHexesAfter = 14'348'907};
  const GrowthLimit limit{};
  EXPECT_EQ(growthBeyond(small, limit, "core.refine3", 8'000'000'000), "");
  EXPECT_EQ(growthBeyond(many, limit, "core.refine3", 0),  // memory unknown: the count alone decides
            "core.refine3 would create about 14,348,907 hexes (14,348,907 in all, about 2.3 GB more memory; 0.0 GB free)");
  // 1000 hexes × 160 B + 1000 vertices × 56 B = 216 KB, more than half of 400 KB.
  EXPECT_NE(growthBeyond(small, limit, "core.refine3", 400'000), "");
  EXPECT_EQ(growthBeyond(small, limit, "core.refine3", 500'000), "");
  EXPECT_GT(freeMemoryBytes(), 0u);  // this machine has /proc/meminfo
}

}  // namespace
}  // namespace hexforge::kernel
