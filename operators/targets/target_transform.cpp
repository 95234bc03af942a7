#include "hexforge/kernel/document_state.hpp"
#include "hexforge/kernel/errors.hpp"
#include "targets/target_operators.hpp"
#include "targets/target_parameters.hpp"

namespace hexforge::operators {

using namespace kernel;

Placement placementFromParameters(const Parameters& p) {
  return placementOf(std::get<Vec3>(p.at("translate")), std::get<Vec3>(p.at("rotate")),
                     std::get<double>(p.at("scale")));
}

const OperatorDeclaration& TargetTransform::declaration() const {
  static const OperatorDeclaration d{
      .id = "core.target-transform",
      .label = "Move target",
      .description = "Aligns a target surface with the model: scales it about the origin, rotates it about x, y "
                     "and z, then translates it — after its present placement, or instead of it (absolute=true).",
      .parameters = {{.name = "target",
                      .type = ParamType::String,
                      .defaultValue = std::string(),
                      .help = "the target's name (default: the only one)"},
                     kTranslateParameter, kRotateParameter, kScaleParameter,
                     {.name = "absolute",
                      .type = ParamType::Bool,
                      .defaultValue = false,
                      .help = "replace the placement (from the file's coordinates) instead of adding to it"}},
  };
  return d;
}

OperatorResult TargetTransform::run(const OperatorInput& input, Transaction& tx) const {
  const std::string& id = declaration().id;
  const Target target = namedTarget(tx.state(), std::get<std::string>(input.parameters.at("target")), id);
  const Placement step = placementFromParameters(input.parameters);
  const Placement next = std::get<bool>(input.parameters.at("absolute")) ? step : target.placement.then(step);
  if (next == target.placement) return {"Target " + target.name + " stays where it is"};
  try {
    placeTarget(tx, target.id, next);
  } catch (const KernelError& e) {
    throw KernelError(id + ": " + e.what());
  }
  return {"Move target " + target.name};
}

std::optional<WorkEstimate> TargetTransform::estimate(const OperatorInput&, const Mesh& mesh) const {
  return WorkEstimate{.liveHexesAfter = mesh.liveHexCount()};
}

const OperatorDeclaration& TargetRemove::declaration() const {
  static const OperatorDeclaration d{
      .id = "core.target-remove",
      .label = "Remove target",
      .description = "Takes a target surface out of the model from this state on; undo brings it back.",
      .parameters = {{.name = "target",
                      .type = ParamType::String,
                      .defaultValue = std::string(),
                      .help = "the target's name (default: the only one)"}},
  };
  return d;
}

OperatorResult TargetRemove::run(const OperatorInput& input, Transaction& tx) const {
  const std::string& id = declaration().id;
  const Target target = namedTarget(tx.state(), std::get<std::string>(input.parameters.at("target")), id);
  removeTarget(tx, target.id);
  return {"Remove target " + target.name};
}

std::optional<WorkEstimate> TargetRemove::estimate(const OperatorInput&, const Mesh& mesh) const {
  return WorkEstimate{.liveHexesAfter = mesh.liveHexCount()};
}

}  // namespace hexforge::operators
