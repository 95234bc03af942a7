#pragma once
// The statistics of the HexBox paper's Table 1 plus validity diagnostics. The counting
// conventions (valence, singular edges and vertices, genus, blocks) are documented in
// docs/statistics.md and reproduce the paper's numbers.

#include <cstddef>
#include <string>
#include <vector>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::kernel {

class Mesh;
struct BuildReport;

struct BoundaryComponent {
  std::size_t faces = 0;
  std::size_t vertices = 0;
  std::size_t edges = 0;
  long genus = 0;  // (2 - chi) / 2 of that closed surface
};

struct MeshStatistics {
  std::size_t vertices = 0;  // referenced by live hexes
  std::size_t hexes = 0;
  std::size_t edges = 0;
  std::size_t faces = 0;
  std::size_t boundaryFaces = 0;
  std::size_t components = 0;
  std::size_t cavities = 0;
  long eulerCharacteristic = 0;
  long genus = 0;  // 1 - chi; negative with cavities or several components
  // Why genus, cavities and the boundary components are not the solid's (hanging or
  // coincident vertices, non-manifold faces); empty when they are.
  std::string genusUndefined;
  std::vector<BoundaryComponent> boundaryComponents;
  std::size_t blocks = 0;
  std::size_t singularVertices = 0;
  std::size_t singularEdges = 0;
  std::size_t singularBoundaryEdges = 0;
  std::vector<int> edgeValences;  // sorted, distinct
  double sjMin = 0, sjMax = 0, sjAvg = 0;  // over the hexes with a finite scaled Jacobian (NaN: none)
  std::size_t degenerateHexes = 0;  // scaled Jacobian not finite: collapsed, or coordinates near overflow
  std::size_t hangingVertices = 0;
  std::size_t invertedHexes = 0;  // some corner determinant <= 0
  std::size_t nonManifoldFaces = 0;  // quads shared by more than two hexes (lenient imports)
  std::size_t coincidentVertexPairs = 0;  // distinct vertices at the same place: a crack
};

MeshStatistics computeStatistics(const Mesh& mesh, const BuildReport* report = nullptr);

// The part of computeStatistics a window shows after every edit: the scaled Jacobian
// range, the boundary faces and the hanging vertices, by the same code (computeStatistics
// takes these figures from it), without edges, valences, genus and blocks — a fraction
// of its time, still O(hexes).
struct QualitySummary {
  std::size_t hexes = 0;
  std::size_t boundaryFaces = 0;
  double sjMin = 0, sjMax = 0, sjAvg = 0;  // as MeshStatistics (NaN: no finite one)
  std::size_t degenerateHexes = 0;
  std::size_t invertedHexes = 0;
  std::vector<VertexId> hangingVertices;  // ascending (findHangingVertices)
};
QualitySummary computeQualitySummary(const Mesh& mesh);

// Vertices lying on a boundary quad (interior or edge) of which they are not a corner:
// the T-junctions left by local refinement. Ascending ids.
std::vector<VertexId> findHangingVertices(const Mesh& mesh);
// Each (vertex, boundary quad it hangs on), by quad ascending.
struct HangingVertex {
  VertexId vertex;
  FaceRef face;
};
std::vector<HangingVertex> findHangingVertexFaces(const Mesh& mesh);
// Only the pairs whose quad meets the box [lo, hi]: every pair with the vertex, or a corner
// of the quad, inside the box is among them. For an operator asking whether what it
// touches meets an interface: the scan then probes the quads near it, not all.
std::vector<HangingVertex> findHangingVertexFaces(const Mesh& mesh, const Vec3& lo, const Vec3& hi);

// The same test for one face, local (interfaces.hpp: the finer faces lying on it and
// the vertices on its edges, walked from its corners): what an operator that promises
// conformity checks on the faces it left open. Ascending.
std::vector<VertexId> verticesHangingOn(const Mesh& mesh, FaceRef face);

}  // namespace hexforge::kernel
