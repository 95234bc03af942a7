#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "commands/commands.hpp"
#include "hexforge/kernel/growth_limit.hpp"
#include "hexforge/kernel/text.hpp"
#include "hexforge/kernel/operator_arguments.hpp"
#include "hexforge/storage/blobs.hpp"
#include "hexforge/storage/project.hpp"
#include "operators_session.hpp"

namespace hexforge::cli {

namespace {

// Growth the user did not ask for in so many words: refined 19,683 hexes make 531,441.
void refuseHugeGrowth(const std::string& id, const kernel::WorkEstimate& e) {
  if (const std::string beyond = kernel::growthBeyond(e, kernel::GrowthLimit{}, id); !beyond.empty())
    throw std::runtime_error(beyond + ": above the growth limit. Select fewer hexes, or add --yes to run it anyway");
}

}  // namespace

int runApply(const ApplyArgs& args) {
  OperatorsSession ops;
  const kernel::Operator& op = findOperator(ops, args.op);
  // Parse before opening: a typo costs nothing.
  const kernel::OperatorArguments parsed = kernel::parseOperatorArguments(op.declaration(), args.arguments);
  // Files the operator reads (target-add file=...) are read before the project opens too.
  std::vector<std::string> notes;
  kernel::OperatorFiles files =
      storage::readOperatorFiles(op.declaration(), parsed.parameters, std::filesystem::current_path(), &notes);
  for (const auto& note : notes) std::cerr << "note: " << note << "\n";
  auto opened = storage::Project::open(args.project);
  if (!args.yes)
    if (const auto estimate = opened.document->estimate(op, parsed.parameters, parsed.selection))
      refuseHugeGrowth(op.declaration().id, *estimate);
  const auto result =
      opened.document->apply(op, parsed.parameters, parsed.selection,
                             {.plugin = ops.registry.pluginOf(op), .files = std::move(files)});
  if (result.event == kernel::kNone) {
    std::cout << "nothing changed: " << kernel::printable(result.label) << "\n";
    return 0;
  }
  // Success is reported once the .hexf alone holds the event (docs/projects.md).
  opened.project->finish();
  const kernel::Mesh& m = opened.document->mesh();
  std::cout << "event " << result.event << ": " << kernel::printable(result.label) << " (" << m.liveHexCount() << " hexes)\n";
  return 0;
}

const kernel::Operator& findOperator(const OperatorsSession& session, const std::string& name) {
  if (const kernel::Operator* op = session.registry.find(name)) return *op;
  std::string known;
  for (const auto* op : session.registry.operators()) known += (known.empty() ? "" : ", ") + op->declaration().id;
  throw std::invalid_argument("unknown operator '" + name + "'" +
                              (known.empty() ? " (no operator plugins were found; see hexforge plugins)"
                                             : " (available: " + known + ")"));
}

}  // namespace hexforge::cli
