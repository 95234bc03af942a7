#include <algorithm>
#include <array>
#include <cstdio>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "common/flat_hash_map.hpp"
#include "common/interface_vertices.hpp"
#include "common/labels.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

constexpr const char* kId = "core.loop-cut";

// The four edges of a hex along each local axis, each from its lower to its upper corner
// (the corner lattice's coordinate `axis` 0 → 1), and the two children of a cut across
// that axis as corner lists in which 8 + i stands for the new vertex on edge i: generated
// from the lattice, so the tables cannot disagree with the corner order.
struct AxisCut {
  std::array<std::array<int, 2>, 4> edges{};
  std::array<std::array<int, 8>, 2> children{};
};

constexpr int cornerAt(std::array<int, 3> p) {
  for (int c = 0; c < 8; ++c)
    if (hex::kCornerLattice[c] == p) return c;
  return -1;
}

constexpr AxisCut makeAxisCut(int axis) {
  AxisCut cut;
  int n = 0;
  for (int c = 0; c < 8; ++c)
    if (hex::kCornerLattice[c][axis] == 0) {
      auto up = hex::kCornerLattice[c];
      up[axis] = 1;
      cut.edges[n++] = {c, cornerAt(up)};
    }
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 8; ++c) {
      auto low = hex::kCornerLattice[c];
      low[axis] = 0;
      int slot = 0;
      while (cut.edges[slot][0] != cornerAt(low)) ++slot;
      // The lower child keeps the lower corners; its upper ones are the cut points.
      cut.children[k][c] = hex::kCornerLattice[c][axis] == k ? c : 8 + slot;
    }
  return cut;
}

constexpr std::array<AxisCut, 3> kAxisCuts = {makeAxisCut(0), makeAxisCut(1), makeAxisCut(2)};

using Edge = std::pair<VertexId, VertexId>;  // oriented: the cut is at `ratio` from first
Edge key(VertexId a, VertexId b) { return a < b ? Edge{a, b} : Edge{b, a}; }

struct SheetHex {
  HexId hex;
  int axis;
};

// Every edge parallel to `seed` (around it in a hex, opposite it there, and so on),
// oriented consistently where the sheet allows, and the hexes they cross.
struct Sheet {
  // (key(a, b), whether a→b is the sheet's direction), ascending by key.
  std::vector<std::pair<Edge, bool>> forward;
  std::vector<SheetHex> hexes;
  bool oneSided = false;
};

std::uint64_t packed(const Edge& e) { return (std::uint64_t(e.first) << 32) | e.second; }
constexpr std::uint64_t kNoEdge = ~std::uint64_t(0);

Sheet walkSheet(const Mesh& mesh, const Edge& seed) {
  Sheet out;
  auto& sheet = out.hexes;
  // Hash maps, not ordered ones: a 100×100 sheet makes ~10K of each lookup; the result's
  // order comes from sorting the edges at the end.
  FlatHashMap<std::uint64_t, std::uint8_t, IdHash> forward(kNoEdge);
  FlatHashMap<std::uint64_t, std::int8_t, IdHash> axisOf(kNoEdge);
  std::vector<std::pair<Edge, bool>> edges;
  std::deque<Edge> queue;
  const Edge first = key(seed.first, seed.second);
  forward.insert(packed(first), seed.first < seed.second);
  edges.push_back({first, seed.first < seed.second});
  queue.push_back(seed);
  while (!queue.empty()) {
    const auto [u, v] = queue.front();
    queue.pop_front();
    for (HexId h : mesh.hexesAroundEdge(u, v)) {
      const int cu = mesh.cornerOf(h, u), cv = mesh.cornerOf(h, v);
      int axis = -1, slot = -1;
      bool lowerFirst = true;
      for (int a = 0; a < 3 && axis < 0; ++a)
        for (int i = 0; i < 4; ++i) {
          const auto& e = kAxisCuts[a].edges[i];
          if ((e[0] == cu && e[1] == cv) || (e[0] == cv && e[1] == cu)) axis = a, slot = i, lowerFirst = e[0] == cu;
        }
      if (axis < 0) throw KernelError(std::string(kId) + ": " + std::to_string(u) + "-" + std::to_string(v) + " is not an edge of hex " + std::to_string(h));
      if (const std::int8_t* seen = axisOf.find(h)) {
        if (*seen != axis)
          throw KernelError(std::string(kId) + ": the sheet crosses hex " + std::to_string(h) +
                            " twice, in two directions (it intersects itself); a loop cut cannot split it");
        continue;
      }
      axisOf.insert(h, std::int8_t(axis));
      sheet.push_back({h, axis});
      const auto& corners = mesh.vertices(h);
      for (int i = 0; i < 4; ++i) {
        if (i == slot) continue;
        const auto& e = kAxisCuts[axis].edges[i];
        // u→v runs lower→upper in this hex exactly when lowerFirst: its parallels too.
        const VertexId a = corners[lowerFirst ? e[0] : e[1]], b = corners[lowerFirst ? e[1] : e[0]];
        const Edge k = key(a, b);
        if (const std::uint8_t* known = forward.find(packed(k))) {
          if ((*known != 0) != (a < b)) out.oneSided = true;
          continue;
        }
        forward.insert(packed(k), a < b);
        edges.push_back({k, a < b});
        queue.push_back({a, b});
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  out.forward = std::move(edges);
  return out;
}

}  // namespace

const OperatorDeclaration& LoopCut::declaration() const {
  static const OperatorDeclaration d{
      .id = kId,
      .label = "Loop cut",
      .description =
          "Splits in two every hex of the sheet the selected edge crosses (the hexes around it, around the edges "
          "opposite it in them, and so on to the boundary or around a loop), across the edge's direction at `ratio` "
          "from its first vertex. HexBox's split plane; Blender's loop cut. The mesh stays conforming.",
      .parameters = {{.name = "ratio",
                      .type = ParamType::Real,
                      .defaultValue = 0.5,
                      .min = 0.01,
                      .max = 0.99,
                      .help = "where each edge of the sheet is cut, from the selected edge's first vertex's side"}},
      .accepts = kSelectEdges,
      .selectionRequired = true,
      .shortcut = "Ctrl+R",
  };
  return d;
}

OperatorResult LoopCut::run(const OperatorInput& input, Transaction& tx) const {
  const Mesh& mesh = tx.mesh();
  if (input.selection.edges.size() != 1)
    throw KernelError(std::string(kId) + ": select one edge (" + std::to_string(input.selection.edges.size()) +
                      " selected); each edge makes its own cut");
  const double ratio = std::get<double>(input.parameters.at("ratio"));

  const Sheet sheetWalk = walkSheet(mesh, input.selection.edges.front());
  const auto& forward = sheetWalk.forward;
  std::vector<SheetHex> sheet = sheetWalk.hexes;
  const bool oneSided = sheetWalk.oneSided;
  if (oneSided && ratio != 0.5)
    throw KernelError(std::string(kId) + ": the sheet is one-sided (a Möbius band: its edges cannot all be cut from "
                      "the same side); use ratio=0.5");

  // A non-conforming interface on the sheet would get new hanging points: refuse.
  std::vector<VertexId> onSheet;
  onSheet.reserve(2 * forward.size());
  for (const auto& entry : forward) onSheet.push_back(entry.first.first), onSheet.push_back(entry.first.second);
  refuseAtNonConformingInterface(mesh, onSheet, kId, "the sheet meets");

  tx.reserve(forward.size(), 2 * sheet.size());
  FlatHashMap<std::uint64_t, VertexId, IdHash> cutPoint(kNoEdge);
  cutPoint.reserve(forward.size());
  for (const auto& [e, isForward] : forward) {
    const VertexId from = isForward ? e.first : e.second, to = isForward ? e.second : e.first;
    const Vec3 at = mesh.position(from) + ratio * (mesh.position(to) - mesh.position(from));
    cutPoint.insert(packed(e), tx.addVertex(at));
  }
  std::sort(sheet.begin(), sheet.end(), [](const SheetHex& a, const SheetHex& b) { return a.hex < b.hex; });
  for (const SheetHex& s : sheet) {
    const HexVertices corners = mesh.vertices(s.hex);
    std::array<VertexId, 12> ids{};
    for (int c = 0; c < 8; ++c) ids[c] = corners[c];
    for (int i = 0; i < 4; ++i) {
      const auto& e = kAxisCuts[s.axis].edges[i];
      ids[8 + i] = *cutPoint.find(packed(key(corners[e[0]], corners[e[1]])));
    }
    tx.removeHex(s.hex);
    std::vector<HexId> children;
    for (const auto& child : kAxisCuts[s.axis].children) {
      HexVertices hv;
      for (int c = 0; c < 8; ++c) hv[c] = ids[child[c]];
      children.push_back(tx.addHex(hv));
    }
    tx.addOperation(kId, {s.hex}, std::move(children));
  }
  return {"Loop cut: " + count(sheet.size(), "hex", "hexes") + " split at " + number(ratio, "%g")};
}

std::optional<WorkEstimate> LoopCut::estimate(const OperatorInput& input, const Mesh& mesh) const {
  if (input.selection.edges.size() != 1) return std::nullopt;
  try {
    const Sheet sheet = walkSheet(mesh, input.selection.edges.front());  // a walk of the sheet alone
    return WorkEstimate{.newHexes = 2 * sheet.hexes.size(), .newVertices = sheet.forward.size(),
                        .liveHexesAfter = mesh.liveHexCount() + sheet.hexes.size()};
  } catch (const KernelError&) {
    return std::nullopt;  // run() will say why
  }
}

}  // namespace hexforge::operators
