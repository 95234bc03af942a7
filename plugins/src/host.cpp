#include "hexforge/plugins/host.hpp"

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <functional>
#include <string_view>
#include <system_error>

#include "hexforge/kernel/plugin.hpp"
#include "hexforge/plugins/search_path.hpp"
#include "shared_module.hpp"

#ifndef HEXFORGE_INSTALLED_PLUGIN_DIR
#error "HEXFORGE_INSTALLED_PLUGIN_DIR (the install prefix's plugin directory) must be defined"
#endif

namespace hexforge::plugins {

namespace fs = std::filesystem;
using kernel::PluginInfo;

namespace {

constexpr const char* kPathVariable = "HEXFORGE_PLUGIN_PATH";

std::string pathVariable() {
  const char* v = std::getenv(kPathVariable);
  return v ? v : "";
}

fs::path canonicalOrSelf(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::canonical(p, ec);
  return ec ? p : c;
}

std::string describe(std::string_view name, const fs::path& path) {
  return "plugin '" + std::string(name) + "' (" + path.string() + ")";
}

// By address (std::less: a total order on pointers), to tell which operators a plugin added.
std::vector<const kernel::Operator*> sortedOperators(const kernel::Registry& r) {
  auto ops = r.operators();
  std::sort(ops.begin(), ops.end(), std::less<>());
  return ops;
}

}  // namespace

PluginHost::PluginHost(kernel::Registry& registry) : registry_(registry) {}

// The handles are deliberately never dlclosed. The registry, which the caller owns and
// which usually outlives the host, holds operator objects whose code, vtables and static
// declarations live in the modules: unmapping a module would leave them dangling and the
// registry's destructor would jump into unmapped memory. The operating system unmaps
// the modules at exit. (Modules that were skipped are closed at once; nothing of theirs
// is left anywhere.)
PluginHost::~PluginHost() = default;

std::vector<fs::path> PluginHost::searchPath() const {
  return pluginSearchPath(currentExecutable(), HEXFORGE_INSTALLED_PLUGIN_DIR, pathVariable());
}

void PluginHost::loadDefault() {
  // Entries the user named in HEXFORGE_PLUGIN_PATH are reported when missing; the built-in
  // locations are just places that may or may not hold plugins.
  const auto userEntries = pluginSearchPath({}, {}, pathVariable());
  for (const fs::path& entry : searchPath()) {
    const bool named = std::find(userEntries.begin(), userEntries.end(), entry) != userEntries.end();
    loadEntry(entry, !named);
  }
}

void PluginHost::loadFrom(const fs::path& dirOrFile) {
  std::error_code ec;
  loadEntry(fs::absolute(dirOrFile, ec).lexically_normal(), false);
}

void PluginHost::loadEntry(const fs::path& entry, bool fromDefaultLocation) {
  std::error_code ec;
  const fs::file_status status = fs::status(entry, ec);
  if (!fs::exists(status)) {
    if (!fromDefaultLocation) skip(entry, "plugin path entry " + entry.string() + " does not exist");
    return;
  }
  if (!fs::is_directory(status)) {
    loadModule(entry);
    return;
  }
  // Sorted by file name so the load order, and with it which of two plugins of the same
  // name wins, is the same on every machine and every run.
  std::vector<fs::path> files;
  for (fs::directory_iterator it(entry, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    std::error_code fileEc;
    if (isPluginFileName(p.filename().string()) && fs::is_regular_file(p, fileEc)) files.push_back(p);
  }
  if (ec) skip(entry, "cannot read plugin directory " + entry.string() + ": " + ec.message());
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return a.filename().string() < b.filename().string(); });
  for (const fs::path& f : files) loadModule(f);
}

void PluginHost::loadModule(const fs::path& path) {
  // The same file reached through two entries (a symlink, a repeated directory) is one
  // module, considered once.
  const fs::path canonical = canonicalOrSelf(path);
  if (std::find(seenFiles_.begin(), seenFiles_.end(), canonical) != seenFiles_.end()) return;
  seenFiles_.push_back(canonical);

  const std::string fileName = path.filename().string();
  std::string name(pluginNameFromFileName(fileName));  // until the module tells its own

  std::string error;
  SharedModule module = SharedModule::open(path, error);
  if (!module) return skip(path, describe(name, path) + " cannot be loaded: " + error);
  auto entry = reinterpret_cast<kernel::PluginEntryFunction>(module.symbol(kernel::kPluginEntrySymbol, error));
  if (!entry)
    return skip(path, describe(name, path) + " has no entry point " + kernel::kPluginEntrySymbol +
                          " (a plugin defines it with HEXFORGE_PLUGIN in one of its sources)");
  const PluginInfo* info = nullptr;
  try {
    info = entry();
  } catch (...) {
    return skip(path, describe(name, path) + ": its entry point threw an exception");
  }
  if (!info) return skip(path, describe(name, path) + ": its entry point returned no plugin information");

  // abiVersion, sdkVersion and name lead PluginInfo in every ABI version, so they can be
  // read to explain a mismatch; nothing after them is touched before the check passes.
  if (info->name && *info->name) name = info->name;
  if (info->abiVersion != HEXFORGE_PLUGIN_ABI_VERSION)
    return skip(path, describe(name, path) + " was built for plugin ABI version " + std::to_string(info->abiVersion) +
                          ", but this Hexforge has plugin ABI version " +
                          std::to_string(HEXFORGE_PLUGIN_ABI_VERSION) + "; rebuild it against the Hexforge " +
                          HEXFORGE_SDK_VERSION + " SDK");
  const std::string sdk = info->sdkVersion ? info->sdkVersion : "(none)";
  if (sdk != HEXFORGE_SDK_VERSION)
    return skip(path, describe(name, path) + " was built against Hexforge SDK " + sdk +
                          ", but this Hexforge provides SDK " + HEXFORGE_SDK_VERSION + "; rebuild it against this SDK");
  if (!info->name || !*info->name) return skip(path, describe(name, path) + " declares no plugin name");
  if (!info->version || !*info->version) return skip(path, describe(name, path) + " declares no version");
  if (!info->registerOperators) return skip(path, describe(name, path) + " declares no registration function");
  const std::string version = info->version;
  for (const Loaded& l : loaded_)
    if (l.name == name)
      return skip(path, describe(name, path) + " is not loaded: a plugin named '" + name + "' (version " +
                            l.version + ") was already loaded from " + l.path.string());

  const auto before = sortedOperators(registry_);
  registry_.beginPlugin(name, version);
  try {
    info->registerOperators(registry_);
  } catch (const std::exception& e) {
    // The exception's code may live in the module: it is destroyed at the end of this
    // handler, while `module` still keeps the module mapped.
    std::string reason = describe(name, path) + " failed to register its operators (none were kept): " + e.what();
    registry_.abortPlugin();
    return skip(path, std::move(reason));
  } catch (...) {
    registry_.abortPlugin();
    return skip(path, describe(name, path) +
                          " failed to register its operators (none were kept): it threw something that is not a "
                          "std::exception");
  }
  registry_.commitPlugin();

  Loaded l{name, version, path, {}};
  for (const kernel::Operator* op : sortedOperators(registry_))
    if (!std::binary_search(before.begin(), before.end(), op, std::less<>()))
      l.operatorIds.push_back(op->declaration().id);
  std::sort(l.operatorIds.begin(), l.operatorIds.end());
  loaded_.push_back(std::move(l));
  handles_.push_back(module.release());
}

void PluginHost::skip(const fs::path& path, std::string reason) { skipped_.push_back({path, std::move(reason)}); }

}  // namespace hexforge::plugins
