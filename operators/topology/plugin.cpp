// The module entry point of hexforge-plugin-topology.so; the operators themselves live
// in hexforge_ops_topology so tests and benchmarks can link them without dlopen.
#include "hexforge/kernel/plugin.hpp"
#include "topology/topology_operators.hpp"

HEXFORGE_PLUGIN("core-topology", "0.1.0", &hexforge::operators::registerTopologyOperators)
