#pragma once
// The operator registry: every operator the program can run, each tagged with the plugin
// (name@version) that provided it. Built-in operators arrive through the same plugin
// entry point as third-party ones (see plugin.hpp); the host fills the registry.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hexforge/kernel/operator.hpp"

namespace hexforge::kernel {

class Registry {
 public:
  // Registers an operator under the plugin currently being loaded. Throws KernelError
  // (and registers nothing) when the id is not namespaced ("family.name"), is taken, or
  // the declaration is inconsistent (a default of the wrong type or out of its range).
  void addOperator(std::unique_ptr<Operator> op);

  // Exact id, or — when `name` has no namespace — "core." + name.
  const Operator* find(std::string_view name) const;
  std::vector<const Operator*> operators() const;  // sorted by id
  // "core@0.1.0" for an operator the registry holds.
  const std::string& pluginOf(const Operator& op) const;

  // For the plugin host: operators added between begin and commit belong to that
  // plugin; abort removes them again (a plugin whose registration threw).
  void beginPlugin(std::string name, std::string version);
  void commitPlugin();
  void abortPlugin();

 private:
  struct Entry {
    std::unique_ptr<Operator> op;
    std::string plugin;  // name@version
  };
  std::vector<Entry> entries_;
  std::string currentPlugin_ = "builtin@0";
  std::size_t pluginStart_ = 0;
};

}  // namespace hexforge::kernel
