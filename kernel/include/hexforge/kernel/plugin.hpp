#pragma once
// The plugin handshake (DESIGN.md, "Plugins"). A plugin is a shared module exporting one
// extern "C" function, `hexforge_plugin_entry`, that returns a PluginInfo. The host checks
// abiVersion and sdkVersion against its own before calling registerOperators, and
// refuses a mismatch with a message naming the plugin, its path and both versions.
//
// Writing one:
//   static void registerMine(hexforge::kernel::Registry& r) { r.addOperator(std::make_unique<Twist>()); }
//   HEXFORGE_PLUGIN("acme", "1.2.0", registerMine)

#include <cstdint>

#include "hexforge/kernel/registry.hpp"

// Bumped whenever a type that crosses the plugin boundary changes layout or meaning.
#define HEXFORGE_PLUGIN_ABI_VERSION 5  // 2: Operator::estimate; 3: Vec3 parameters; 4: document state (groups) in OperatorInput and Transaction; 5: blobs, targets, file parameters
// The SDK the plugin was compiled against (the kernel's version).
#define HEXFORGE_SDK_VERSION "0.1.0"

namespace hexforge::kernel {

struct PluginInfo {
  std::uint32_t abiVersion;
  const char* sdkVersion;
  const char* name;     // e.g. "core", "acme"
  const char* version;  // the plugin's own version
  void (*registerOperators)(Registry& registry);
};

inline constexpr const char* kPluginEntrySymbol = "hexforge_plugin_entry";
using PluginEntryFunction = const PluginInfo* (*)();

}  // namespace hexforge::kernel

#define HEXFORGE_PLUGIN(NAME, VERSION, REGISTER_FN)                                                      \
  extern "C" __attribute__((visibility("default"))) const ::hexforge::kernel::PluginInfo*               \
  hexforge_plugin_entry() {                                                                              \
    static const ::hexforge::kernel::PluginInfo info{HEXFORGE_PLUGIN_ABI_VERSION, HEXFORGE_SDK_VERSION, \
                                                     NAME, VERSION, REGISTER_FN};                        \
    return &info;                                                                                        \
  }
