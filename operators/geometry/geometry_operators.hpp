#pragma once
// The geometry family (plugin "core-geometry"): operators that move vertices and never
// change the topology. The classes are public so tests and benchmarks can run them
// without loading the plugin module.

#include "hexforge/kernel/operator.hpp"
#include "hexforge/kernel/registry.hpp"

namespace hexforge::operators {

// core.transform: translate, rotate or scale the selected vertices (or the vertices of the
// selected edges, faces, hexes) about their centroid or a given point.
class Transform : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

// core.fit: the selected vertices onto their least-squares line, plane, circle or sphere.
class Fit : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

// core.smooth: Laplacian smoothing that keeps sharp features, non-conforming interfaces
// and the scaled Jacobian floor.
class Smooth : public kernel::Operator {
 public:
  const kernel::OperatorDeclaration& declaration() const override;
  kernel::OperatorResult run(const kernel::OperatorInput& input, kernel::Transaction& tx) const override;
  std::optional<kernel::WorkEstimate> estimate(const kernel::OperatorInput& input, const kernel::Mesh& mesh) const override;
};

void registerGeometryOperators(kernel::Registry& registry);

}  // namespace hexforge::operators
