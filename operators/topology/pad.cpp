#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "common/sorted_unique.hpp"
#include "common/interface_vertices.hpp"
#include "common/labels.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/face_geometry.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/quality.hpp"
#include "geometry/geometry_operators.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

constexpr const char* kId = "core.pad";

// Where the copy of a padded vertex goes: the displacement d that moves each padded face
// plane at the vertex inwards by `thickness` (n·d = -thickness for every padded normal, in
// the least-squares sense: a corner of a cube moves by thickness along each axis) while
// staying in every unpadded face plane there (m·d = 0 exactly), so on the patch's border
// the copy slides within the surface beside it and the layer ends flush with it.
Vec3 innerPosition(const Vec3& at, const std::vector<Vec3>& padded, const std::vector<Vec3>& unpadded, double thickness) {
  // The directions the unpadded faces allow: the null space of their normals.
  Eigen::Matrix3d basis = Eigen::Matrix3d::Identity();
  int free = 3;
  if (!unpadded.empty()) {
    Eigen::MatrixXd m(unpadded.size(), 3);
    for (std::size_t i = 0; i < unpadded.size(); ++i) m.row(Eigen::Index(i)) = unpadded[i].transpose();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullV);
    const auto& sv = svd.singularValues();
    int rank = 0;
    for (Eigen::Index k = 0; k < sv.size(); ++k) rank += sv[k] > 1e-9 * sv[0];
    free = 3 - rank;
    basis = svd.matrixV();
    if (free > 0) basis.leftCols(free) = svd.matrixV().rightCols(free);
  }
  if (free == 0) return at - thickness * Vec3(padded.front());  // a corner of the unpadded surface: no room to slide
  Eigen::MatrixXd a(padded.size(), free);
  for (std::size_t i = 0; i < padded.size(); ++i) a.row(Eigen::Index(i)) = padded[i].transpose() * basis.leftCols(free);
  const Eigen::VectorXd b = Eigen::VectorXd::Constant(Eigen::Index(padded.size()), -thickness);
  const Eigen::VectorXd y = a.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(b);
  return at + basis.leftCols(free) * y;
}

}  // namespace

const OperatorDeclaration& Pad::declaration() const {
  static const OperatorDeclaration d{
      .id = kId,
      .label = "Pad",
      .description =
          "Pillowing (Mitchell & Tautges): a layer of new hexes under the selected boundary faces (all of them when "
          "none are selected). Each vertex of those faces gets a copy moved inwards by `thickness`; the existing "
          "hexes move onto the copies and the new layer fills the gap, so the faces stay where they are and the "
          "boundary edges inside the padded region get valence 2 (a cube's valence-1 edges, a notch's valence-3 "
          "ones). On the patch's border the copies slide within the surface beside it.",
      .parameters = {{.name = "thickness",
                      .type = ParamType::Real,
                      .defaultValue = 0.0,
                      .min = 0.0,
                      .max = 1e6,
                      .help = "layer thickness; 0 = a quarter of the padded faces' mean edge length"},
                     {.name = "smoothing",
                      .type = ParamType::Int,
                      .defaultValue = std::int64_t(0),
                      .min = 0.0,
                      .max = 1000.0,
                      .help = "passes of core.smooth (part=interior) over the layer's inner side and the core around "
                              "it (same line search: never inverts, never below 0.2 or what a hex had; the surface "
                              "stays); 0 = none"}},
      .accepts = kSelectBoundaryFaces,
      .selectionRequired = false,
      .shortcut = "P",
  };
  return d;
}

OperatorResult Pad::run(const OperatorInput& input, Transaction& tx) const {
  const Mesh& mesh = tx.mesh();
  std::vector<FaceRef> patch = input.selection.faces.empty() ? mesh.boundaryFaces() : input.selection.faces;
  std::sort(patch.begin(), patch.end(), [](FaceRef a, FaceRef b) { return a.hex != b.hex ? a.hex < b.hex : a.face < b.face; });
  patch.erase(std::unique(patch.begin(), patch.end(), [](FaceRef a, FaceRef b) { return a.hex == b.hex && a.face == b.face; }),
              patch.end());
  double thickness = std::get<double>(input.parameters.at("thickness"));
  if (thickness == 0) {
    double sum = 0;
    for (FaceRef f : patch) sum += averageEdgeLength(mesh, f);
    thickness = 0.25 * sum / double(patch.size());
  }

  // The padded vertices, each with the normals of its padded and unpadded boundary faces.
  std::map<VertexId, std::pair<std::vector<Vec3>, std::vector<Vec3>>> normals;
  auto inPatch = [&](FaceRef f) {
    return std::binary_search(patch.begin(), patch.end(), f,
                              [](FaceRef a, FaceRef b) { return a.hex != b.hex ? a.hex < b.hex : a.face < b.face; });
  };
  for (FaceRef f : patch)
    for (VertexId v : mesh.faceVertices(f)) normals[v];
  for (auto& entry : normals) {
    // Not a structured binding: clang 14 cannot capture one in a lambda.
    const VertexId v = entry.first;
    auto& ns = entry.second;
    mesh.forEachCorner(v, [&](HexId h, int) {
      for (std::uint8_t k = 0; k < 6; ++k) {
        const FaceRef f{h, k};
        if (!mesh.isBoundaryFace(f)) continue;
        const auto q = mesh.faceVertices(f);
        if (std::find(q.begin(), q.end(), v) == q.end()) continue;
        (inPatch(f) ? ns.first : ns.second).push_back(faceNormal(mesh, f));
      }
    });
  }

  // The copy of a border vertex stays in the unpadded faces' planes; where one of them
  // continues the padded faces' plane the copy cannot go inwards at all, and the layer
  // would be flat there: say so instead of reporting an inverted hex.
  for (const auto& [v, ns] : normals) {
    Vec3 n = Vec3::Zero();
    for (const Vec3& x : ns.first) n += x;
    n.normalize();
    for (const Vec3& m : ns.second)
      if (m.dot(n) > 0.999)
        throw KernelError(std::string(kId) + ": the padded faces end in the middle of a flat surface (at vertex " +
                          std::to_string(v) +
                          ", a face beside them continues their plane), where a layer cannot end flush; pad up to a "
                          "sharp edge (the whole side), or the whole boundary");
  }

  // A padded vertex on a non-conforming interface would leave what hangs there behind.
  std::vector<VertexId> padded;
  padded.reserve(normals.size());
  for (const auto& entry : normals) padded.push_back(entry.first);
  refuseAtNonConformingInterface(mesh, padded, kId, "the padded faces meet");

  // Every hex at a padded vertex moves onto the copies: all of them, so faces they share
  // stay shared.
  std::vector<HexId> moved;
  for (const auto& [v, ns] : normals) mesh.forEachCorner(v, [&](HexId h, int) { moved.push_back(h); });
  moved = sortedUnique(std::move(moved));
  tx.reserve(normals.size(), moved.size() + patch.size());

  std::map<VertexId, VertexId> copy;
  for (const auto& [v, ns] : normals) copy[v] = tx.addVertex(innerPosition(mesh.position(v), ns.first, ns.second, thickness));
  std::size_t f = 0;
  for (HexId h : moved) {
    HexVertices inner = mesh.vertices(h);
    for (VertexId& v : inner)
      if (auto it = copy.find(v); it != copy.end()) v = it->second;
    std::vector<FaceRef> faces;
    for (; f < patch.size() && patch[f].hex == h; ++f) faces.push_back(patch[f]);
    std::vector<std::array<VertexId, 4>> outer;
    for (FaceRef face : faces) outer.push_back(mesh.faceVertices(face));
    tx.removeHex(h);
    std::vector<HexId> out{tx.addHex(inner)};
    // The layer hex: the copies below, the face above, both wound outwards.
    for (const auto& q : outer)
      out.push_back(tx.addHex({copy.at(q[0]), copy.at(q[1]), copy.at(q[2]), copy.at(q[3]), q[0], q[1], q[2], q[3]}));
    tx.addOperation(kId, {h}, std::move(out));
  }
  for (HexId h = mesh.hexCount() - HexId(moved.size() + patch.size()); h < mesh.hexCount(); ++h)
    if (mesh.isLive(h) && !cornersPositive(mesh.cornerPositions(h))) {
      throw KernelError(std::string(kId) + ": a layer " + number(thickness, "%g") + " thick inverts hex " + std::to_string(h) +
                        " (too thick for the hexes under the faces, or a padded vertex where the surface folds); use "
                        "a smaller thickness");
    }
  std::string label = "Pad " + count(patch.size(), "face", "faces");
  if (const auto passes = std::get<std::int64_t>(input.parameters.at("smoothing")); passes > 0) {
    // The layer's inner side and the core around it relax together (the copies alone would
    // only be pulled back towards the faces above them); the surface stays where it is.
    std::vector<VertexId> copies;
    for (const auto& entry : copy) copies.push_back(entry.second);
    Selection inner;
    for (HexId h : mesh.hexesAroundVertices(copies))
      for (VertexId v : mesh.vertices(h)) inner.vertices.push_back(v);
    inner.vertices = sortedUnique(std::move(inner.vertices));
    const Smooth smooth;
    const Parameters p =
        completeParameters(smooth.declaration(), {{"iterations", passes}, {"part", std::string("interior")}});
    try {
      label += ", " + smooth.run(OperatorInput{p, inner, input.dag, input.progress, input.state}, tx).label;
    } catch (const KernelError&) {
      label += ", the layer already as smooth as the line search allows";  // nothing could move: as padded
    }
  }
  return {label};
}

std::optional<WorkEstimate> Pad::estimate(const OperatorInput& input, const Mesh& mesh) const {
  const std::size_t faces = input.selection.faces.empty() ? mesh.boundaryFaces().size() : input.selection.faces.size();
  return WorkEstimate{.newHexes = 2 * faces, .newVertices = 4 * faces, .liveHexesAfter = mesh.liveHexCount() + faces};
}

}  // namespace hexforge::operators
