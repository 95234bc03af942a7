#include <string>
#include <vector>

#include "common/labels.hpp"
#include "geometry/geometry_operators.hpp"
#include "geometry/least_squares_fits.hpp"
#include "geometry/selected_vertices.hpp"
#include "geometry/vertex_moves.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/mesh.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

constexpr const char* kId = "core.fit";

FitShape shapeNamed(const std::string& s) {
  return s == "line" ? FitShape::Line : s == "plane" ? FitShape::Plane : s == "circle" ? FitShape::Circle : FitShape::Sphere;
}

}  // namespace

const OperatorDeclaration& Fit::declaration() const {
  static const OperatorDeclaration d{
      .id = kId,
      .label = "Fit",
      .description =
          "Moves the selected vertices (or the vertices of the selected edges, faces, hexes) onto their least-squares "
          "line, plane, circle or sphere: each goes to its closest point of that shape. A circle lies in the points' "
          "best plane (HexBox's fit circle). A move that would invert a hex is refused naming it, unless "
          "allow-inverted=true (the event records it).",
      .parameters =
          {
              {.name = "shape",
               .type = ParamType::String,
               .defaultValue = std::string("plane"),
               .choices = {"line", "plane", "circle", "sphere"},
               .help = "the shape to fit and move the vertices onto"},
              kAllowInvertedParameter,
          },
      .accepts = kSelectVertices | kSelectEdges | kSelectFaces | kSelectHexes,
      .selectionRequired = true,
      .mayInvertElements = true,
  };
  return d;
}

OperatorResult Fit::run(const OperatorInput& input, Transaction& tx) const {
  const Mesh& mesh = tx.mesh();
  const std::string shapeName = std::get<std::string>(input.parameters.at("shape"));
  const std::vector<VertexId> vertices = selectedVertices(mesh, input.selection);
  std::vector<Vec3> points;
  for (VertexId v : vertices) points.push_back(mesh.position(v));
  ShapeFit fit;
  try {
    fit = fitShape(shapeNamed(shapeName), points);
  } catch (const std::invalid_argument& e) {
    throw KernelError(std::string(kId) + ": cannot fit a " + shapeName + " to " + count(vertices.size(), "vertex", "vertices") +
                      ": " + e.what());
  }
  std::vector<VertexMove> moves;
  for (VertexId v : vertices) {
    const auto to = fit.closest(mesh.position(v));
    if (!to)
      throw KernelError(std::string(kId) + ": vertex " + std::to_string(v) + " is at the " + shapeName +
                        "'s centre, so no point of it is closest; leave it out of the selection");
    if (*to != mesh.position(v)) moves.push_back({v, *to});
  }
  if (moves.empty())
    throw KernelError(std::string(kId) + ": the " + count(vertices.size(), "vertex", "vertices") + " already lie on their " +
                      shapeName + "; nothing to move");
  commitVertexMoves(tx, moves, std::get<bool>(input.parameters.at("allow-inverted")), kId);
  const bool round = fit.shape == FitShape::Circle || fit.shape == FitShape::Sphere;
  return {"Fit " + count(vertices.size(), "vertex", "vertices") + " to a " + shapeName +
          (round ? " (radius " + number(fit.radius) + ")" : "")};
}

std::optional<WorkEstimate> Fit::estimate(const OperatorInput&, const Mesh& mesh) const {
  return vertexMovesEstimate(mesh);
}

}  // namespace hexforge::operators
