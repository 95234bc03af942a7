#pragma once
// Small operators for tests of the document, history and project layers, written against
// the operator SDK only (the real operators are plugins).

#include <string>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/operator.hpp"
#include "mesh_edits.hpp"

namespace hexforge::test {

using namespace hexforge::kernel;

// Moves the selected vertices by (dx, dy, dz).
class MoveVerticesOperator : public Operator {
 public:
  const OperatorDeclaration& declaration() const override {
    static const OperatorDeclaration d{
        "test.move", "Move vertices", "Translates the selected vertices.",
        {{"dx", ParamType::Real, 0.0, -10.0, 10.0, {}, "x offset"},
         {"dy", ParamType::Real, 0.0, -10.0, 10.0, {}, "y offset"},
         {"dz", ParamType::Real, 0.0, -10.0, 10.0, {}, "z offset"}},
        kSelectVertices, true};
    return d;
  }
  OperatorResult run(const OperatorInput& in, Transaction& tx) const override {
    const Vec3 d(std::get<double>(in.parameters.at("dx")), std::get<double>(in.parameters.at("dy")),
                 std::get<double>(in.parameters.at("dz")));
    for (VertexId v : in.selection.vertices) tx.moveVertex(v, tx.mesh().position(v) + d);
    return {"Move " + std::to_string(in.selection.vertices.size()) + " vertices"};
  }
};

// One new hex on each selected boundary face, `distance` along its normal; faces that
// share vertices do not share the new ones (a test operator, not the real extrude).
class ExtrudeFacesOperator : public Operator {
 public:
  const OperatorDeclaration& declaration() const override {
    static const OperatorDeclaration d{"test.extrude", "Extrude faces", "Adds one hex on each selected boundary face.",
                                       {{"distance", ParamType::Real, 1.0, 1e-6, 100.0, {}, "height"}},
                                       kSelectBoundaryFaces, true};
    return d;
  }
  OperatorResult run(const OperatorInput& in, Transaction& tx) const override {
    const double distance = std::get<double>(in.parameters.at("distance"));
    for (const FaceRef& f : in.selection.faces) extrudeFace(tx, f, distance);
    return {"Extrude " + std::to_string(in.selection.faces.size()) + " faces"};
  }
};

// Removes the selected hexes (never the last one).
class RemoveHexesOperator : public Operator {
 public:
  const OperatorDeclaration& declaration() const override {
    static const OperatorDeclaration d{"test.remove", "Remove hexes", "Removes the selected hexes.", {}, kSelectHexes,
                                       true};
    return d;
  }
  OperatorResult run(const OperatorInput& in, Transaction& tx) const override {
    if (in.selection.hexes.size() >= tx.mesh().liveHexCount())
      throw KernelError("cannot remove every hex; keep at least one");
    for (HexId h : in.selection.hexes) tx.removeHex(h);
    return {"Remove " + std::to_string(in.selection.hexes.size()) + " hexes"};
  }
};

// Always fails halfway, after changing the mesh.
class FailingOperator : public Operator {
 public:
  const OperatorDeclaration& declaration() const override {
    static const OperatorDeclaration d{"test.fail", "Fail", "Changes the mesh, then throws.", {}, kSelectNothing, false};
    return d;
  }
  OperatorResult run(const OperatorInput&, Transaction& tx) const override {
    tx.moveVertex(0, tx.mesh().position(0) + Vec3(0.01, 0, 0));
    throw KernelError("test.fail always fails");
  }
};

}  // namespace hexforge::test
