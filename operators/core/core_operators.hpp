#pragma once
// Every built-in operator family in one registry call, for the programs that link the
// operators instead of loading their plugin modules (tests, fuzzers, benchmarks): one
// list, so a new family is not left out of one of them.

#include "hexforge/kernel/registry.hpp"

namespace hexforge::operators {

// Registers core-refine, core-topology, core-conform, core-geometry, core-groups and
// core-untangle into the plugin `registry` has begun (Registry::beginPlugin).
void registerCoreOperators(kernel::Registry& registry);

// A registry holding only the core families, as plugin "core@<version>" (`version` says
// who registered them: "test", "fuzz", "bench"). Built once per version; never changes.
const kernel::Registry& coreRegistry(const char* version);

}  // namespace hexforge::operators
