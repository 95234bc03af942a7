// The module entry point of hexforge-plugin-groups.so; the operators themselves live in
// hexforge_ops_groups so tests can link them without dlopen.
#include "groups/group_operators.hpp"
#include "hexforge/kernel/plugin.hpp"

HEXFORGE_PLUGIN("core-groups", "0.1.0", &hexforge::operators::registerGroupOperators)
