// The defects of a target surface that leave it usable, counted for the user
// (TargetReport). Everything is sorting flat keys, so the figures are the same on every run.

#include <algorithm>
#include <numeric>

#include "hexforge/storage/target_surface.hpp"

namespace hexforge::storage {

namespace {

using Triangle = std::array<std::uint32_t, 3>;

// A triangle is degenerate when the sine of its angle at the first corner is below 1e-12
// (zero-length edges included): exactly collinear float corners give a cross product of
// rounding size, not zero, so an exact test would miss them.
bool zeroArea(const TargetSurface& s, const Triangle& t) {
  const kernel::Vec3 e1 = s.points[t[1]] - s.points[t[0]];
  const kernel::Vec3 e2 = s.points[t[2]] - s.points[t[0]];
  return e1.cross(e2).norm() <= 1e-12 * e1.norm() * e2.norm();
}

std::size_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

TargetReport inspectTargetSurface(const TargetSurface& surface) {
  TargetReport report;
  for (const Triangle& t : surface.triangles) report.degenerateTriangles += zeroArea(surface, t);

  std::vector<Triangle> sorted(surface.triangles);
  for (Triangle& t : sorted) std::sort(t.begin(), t.end());
  std::sort(sorted.begin(), sorted.end());
  report.duplicateTriangles = std::size_t(sorted.end() - std::unique(sorted.begin(), sorted.end()));

  // Each edge as (smaller << 32 | larger), once per triangle using it.
  std::vector<std::uint64_t> edges;
  edges.reserve(surface.triangles.size() * 3);
  for (const Triangle& t : surface.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      edges.push_back(std::uint64_t(std::min(a, b)) << 32 | std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  std::vector<std::uint32_t> parent(surface.points.size());
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<std::uint8_t> onBoundary(surface.points.size(), 0);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) {
      const auto a = std::uint32_t(edges[i] >> 32), b = std::uint32_t(edges[i]);
      onBoundary[a] = onBoundary[b] = 1;
      parent[findRoot(parent, a)] = std::uint32_t(findRoot(parent, b));
    } else if (j - i > 2) {
      ++report.nonManifoldEdges;
    }
    i = j;
  }
  for (std::uint32_t v = 0; v < parent.size(); ++v) report.boundaryLoops += onBoundary[v] && findRoot(parent, v) == v;

  if (report.boundaryLoops)
    report.notes.push_back(plural(report.boundaryLoops, "hole (boundary loop)", "holes (boundary loops)") +
                           ": the surface is not closed");
  if (report.nonManifoldEdges)
    report.notes.push_back(plural(report.nonManifoldEdges, "non-manifold edge", "non-manifold edges") +
                           " (used by three or more triangles)");
  if (report.degenerateTriangles)
    report.notes.push_back(plural(report.degenerateTriangles, "degenerate (zero-area) triangle", "degenerate (zero-area) triangles"));
  if (report.duplicateTriangles)
    report.notes.push_back(plural(report.duplicateTriangles, "duplicate triangle", "duplicate triangles") +
                           " (same corners as an earlier one)");
  return report;
}

}  // namespace hexforge::storage
