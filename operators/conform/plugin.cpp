// The module entry point of hexforge-plugin-conform.so; the operator itself lives in
// hexforge_ops_conform so tests and benchmarks can link it without dlopen.
#include "conform/conform_operators.hpp"
#include "hexforge/kernel/plugin.hpp"

HEXFORGE_PLUGIN("core-conform", "0.1.0", &hexforge::operators::registerConformOperators)
