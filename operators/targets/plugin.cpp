// The module entry point of hexforge-plugin-targets.so; the operators live in
// hexforge_ops_targets so tests and benchmarks can link them without dlopen.
#include "hexforge/kernel/plugin.hpp"
#include "targets/target_operators.hpp"

HEXFORGE_PLUGIN("core-targets", "0.1.0", &hexforge::operators::registerTargetOperators)
