// The module entry point of hexforge-plugin-project.so; the operator lives in
// hexforge_ops_project so tests and benchmarks can link it without dlopen.
#include "hexforge/kernel/plugin.hpp"
#include "project/project_operators.hpp"

HEXFORGE_PLUGIN("core-project", "0.1.0", &hexforge::operators::registerProjectOperators)
