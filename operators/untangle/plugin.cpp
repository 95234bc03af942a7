// The module entry point of hexforge-plugin-untangle.so; the operator itself lives in
// hexforge_ops_untangle so tests and benchmarks can link it without dlopen.
#include "hexforge/kernel/plugin.hpp"
#include "untangle/untangle_operators.hpp"

HEXFORGE_PLUGIN("core-untangle", "0.1.0", &hexforge::operators::registerUntangleOperators)
