#pragma once
// Helpers for the operator tests: checked application through the document, volumes,
// and finding elements by position (tests name what they mean, not ids).

#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <string>

#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/face_geometry.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/kernel/invariants.hpp"
#include "hexforge/kernel/statistics.hpp"

namespace hexforge::operators::test {

using namespace hexforge::kernel;

inline const ApplyOptions kChecked{.plugin = "core-test@0", .timeMs = 0, .checkWholeMesh = true};

// Applies with the whole-mesh invariant check, then checks the DAG against the mesh.
inline Document::ApplyResult applyChecked(Document& doc, const Operator& op, const Parameters& params,
                                          const Selection& selection) {
  auto result = doc.apply(op, params, selection, kChecked);
  const auto dagProblems = doc.dag().checkConsistency(doc.mesh());
  EXPECT_TRUE(dagProblems.empty()) << dagProblems.front();
  const auto meshProblems = checkInvariants(doc.mesh());
  EXPECT_TRUE(meshProblems.empty()) << meshProblems.front();
  return result;
}

inline Selection hexes(std::vector<HexId> ids) { return Selection{std::move(ids), {}, {}, {}}; }
inline Selection faces(std::vector<FaceRef> refs) { return Selection{{}, std::move(refs), {}, {}}; }
inline Selection vertices(std::vector<VertexId> ids) { return Selection{{}, {}, {}, std::move(ids)}; }

// Signed volume by six tetrahedra around the diagonal 0-6; exact when the faces are planar.
inline double hexVolume(const std::array<Vec3, 8>& p) {
  static constexpr int kTets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  double v = 0;
  for (const auto& t : kTets) v += (p[t[1]] - p[t[0]]).dot((p[t[2]] - p[t[0]]).cross(p[t[3]] - p[t[0]])) / 6.0;
  return v;
}

inline double meshVolume(const Mesh& m) {
  double v = 0;
  for (HexId h = 0; h < m.hexCount(); ++h)
    if (m.isLive(h)) v += hexVolume(m.cornerPositions(h));
  return v;
}

// An affine image of a grid (stretched and sheared): every hex a parallelepiped, so
// trilinear refinement is exact and volumes must be preserved to rounding.
inline HexSoup shearedGrid(int nx, int ny, int nz) {
  HexSoup soup = makeGrid(nx, ny, nz);
  for (Vec3& p : soup.points) p = Vec3(1.5 * p.x() + 0.3 * p.y(), 0.7 * p.y() + 0.2 * p.z(), 1.1 * p.z() + 0.1 * p.x());
  return soup;
}

inline std::optional<VertexId> liveVertexAt(const Mesh& m, const Vec3& p, double tolerance = 1e-9) {
  for (VertexId v = 0; v < m.vertexCount(); ++v)
    if (m.isVertexLive(v) && (m.position(v) - p).norm() <= tolerance) return v;
  return std::nullopt;
}

inline VertexId vertexAt(const Mesh& m, const Vec3& p) {
  const auto v = liveVertexAt(m, p);
  if (!v) throw KernelError("test: no live vertex at (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                            std::to_string(p.z()) + ")");
  return *v;
}

// The boundary face whose centroid is `c` and whose outward normal is `n`.
inline FaceRef boundaryFaceAt(const Mesh& m, const Vec3& c, const Vec3& n, double tolerance = 1e-6) {
  for (const FaceRef& f : m.boundaryFaces())
    if ((faceCentroid(m, f) - c).norm() <= tolerance && faceNormal(m, f).dot(n.normalized()) > 1 - 1e-6) return f;
  throw KernelError("test: no boundary face with that centroid and normal");
}

// Expects `fn` to throw KernelError whose message contains every one of `parts`, and the
// document to be unchanged.
template <class Fn>
void expectRefusal(Document& doc, Fn&& fn, std::initializer_list<std::string> parts) {
  const Mesh before = doc.mesh();
  const std::size_t events = doc.history().size();
  try {
    fn();
    ADD_FAILURE() << "expected a refusal";
  } catch (const KernelError& e) {
    for (const auto& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
  EXPECT_TRUE(doc.mesh() == before);
  EXPECT_EQ(doc.history().size(), events);
}

// Undo restores the state bit for bit, and applying again from there gives the same
// state again (ids, coordinates, liveness).
template <class Fn>
void expectUndoAndReplayExact(Document& doc, Fn&& apply) {
  const Mesh before = doc.mesh();
  apply();
  const Mesh after = doc.mesh();
  doc.undo();
  EXPECT_TRUE(doc.mesh() == before);
  apply();
  EXPECT_TRUE(doc.mesh() == after);
}

}  // namespace hexforge::operators::test
