#pragma once
// The plugin host: finds plugin modules, loads them, checks the handshake of
// hexforge/kernel/plugin.hpp and lets each register its operators into a Registry.
// A module that cannot be loaded or fails any check is skipped with a reason that
// names the plugin, its path and what went wrong; it never takes the program down and
// never leaves half of its operators behind.

#include <filesystem>
#include <string>
#include <vector>

#include "hexforge/kernel/registry.hpp"

namespace hexforge::plugins {

class PluginHost {
 public:
  // Operators are registered into `registry`, which must outlive every use of them.
  explicit PluginHost(kernel::Registry& registry);
  // Modules stay mapped after the host is gone: see host.cpp.
  ~PluginHost();
  PluginHost(const PluginHost&) = delete;
  PluginHost& operator=(const PluginHost&) = delete;

  // Loads every plugin of searchPath(), in order.
  void loadDefault();
  // A directory: every hexforge-plugin-*.so in it, sorted by file name (not recursive).
  // A file: that file, whatever its name. A path that does not exist is recorded as
  // skipped.
  void loadFrom(const std::filesystem::path& dirOrFile);

  struct Loaded {
    std::string name, version;
    std::filesystem::path path;
    std::vector<std::string> operatorIds;  // sorted
  };
  const std::vector<Loaded>& loaded() const { return loaded_; }

  struct Skipped {
    std::filesystem::path path;
    std::string reason;  // one line: the plugin, its path and why it was not loaded
  };
  const std::vector<Skipped>& skipped() const { return skipped_; }

  // Where loadDefault() looks, in order, duplicates removed: the directory of the
  // running executable and its ../lib/hexforge/plugins, the install prefix's plugin
  // directory, then each entry of HEXFORGE_PLUGIN_PATH (colon-separated).
  std::vector<std::filesystem::path> searchPath() const;

 private:
  void loadEntry(const std::filesystem::path& entry, bool fromDefaultLocation);
  void loadModule(const std::filesystem::path& file);
  void skip(const std::filesystem::path& path, std::string reason);

  kernel::Registry& registry_;
  std::vector<Loaded> loaded_;
  std::vector<Skipped> skipped_;
  std::vector<std::filesystem::path> seenFiles_;  // canonical paths already considered
  std::vector<void*> handles_;                    // dlopen handles of loaded modules
};

}  // namespace hexforge::plugins
