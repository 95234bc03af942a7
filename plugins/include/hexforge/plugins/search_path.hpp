#pragma once
// The plugin search path as a pure function of its inputs, so its order can be tested
// without touching the process environment or the installed system.

#include <filesystem>
#include <string_view>
#include <vector>

namespace hexforge::plugins {

// "hexforge-plugin-<something>.so": the only files a directory scan considers.
bool isPluginFileName(std::string_view fileName);

// The plugin name a file suggests ("hexforge-plugin-acme.so" -> "acme"), for messages
// about modules whose own name could not be read.
std::string_view pluginNameFromFileName(std::string_view fileName);

// The executable's directory, its ../lib/hexforge/plugins (and ../<libdir>/hexforge/plugins
// when the install uses another libdir), `installedPluginDir`, then the non-empty entries
// of `pluginPathVariable` (colon-separated). Relative entries are taken from the current
// directory; entries that name the same place (after resolving . and .. and symlinks of
// existing parts) appear once, at their first position.
std::vector<std::filesystem::path> pluginSearchPath(const std::filesystem::path& executable,
                                                    const std::filesystem::path& installedPluginDir,
                                                    std::string_view pluginPathVariable);

// /proc/self/exe, resolved; empty when it cannot be read.
std::filesystem::path currentExecutable();

}  // namespace hexforge::plugins
