#pragma once
// The projection family (plugin "core-project"): fitting the hex mesh's surface to a
// target surface (docs/projection.md). core.project is the paper's inverse projection
// (HexBox §3.2): the target's vertices are sent to the hex surface, the hex surface
// vertices follow the vectors that land around them, the interior follows by smoothing,
// and every move goes through a Jacobian line search unless the run is told free=true.

#include "hexforge/kernel/operator.hpp"
#include "hexforge/kernel/registry.hpp"

namespace hexforge::operators {

class Project : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

// core.feature-pair: the selected hex surface vertices (or edges) are held on a sharp
// curve of a target by core.project (document state, kernel/targets.hpp).
class PairFeature : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

// core.feature-unpair: ends one pairing, or all.
class UnpairFeature : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

void registerProjectOperators(kernel::Registry& registry);

}  // namespace hexforge::operators
