// The defects of a target surface that leave it usable, counted for the user
// (TargetReport). Everything is grouping by vertex and sorting small groups of integers, so
// the figures are the same on every run.

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "hexforge/kernel/huge_pages.hpp"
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

// Items keyed by a vertex, grouped by it with a counting sort: linear in the number of
// items, where sorting 3M edge keys of a 1M-triangle surface took most of its load time.
// Within a group the values are sorted (a handful each), so runs of equal values are
// adjacent and the order is fixed.
struct Buckets {
  std::vector<std::uint32_t> start;   // group v is values[start[v] .. start[v + 1])
  std::vector<std::uint64_t> values;

  template <class ForEach>
  Buckets(std::size_t keys, ForEach forEach) : start(keys + 1, 0) {
    forEach([&](std::uint32_t key, std::uint64_t) { ++start[key + 1]; });
    for (std::size_t k = 0; k < keys; ++k) start[k + 1] += start[k];
    values.reserve(start[keys]);
    kernel::adviseHugePages(values.data(), values.capacity() * sizeof(values[0]));
    values.resize(start[keys]);
    std::vector<std::uint32_t> cursor(start.begin(), start.end() - 1);
    forEach([&](std::uint32_t key, std::uint64_t value) { values[cursor[key]++] = value; });
    for (std::size_t k = 0; k < keys; ++k) std::sort(values.begin() + start[k], values.begin() + start[k + 1]);
  }
};

}  // namespace

TargetReport inspectTargetSurface(const TargetSurface& surface) {
  TargetReport report;
  const std::size_t n = surface.points.size();
  for (const Triangle& t : surface.triangles)
    for (std::uint32_t v : t)
      if (v >= n) throw std::invalid_argument("inspectTargetSurface: a triangle names point " + std::to_string(v) + " of " + std::to_string(n));
  for (const Triangle& t : surface.triangles) report.degenerateTriangles += zeroArea(surface, t);

  // Triangles by their smallest corner, valued by the other two: equal values are duplicates.
  const Buckets byFirstCorner(n, [&](auto&& add) {
    for (Triangle t : surface.triangles) {
      std::sort(t.begin(), t.end());
      add(t[0], std::uint64_t(t[1]) << 32 | t[2]);
    }
  });
  for (std::size_t a = 0; a < n; ++a)
    for (std::uint32_t i = byFirstCorner.start[a] + 1; i < byFirstCorner.start[a + 1]; ++i)
      report.duplicateTriangles += byFirstCorner.values[i] == byFirstCorner.values[i - 1];

  // Edges by their smaller end, valued by the larger, once per triangle using them.
  const Buckets edges(n, [&](auto&& add) {
    for (const Triangle& t : surface.triangles)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = t[k], b = t[(k + 1) % 3];
        add(std::min(a, b), std::max(a, b));
      }
  });
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<std::uint8_t> onBoundary(n, 0);
  for (std::uint32_t a = 0; a < n; ++a)
    for (std::uint32_t i = edges.start[a]; i < edges.start[a + 1];) {
      std::uint32_t j = i;
      while (j < edges.start[a + 1] && edges.values[j] == edges.values[i]) ++j;
      if (j - i == 1) {
        const auto b = std::uint32_t(edges.values[i]);
        onBoundary[a] = onBoundary[b] = 1;
        parent[findRoot(parent, a)] = std::uint32_t(findRoot(parent, b));
      } else if (j - i > 2) {
        ++report.nonManifoldEdges;
      }
      i = j;
    }
  for (std::uint32_t v = 0; v < n; ++v) report.boundaryLoops += onBoundary[v] && findRoot(parent, v) == v;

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
