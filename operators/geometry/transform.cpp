#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "common/labels.hpp"
#include "geometry/geometry_operators.hpp"
#include "geometry/selected_vertices.hpp"
#include "geometry/vertex_moves.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/mesh.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

constexpr const char* kId = "core.transform";

// The map every selected point goes through: p -> linear * (p - pivot) + pivot + offset.
struct Affine {
  Eigen::Matrix3d linear = Eigen::Matrix3d::Identity();
  Vec3 pivot = Vec3::Zero(), offset = Vec3::Zero();
  Vec3 operator()(const Vec3& p) const { return linear * (p - pivot) + pivot + offset; }
};

Affine affineFor(const Parameters& p, const Vec3& centroid, std::string& what) {
  Affine a;
  const std::string mode = std::get<std::string>(p.at("mode"));
  a.pivot = std::get<std::string>(p.at("pivot")) == "point" ? std::get<Vec3>(p.at("point")) : centroid;
  if (mode == "translate") {
    a.offset = std::get<Vec3>(p.at("by"));
    what = "by " + vectorText(a.offset);
  } else if (mode == "rotate") {
    const Vec3 axis = std::get<Vec3>(p.at("axis"));
    if (!(axis.norm() > 0)) throw KernelError(std::string(kId) + ": axis=0,0,0 has no direction; give axis=0,0,1 or another");
    const double degrees = std::get<double>(p.at("angle"));
    a.linear = Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, axis.normalized()).toRotationMatrix();
    what = number(degrees) + "° about " + vectorText(axis.normalized());
  } else {
    const Vec3 factor = std::get<Vec3>(p.at("factor"));
    a.linear = factor.asDiagonal();
    what = "×" + vectorText(factor);
  }
  return a;
}

// Rotating or scaling about a point far from what moves computes every new position as
// a difference of large numbers: past kFarPivot times the selection's size the rounding
// (1e-16 of the distance) reaches 1e-10 of its size, and the result is mostly a huge
// jump that a pivot typed in the wrong units gives. Refused, saying how far it is.
constexpr double kFarPivot = 1e6;

void refuseDistantPivot(const Mesh& mesh, const std::vector<VertexId>& vertices, const Affine& map, const std::string& mode) {
  if (mode == "translate") return;
  Vec3 lo = mesh.position(vertices.front()), hi = lo;
  for (VertexId v : vertices) lo = lo.cwiseMin(mesh.position(v)), hi = hi.cwiseMax(mesh.position(v));
  if (vertices.size() == 1)  // one vertex: the size of the hexes around it
    mesh.forEachCorner(vertices.front(), [&](HexId h, int) {
      for (VertexId w : mesh.vertices(h)) lo = lo.cwiseMin(mesh.position(w)), hi = hi.cwiseMax(mesh.position(w));
    });
  const double size = (hi - lo).norm(), distance = (map.pivot - 0.5 * (lo + hi)).norm();
  if (!(size > 0) || distance <= kFarPivot * size) return;
  throw KernelError(std::string(kId) + ": the pivot " + vectorText(map.pivot) + " is " + number(distance, "%.3g") +
                    " from the selection, " + number(distance / size, "%.2g") +
                    " times its size: rounding would distort it and it would jump far away. Give a point near the "
                    "selection, or pivot=centroid");
}

}  // namespace

const OperatorDeclaration& Transform::declaration() const {
  static const OperatorDeclaration d{
      .id = kId,
      .label = "Transform",
      .description =
          "Moves the selected vertices (or the vertices of the selected edges, faces, hexes): translate by a vector, "
          "rotate by an angle about an axis, or scale per axis, about the selection's centroid or a given point. The "
          "topology does not change. A move that would invert a hex is refused naming it, unless "
          "allow-inverted=true (the event records it).",
      .parameters =
          {
              {.name = "mode",
               .type = ParamType::String,
               .defaultValue = std::string("translate"),
               .choices = {"translate", "rotate", "scale"},
               .help = "translate (by), rotate (angle, axis) or scale (factor)"},
              {.name = "by",
               .type = ParamType::Vec3,
               .defaultValue = Vec3(0, 0, 0),
               .min = -1e6,
               .max = 1e6,
               .help = "translation, for mode=translate"},
              {.name = "angle",
               .type = ParamType::Real,
               .defaultValue = 0.0,
               .min = -360.0,
               .max = 360.0,
               .help = "rotation in degrees, counter-clockwise about the axis, for mode=rotate"},
              {.name = "axis",
               .type = ParamType::Vec3,
               .defaultValue = Vec3(0, 0, 1),
               .min = -1e6,
               .max = 1e6,
               .help = "rotation axis (any length), for mode=rotate"},
              {.name = "factor",
               .type = ParamType::Vec3,
               .defaultValue = Vec3(1, 1, 1),
               .min = -1e6,
               .max = 1e6,
               .help = "scale factor per axis, for mode=scale"},
              {.name = "pivot",
               .type = ParamType::String,
               .defaultValue = std::string("centroid"),
               .choices = {"centroid", "point"},
               .help = "rotate and scale about the selected vertices' centroid, or about point"},
              {.name = "point",
               .type = ParamType::Vec3,
               .defaultValue = Vec3(0, 0, 0),
               .min = -1e9,
               .max = 1e9,
               .help = "the pivot when pivot=point"},
              kAllowInvertedParameter,
          },
      .accepts = kSelectVertices | kSelectEdges | kSelectFaces | kSelectHexes,
      .selectionRequired = true,
      .mayInvertElements = true,
  };
  return d;
}

OperatorResult Transform::run(const OperatorInput& input, Transaction& tx) const {
  const Mesh& mesh = tx.mesh();
  const Parameters& p = input.parameters;
  const std::vector<VertexId> vertices = selectedVertices(mesh, input.selection);
  Vec3 centroid = Vec3::Zero();
  for (VertexId v : vertices) centroid += mesh.position(v);
  centroid /= double(vertices.size());
  std::string what;
  const Affine map = affineFor(p, centroid, what);
  refuseDistantPivot(mesh, vertices, map, std::get<std::string>(p.at("mode")));

  std::vector<VertexMove> moves;
  for (VertexId v : vertices)
    if (const Vec3 to = map(mesh.position(v)); to != mesh.position(v)) moves.push_back({v, to});
  if (moves.empty())
    throw KernelError(std::string(kId) + ": this transform moves none of the " + count(vertices.size(), "vertex", "vertices") +
                      " (" + what + "); give by=, angle= or factor= a value that moves them");
  commitVertexMoves(tx, moves, std::get<bool>(p.at("allow-inverted")), kId);
  const std::string mode = std::get<std::string>(p.at("mode"));
  const std::string verb = mode == "translate" ? "Translate " : mode == "rotate" ? "Rotate " : "Scale ";
  return {verb + count(moves.size(), "vertex", "vertices") + " " + what};
}

std::optional<WorkEstimate> Transform::estimate(const OperatorInput&, const Mesh& mesh) const {
  return vertexMovesEstimate(mesh);
}

}  // namespace hexforge::operators
