#pragma once
// Small operators for the project tests, run through kernel::Document::apply like any
// plugin's: move vertices, extrude boundary faces (one new hex each, with an explicit
// DAG node per face), remove hexes (the kernel's automatic DAG node). Plus a random
// editing session that mixes them with undo, redo and checkout.

#include <random>
#include <string>
#include <vector>

#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/kernel/operator.hpp"
#include "mesh_edits.hpp"

namespace hexforge::storage::test {

using namespace hexforge::kernel;

class MoveVerticesOp final : public Operator {
 public:
  MoveVerticesOp() {
    decl_.id = "test.move";
    decl_.label = "Move vertices";
    decl_.accepts = kSelectVertices;
    decl_.selectionRequired = true;
    for (const char* axis : {"dx", "dy", "dz"}) decl_.parameters.push_back({axis, ParamType::Real, 0.0, {}, {}, {}, ""});
  }
  const OperatorDeclaration& declaration() const override { return decl_; }
  OperatorResult run(const OperatorInput& in, Transaction& tx) const override {
    const Vec3 d(std::get<double>(in.parameters.at("dx")), std::get<double>(in.parameters.at("dy")),
                 std::get<double>(in.parameters.at("dz")));
    for (VertexId v : in.selection.vertices) tx.moveVertex(v, tx.mesh().position(v) + d);
    return {"Move " + std::to_string(in.selection.vertices.size()) + " vertices"};
  }

 private:
  OperatorDeclaration decl_;
};

class ExtrudeOp final : public Operator {
 public:
  explicit ExtrudeOp(std::string id = "test.extrude") {
    decl_.id = std::move(id);
    decl_.label = "Extrude faces";
    decl_.accepts = kSelectBoundaryFaces;
    decl_.selectionRequired = true;
    decl_.parameters.push_back({"distance", ParamType::Real, 1.0, 0.01, 100.0, {}, ""});
    decl_.parameters.push_back({"note", ParamType::String, std::string(), {}, {}, {}, ""});
    decl_.parameters.push_back({"tag", ParamType::Int, std::int64_t(0), {}, {}, {}, ""});
    decl_.parameters.push_back({"flag", ParamType::Bool, false, {}, {}, {}, ""});
  }
  const OperatorDeclaration& declaration() const override { return decl_; }
  OperatorResult run(const OperatorInput& in, Transaction& tx) const override {
    const double distance = std::get<double>(in.parameters.at("distance"));
    for (const FaceRef& f : in.selection.faces) {
      const HexId h = hexforge::test::extrudeFace(tx, f, distance);
      tx.addOperation(decl_.id, {f.hex}, {h});
    }
    return {"Extrude " + std::to_string(in.selection.faces.size()) + " faces"};
  }

 private:
  OperatorDeclaration decl_;
};

class RemoveHexesOp final : public Operator {
 public:
  RemoveHexesOp() {
    decl_.id = "test.remove";
    decl_.label = "Remove hexes";
    decl_.accepts = kSelectHexes;
    decl_.selectionRequired = true;
  }
  const OperatorDeclaration& declaration() const override { return decl_; }
  OperatorResult run(const OperatorInput& in, Transaction& tx) const override {
    for (HexId h : in.selection.hexes) tx.removeHex(h);
    return {"Remove " + std::to_string(in.selection.hexes.size()) + " hexes"};
  }

 private:
  OperatorDeclaration decl_;
};

// A random editing session over one document.
class RandomEditor {
 public:
  explicit RandomEditor(unsigned seed) : rng_(seed) {}

  // One step: usually an edit, sometimes undo, redo or checkout. Returns the event an
  // edit created, or kNone. Edits the kernel refuses (an extrusion into another hex)
  // leave the document unchanged and count as a step.
  EventId step(Document& doc) {
    const int what = pick(0, 99);
    if (what < 12 && doc.canUndo()) {
      doc.undo();
      return kNone;
    }
    if (what < 22 && doc.canRedo()) {
      doc.redo();
      return kNone;
    }
    if (what < 27) {
      const auto& kids = doc.history().children(doc.head());
      if (kids.size() > 1) {
        doc.redo(kids[std::size_t(pick(0, int(kids.size()) - 1))]);  // an explicit branch
        return kNone;
      }
    }
    if (what < 33) {
      doc.checkout(EventId(pick(0, int(doc.history().size()) - 1)));
      return kNone;
    }
    return edit(doc);
  }

  EventId edit(Document& doc) {
    const Mesh& m = doc.mesh();
    ApplyOptions options;
    options.timeMs = 1700000000000 + std::int64_t(pick(0, 1000000));
    options.plugin = "test@1.0";
    try {
      const int what = pick(0, 9);
      if (what < 5) {
        const auto faces = m.boundaryFaces();
        const FaceRef f = faces[std::size_t(pick(0, int(faces.size()) - 1))];
        Selection s;
        s.faces.push_back(f);
        Parameters p{{"distance", 0.25 + 0.25 * pick(0, 4)}, {"note", std::string("face \"") + std::to_string(f.hex) + "\"\n"},
                     {"tag", std::int64_t(pick(-5, 5))}, {"flag", pick(0, 1) == 1}};
        return doc.apply(extrude_, p, s, options).event;
      }
      if (what < 8) {
        Selection s;
        for (int k = 0; k < 2; ++k) {
          const VertexId v = VertexId(pick(0, int(m.vertexCount()) - 1));
          if (m.isVertexLive(v) && (s.vertices.empty() || s.vertices[0] != v)) s.vertices.push_back(v);
        }
        if (s.vertices.empty()) return kNone;
        const double d = 0.01 * pick(-3, 3);
        return doc.apply(move_, {{"dx", d}, {"dy", -0.0}, {"dz", std::int64_t(0)}}, s, options).event;
      }
      if (m.liveHexCount() < 3) return kNone;
      Selection s;
      HexId h;
      do h = HexId(pick(0, int(m.hexCount()) - 1));
      while (!m.isLive(h));
      s.hexes.push_back(h);
      return doc.apply(remove_, {}, s, options).event;
    } catch (const KernelError&) {
      return kNone;
    }
  }

  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  std::mt19937& rng() { return rng_; }

 private:
  std::mt19937 rng_;
  ExtrudeOp extrude_;
  MoveVerticesOp move_;
  RemoveHexesOp remove_;
};

}  // namespace hexforge::storage::test
