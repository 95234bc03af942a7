#include "untangle/untangle_region.hpp"

#include <algorithm>
#include <cstdint>

#include "common/interface_vertices.hpp"
#include "hexforge/kernel/hex_tables.hpp"

namespace hexforge::operators {

using namespace kernel;

UntangleRegion untangleRegion(const Mesh& mesh, const Selection& selection, bool freeBoundary) {
  UntangleRegion out;
  std::vector<std::uint8_t> inRegion(mesh.hexCount(), 0);
  if (selection.hexes.empty()) {
    for (HexId h = 0; h < mesh.hexCount(); ++h)
      if (mesh.isLive(h)) out.hexes.push_back(h), inRegion[h] = 1;
  } else {
    out.hexes = selection.hexes;
    std::sort(out.hexes.begin(), out.hexes.end());
    out.hexes.erase(std::unique(out.hexes.begin(), out.hexes.end()), out.hexes.end());
    for (HexId h : out.hexes) inRegion[h] = 1;
  }
  // 0: not in the region, 1: a vertex of it, 2: pinned (on the region's boundary).
  std::vector<std::uint8_t> role(mesh.vertexCount(), 0);
  for (HexId h : out.hexes) {
    for (VertexId v : mesh.vertices(h))
      if (role[v] == 0) role[v] = 1;
    for (std::uint8_t f = 0; f < 6; ++f) {
      const FaceRef face{h, f};
      const FaceRef other = mesh.neighbor(face);
      const bool pins = other.valid() ? !inRegion[other.hex] : !freeBoundary;
      if (!pins) continue;
      for (VertexId v : mesh.faceVertices(face)) role[v] = 2;
    }
  }
  // With the boundary fixed they are pinned already (an interface's faces are unpaired).
  if (freeBoundary)
    for (VertexId v : interfaceVertices(mesh)) role[v] = 2;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (role[v] == 1) out.free.push_back(v);
  return out;
}

std::vector<VertexId> freeVerticesNear(const Mesh& mesh, const std::vector<HexId>& hexes,
                                       const std::vector<std::uint8_t>& isFree, int rings) {
  std::vector<std::uint8_t> reached(mesh.vertexCount(), 0);
  std::vector<VertexId> all, frontier;
  for (HexId h : hexes)
    for (VertexId v : mesh.vertices(h))
      if (!reached[v]) reached[v] = 1, frontier.push_back(v);
  all = frontier;
  for (int r = 0; r < rings && !frontier.empty(); ++r) {
    std::vector<VertexId> next;
    for (VertexId v : frontier)
      mesh.forEachCorner(v, [&](HexId h, int) {
        for (VertexId w : mesh.vertices(h))
          if (!reached[w]) reached[w] = 1, next.push_back(w);
      });
    all.insert(all.end(), next.begin(), next.end());
    frontier = std::move(next);
  }
  std::vector<VertexId> out;
  for (VertexId v : all)
    if (isFree[v]) out.push_back(v);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace hexforge::operators
