// The module entry point of hexforge-plugin-geometry.so; the operators themselves live
// in hexforge_ops_geometry so tests and benchmarks can link them without dlopen.
#include "geometry/geometry_operators.hpp"
#include "hexforge/kernel/plugin.hpp"

HEXFORGE_PLUGIN("core-geometry", "0.1.0", &hexforge::operators::registerGeometryOperators)
