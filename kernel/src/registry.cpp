#include "hexforge/kernel/registry.hpp"

#include <algorithm>
#include <cctype>

#include "hexforge/kernel/errors.hpp"

namespace hexforge::kernel {

namespace {

bool isIdentifier(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) return false;
  return true;
}

void checkDeclaration(const OperatorDeclaration& d) {
  const auto dot = d.id.find('.');
  if (dot == std::string::npos || !isIdentifier(d.id.substr(0, dot)) || !isIdentifier(d.id.substr(dot + 1)))
    throw KernelError("operator id '" + d.id + "' is not of the form family.name");
  // completeParameters on an empty set checks every default against its declaration.
  try {
    (void)completeParameters(d, {});
  } catch (const KernelError& e) {
    throw KernelError("operator " + d.id + " declares an invalid default: " + e.what());
  }
}

}  // namespace

void Registry::addOperator(std::unique_ptr<Operator> op) {
  if (!op) throw KernelError("plugin " + currentPlugin_ + " registered a null operator");
  const OperatorDeclaration& d = op->declaration();
  checkDeclaration(d);
  for (const auto& e : entries_)
    if (e.op->declaration().id == d.id)
      throw KernelError("operator " + d.id + " is already provided by " + e.plugin);
  entries_.push_back({std::move(op), currentPlugin_});
}

const Operator* Registry::find(std::string_view name) const {
  const std::string full = name.find('.') == std::string_view::npos ? "core." + std::string(name) : std::string(name);
  for (const auto& e : entries_)
    if (e.op->declaration().id == full) return e.op.get();
  return nullptr;
}

std::vector<const Operator*> Registry::operators() const {
  std::vector<const Operator*> out;
  for (const auto& e : entries_) out.push_back(e.op.get());
  std::sort(out.begin(), out.end(),
            [](const Operator* a, const Operator* b) { return a->declaration().id < b->declaration().id; });
  return out;
}

const std::string& Registry::pluginOf(const Operator& op) const {
  for (const auto& e : entries_)
    if (e.op.get() == &op) return e.plugin;
  throw KernelError("operator " + op.declaration().id + " is not in the registry");
}

void Registry::beginPlugin(std::string name, std::string version) {
  currentPlugin_ = std::move(name) + "@" + std::move(version);
  pluginStart_ = entries_.size();
}

void Registry::commitPlugin() {
  currentPlugin_ = "builtin@0";
  pluginStart_ = entries_.size();
}

void Registry::abortPlugin() {
  entries_.resize(pluginStart_);
  commitPlugin();
}

}  // namespace hexforge::kernel
