#pragma once
// The operators every command sees: the registry filled by the plugin host from the
// default search path (next to the executable, the install prefix, HEXFORGE_PLUGIN_PATH).

#include "hexforge/kernel/registry.hpp"
#include "hexforge/plugins/host.hpp"

namespace hexforge::cli {

struct OperatorsSession {
  kernel::Registry registry;
  plugins::PluginHost host{registry};
  OperatorsSession() { host.loadDefault(); }
};

// The operator named on the command line ("refine3" or "core.refine3"), or an error that
// lists what is available.
const kernel::Operator& findOperator(const OperatorsSession& session, const std::string& name);

}  // namespace hexforge::cli
