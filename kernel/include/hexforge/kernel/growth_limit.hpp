#pragma once
// Growth the user did not ask for in so many words (refining 19,683 hexes 3×3×3 makes
// 531,441): the CLI refuses above its limit unless told --yes, the GUI asks above its
// own. One test and one wording for both, from the operator's estimate.

#include <cstddef>
#include <string>

#include "hexforge/kernel/operator.hpp"

namespace hexforge::kernel {

struct GrowthLimit {
  std::size_t maxNewHexes = 10'000'000;
  double maxShareOfFreeMemory = 0.5;  // of MemAvailable
};

// Memory the system can still give (MemAvailable), in bytes; 0 when unknown.
std::size_t freeMemoryBytes();

// Empty within the limit; else what the run would make, e.g. "core.refine3 would create
// about 14,348,907 hexes (14,348,907 in all, about 2.3 GB more memory; 12.1 GB free)".
std::string growthBeyond(const WorkEstimate& estimate, const GrowthLimit& limit, const std::string& operatorId,
                         std::size_t freeBytes = freeMemoryBytes());

}  // namespace hexforge::kernel
