// The module entry point of hexforge-plugin-refine.so; the operators themselves live in
// hexforge_ops_refine so tests and benchmarks can link them without dlopen.
#include "hexforge/kernel/plugin.hpp"
#include "refine/refine_operators.hpp"

HEXFORGE_PLUGIN("core-refine", "0.1.0", &hexforge::operators::registerRefineOperators)
