#include "hexforge/plugins/search_path.hpp"

#include <algorithm>
#include <system_error>

#ifndef HEXFORGE_PLUGIN_INSTALL_DIR
#error "HEXFORGE_PLUGIN_INSTALL_DIR (plugin directory relative to the install prefix) must be defined"
#endif

namespace hexforge::plugins {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kPrefix = "hexforge-plugin-";
constexpr std::string_view kSuffix = ".so";

// Same place, same key: two search entries reaching one directory (the build tree's
// bin/../lib and a prefix that is the build tree, say) must not load it twice.
fs::path key(const fs::path& p) {
  std::error_code ec;
  fs::path k = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? p.lexically_normal() : k;
}

void addUnique(std::vector<fs::path>& out, std::vector<fs::path>& keys, const fs::path& p) {
  fs::path k = key(p);
  if (std::find(keys.begin(), keys.end(), k) != keys.end()) return;
  keys.push_back(k);
  // Absolute: dlopen reads a name without a slash as a library to look up, not a file.
  std::error_code ec;
  fs::path normal = fs::absolute(p, ec).lexically_normal();
  if (!normal.has_filename() && normal.has_relative_path()) normal = normal.parent_path();  // "/y/" -> "/y"
  out.push_back(normal);
}

}  // namespace

bool isPluginFileName(std::string_view name) {
  return name.size() > kPrefix.size() + kSuffix.size() && name.starts_with(kPrefix) && name.ends_with(kSuffix);
}

std::string_view pluginNameFromFileName(std::string_view name) {
  if (name.starts_with(kPrefix)) name.remove_prefix(kPrefix.size());
  if (name.ends_with(kSuffix)) name.remove_suffix(kSuffix.size());
  return name;
}

std::vector<fs::path> pluginSearchPath(const fs::path& executable, const fs::path& installedPluginDir,
                                       std::string_view pluginPathVariable) {
  std::vector<fs::path> out, keys;
  if (!executable.empty()) {
    const fs::path dir = executable.parent_path();
    addUnique(out, keys, dir);
    addUnique(out, keys, dir / ".." / "lib" / "hexforge" / "plugins");
    addUnique(out, keys, dir / ".." / HEXFORGE_PLUGIN_INSTALL_DIR);
  }
  if (!installedPluginDir.empty()) addUnique(out, keys, installedPluginDir);
  while (!pluginPathVariable.empty()) {
    const auto colon = pluginPathVariable.find(':');
    const std::string_view entry = pluginPathVariable.substr(0, colon);
    if (!entry.empty()) addUnique(out, keys, fs::path(entry));
    if (colon == std::string_view::npos) break;
    pluginPathVariable.remove_prefix(colon + 1);
  }
  return out;
}

fs::path currentExecutable() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe;
}

}  // namespace hexforge::plugins
