#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <unordered_set>

#include "common/labels.hpp"
#include "geometry/geometry_operators.hpp"
#include "geometry/selected_vertices.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/quality.hpp"
#include "hexforge/kernel/statistics.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

constexpr const char* kId = "core.transform";

std::string vectorText(const Vec3& v) {
  auto num = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return std::string(buf);
  };
  return "(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")";
}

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
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g°", degrees);
    what = std::string(buf) + " about " + vectorText(axis.normalized());
  } else {
    const Vec3 factor = std::get<Vec3>(p.at("factor"));
    a.linear = factor.asDiagonal();
    what = "×" + vectorText(factor);
  }
  return a;
}

// A face with vertices hanging on it is one side of a non-conforming interface: moving
// its corners but not what hangs on it (or the other way round) opens a crack. Moving
// all of them by one affine map keeps every hanging point on the face.
void refuseCracks(const Mesh& mesh, const std::unordered_set<VertexId>& moved, const std::vector<HexId>& around) {
  for (HexId h : around)
    for (std::uint8_t f = 0; f < 6; ++f) {
      const FaceRef face{h, f};
      if (!mesh.isBoundaryFace(face)) continue;
      const auto q = mesh.faceVertices(face);
      if (std::none_of(q.begin(), q.end(), [&](VertexId v) { return moved.count(v); })) continue;
      const auto hanging = verticesHangingOn(mesh, face);
      if (hanging.empty()) continue;
      auto isMoved = [&](VertexId v) { return moved.count(v) != 0; };
      if (std::all_of(q.begin(), q.end(), isMoved) && std::all_of(hanging.begin(), hanging.end(), isMoved)) continue;
      throw KernelError(std::string(kId) + ": face " + faceName(face) + " has " +
                        count(hanging.size(), "vertex", "vertices") + " hanging on it (vertex " +
                        std::to_string(hanging.front()) +
                        "): moving only part of a non-conforming interface would open a crack. Run make-conforming "
                        "first, or select both sides of the interface");
    }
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
              {.name = "allow-inverted",
               .type = ParamType::Bool,
               .defaultValue = false,
               .help = "accept hexes the move inverts (recorded in the event)"},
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

  std::unordered_set<VertexId> moved;
  std::vector<std::pair<VertexId, Vec3>> moves;
  for (VertexId v : vertices) {
    const Vec3 to = map(mesh.position(v));
    if (!to.allFinite()) throw KernelError(std::string(kId) + ": vertex " + std::to_string(v) + " would move to a non-finite position");
    if (to != mesh.position(v)) moves.emplace_back(v, to), moved.insert(v);
  }
  if (moves.empty())
    throw KernelError(std::string(kId) + ": this transform moves none of the " + count(vertices.size(), "vertex", "vertices") +
                      " (" + what + "); give by=, angle= or factor= a value that moves them");

  std::vector<HexId> around;
  for (const auto& [v, to] : moves) mesh.forEachCorner(v, [&](HexId h, int) { around.push_back(h); });
  std::sort(around.begin(), around.end());
  around.erase(std::unique(around.begin(), around.end()), around.end());
  refuseCracks(mesh, moved, around);

  for (const auto& [v, to] : moves) tx.moveVertex(v, to);
  if (std::get<bool>(p.at("allow-inverted"))) {
    tx.allowInvertedElements();
  } else {
    for (HexId h : around)
      if (!cornersPositive(mesh.cornerPositions(h))) {
        char sj[32];
        std::snprintf(sj, sizeof sj, "%.3g", scaledJacobian(mesh, h));
        throw KernelError(std::string(kId) + ": the move would invert hex " + std::to_string(h) + " (scaled Jacobian " +
                          sj + "); move less, or pass allow-inverted=true to accept inverted hexes");
      }
  }
  const std::string mode = std::get<std::string>(p.at("mode"));
  const std::string verb = mode == "translate" ? "Translate " : mode == "rotate" ? "Rotate " : "Scale ";
  return {verb + count(moves.size(), "vertex", "vertices") + " " + what};
}

std::optional<WorkEstimate> Transform::estimate(const OperatorInput&, const Mesh& mesh) const {
  return WorkEstimate{.newHexes = 0, .newVertices = 0, .liveHexesAfter = mesh.liveHexCount()};
}

}  // namespace hexforge::operators
