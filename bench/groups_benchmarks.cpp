// Group upkeep: a local edit (refine 3×3×3 of one hex on the top of the 1M grid, and its
// undo) costs the same with 10 groups around it as without: the upkeep follows the edit
// (the hex is in a block, its top face in a side set), not the groups' sizes. Target:
// grouped / plain ≤ 1.2.

#include <algorithm>

#include "groups/group_operators.hpp"
#include "harness.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/grid.hpp"
#include "refine/refine_operators.hpp"

namespace hexforge::bench {
namespace {

using namespace hexforge::kernel;

const operators::Refine3 kRefine3;
const operators::GroupAdd kGroupAdd;

// Five blocks as slabs along z, four side sets (the top, the bottom, two sides), a node
// set of the top's vertices: 10 groups covering the whole mesh.
void addTenGroups(Document& doc, int n) {
  const Mesh& m = doc.mesh();
  for (int b = 0; b < 5; ++b) {
    Selection s;
    for (int z = b * n / 5; z < (b + 1) * n / 5; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) s.hexes.push_back(HexId(x + n * (y + n * z)));
    doc.apply(kGroupAdd, {{"name", "block" + std::to_string(b)}}, s);
  }
  const auto boundary = m.boundaryFaces();
  const char* names[4] = {"top", "bottom", "west", "east"};
  const int faces[4] = {1, 0, 5, 3};
  Selection nodes;
  for (int k = 0; k < 4; ++k) {
    Selection s;
    for (FaceRef f : boundary)
      if (f.face == faces[k]) s.faces.push_back(f);
    if (k == 0)
      for (FaceRef f : s.faces)
        for (VertexId v : m.faceVertices(f)) nodes.vertices.push_back(v);
    doc.apply(kGroupAdd, {{"name", std::string(names[k])}}, s);
  }
  std::sort(nodes.vertices.begin(), nodes.vertices.end());
  nodes.vertices.erase(std::unique(nodes.vertices.begin(), nodes.vertices.end()), nodes.vertices.end());
  doc.apply(kGroupAdd, {{"name", std::string("lid-nodes")}}, nodes);
}

Register groupUpkeep("groups.local_edit", [](const Context& ctx) {
  const int n = ctx.quick ? 16 : 100, runs = ctx.quick ? 3 : 21;
  const HexId top = HexId(n / 2 + n * (n / 2 + n * (n - 1)));
  std::vector<Result> out;
  double medians[2] = {0, 0};
  for (int grouped = 0; grouped < 2; ++grouped) {
    Document doc(makeGrid(n, n, n), "grid", 0);
    if (grouped) addTenGroups(doc, n);
    const std::size_t hexes = doc.mesh().liveHexCount();
    bool applied = false;
    auto ensure = [&](bool wanted) {
      if (applied == wanted) return;
      if (wanted) doc.apply(kRefine3, {}, Selection{{top}, {}, {}, {}});
      else doc.undo();
      applied = wanted;
    };
    ensure(true);
    Result r{grouped ? "groups.local_edit.grouped" : "groups.local_edit.plain", hexes, "ms", {}};
    // Apply and undo as one sample: the user's edit and its way back.
    r.samples = timeRuns(runs, [&] { ensure(false); }, [&] {
      ensure(true);
      ensure(false);
    });
    std::vector<double> sorted = r.samples;
    std::sort(sorted.begin(), sorted.end());
    medians[grouped] = sorted[sorted.size() / 2];
    out.push_back(std::move(r));
  }
  out.push_back({"groups.local_edit.ratio", out.front().size, "ratio", {medians[1] / medians[0]}});
  return out;
});

}  // namespace
}  // namespace hexforge::bench
