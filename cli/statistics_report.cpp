#include "statistics_report.hpp"

#include <cmath>
#include <cstdio>

namespace hexforge::cli {

namespace {
nlohmann::json finiteOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json statisticsJson(const kernel::MeshStatistics& s) {
  nlohmann::json boundary = nlohmann::json::array();
  for (const auto& b : s.boundaryComponents)
    boundary.push_back({{"faces", b.faces}, {"vertices", b.vertices}, {"edges", b.edges}, {"genus", b.genus}});
  return {
      {"V", s.vertices},
      {"H", s.hexes},
      {"E", s.edges},
      {"F", s.faces},
      {"boundary_faces", s.boundaryFaces},
      {"components", s.components},
      {"cavities", s.cavities},
      {"euler_characteristic", s.eulerCharacteristic},
      {"genus", s.genusUndefined.empty() ? nlohmann::json(s.genus) : nlohmann::json(nullptr)},
      {"genus_undefined", s.genusUndefined.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.genusUndefined)},
      {"boundary_components", boundary},
      {"blocks", s.blocks},
      {"singular_vertices", s.singularVertices},
      {"singular_edges", s.singularEdges},
      {"singular_boundary_edges", s.singularBoundaryEdges},
      {"edge_valences", s.edgeValences},
      {"sj", {{"min", finiteOrNull(s.sjMin)}, {"max", finiteOrNull(s.sjMax)}, {"avg", finiteOrNull(s.sjAvg)}}},
      {"degenerate_hexes", s.degenerateHexes},
      {"hanging_vertices", s.hangingVertices},
      {"inverted_hexes", s.invertedHexes},
      {"nonmanifold_faces", s.nonManifoldFaces},
      {"coincident_vertex_pairs", s.coincidentVertexPairs},
  };
}

std::string statisticsTable(const kernel::MeshStatistics& s) {
  std::string out;
  // No fixed-size line buffer: a long value (the reason the genus is undefined) is kept whole.
  auto row = [&out](const std::string& label, const std::string& value) {
    out += "  " + label + std::string(label.size() < 22 ? 22 - label.size() : 0, ' ') + " " + value + "\n";
  };
  auto num = [](auto v) { return std::to_string(v); };
  std::string valences;
  for (int v : s.edgeValences) valences += (valences.empty() ? "" : "/") + std::to_string(v);
  std::string genusPerSurface;
  for (const auto& b : s.boundaryComponents) genusPerSurface += (genusPerSurface.empty() ? "" : ", ") + num(b.genus);
  char sj[128];
  std::snprintf(sj, sizeof sj, "min %.4f  max %.4f  avg %.4f", s.sjMin, s.sjMax, s.sjAvg);
  row("vertices (#V)", num(s.vertices));
  row("hexes (#H)", num(s.hexes));
  row("components", num(s.components));
  row("cavities", num(s.cavities));
  if (s.genusUndefined.empty())
    row("genus (G = 1 - chi)", num(s.genus) + (s.boundaryComponents.size() > 1 ? "  (per surface: " + genusPerSurface + ")" : ""));
  else
    row("genus (G = 1 - chi)", "undefined: " + s.genusUndefined);
  row("blocks (#B)", num(s.blocks));
  row("singular vertices", num(s.singularVertices));
  row("singular edges", num(s.singularEdges) + "  (" + num(s.singularBoundaryEdges) + " on the boundary)");
  row("edge valences", valences.empty() ? "-" : valences);
  if (s.hexes == 0) row("scaled Jacobian", "-");
  else if (s.degenerateHexes == s.hexes) row("scaled Jacobian", "undefined: every hex is degenerate (coordinates too large or collapsed)");
  else row("scaled Jacobian", std::string(sj) + (s.degenerateHexes ? "  (" + num(s.degenerateHexes) + " degenerate hexes left out)" : std::string()));
  row("hanging vertices", num(s.hangingVertices));
  row("inverted hexes", num(s.invertedHexes));
  row("non-manifold faces", num(s.nonManifoldFaces));
  row("coincident vertices", num(s.coincidentVertexPairs) + (s.coincidentVertexPairs ? " pairs (a crack)" : ""));
  return out;
}

}  // namespace hexforge::cli
