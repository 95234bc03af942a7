#include "vtk_groups.hpp"

#include <charconv>
#include <cmath>

#include "hexforge/kernel/huge_pages.hpp"
#include "hexforge/kernel/quality.hpp"
#include "hexforge/storage/vtk.hpp"

namespace hexforge::storage {

namespace detail {

namespace {

// A number from the file for a message, whatever its size (no integer cast to overflow).
std::string numberText(double v) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
}

bool wholeIn(const std::vector<double>& values, double lo, double hi) {
  for (double v : values)
    if (!(v >= lo && v <= hi) || v != std::floor(v)) return false;
  return true;
}

}  // namespace

GroupedSoup groupedFromVtk(VtkRead read) {
  GroupedSoup out;
  kernel::reserveHuge(out.soup.points, read.points.size());
  for (const auto& p : read.points) out.soup.points.emplace_back(p[0], p[1], p[2]);
  out.soup.hexes = std::move(read.hexes);
  out.notes = std::move(read.notes);
  auto ignored = [&out](const VtkArray& a, const char* where) {
    out.notes.push_back("ignored " + std::string(where) + " data '" + a.name + "' (" + a.type +
                        (a.components == 1 ? "" : ", " + std::to_string(a.components) + " components") +
                        "): not a Hexforge group array");
  };
  for (const auto& a : read.cellArrays) {
    if (a.name == "scaled_jacobian" && a.components == 1) continue;
    if (a.name.empty()) {
      out.notes.push_back("ignored a cell data array without a name");
      continue;
    }
    if (a.components == 1 && a.type == "UInt8" && wholeIn(a.values, 0, 1)) {
      FileGroup g{.name = a.name, .kind = FileGroupKind::Hexes};
      for (std::size_t h = 0; h < a.values.size(); ++h)
        if (a.values[h] == 1) g.members.push_back(static_cast<std::uint32_t>(h));
      out.groups.push_back(std::move(g));
    } else if (a.components == 1 && a.type == "Int8" && wholeIn(a.values, 0, 63)) {
      FileGroup g{.name = a.name, .kind = FileGroupKind::Faces};
      for (std::size_t h = 0; h < a.values.size(); ++h) {
        const auto mask = static_cast<unsigned>(a.values[h]);
        for (unsigned f = 0; f < 6; ++f)
          if (mask & (1u << f)) g.members.push_back(static_cast<std::uint32_t>(h * 6 + f));
      }
      out.groups.push_back(std::move(g));
    } else {
      ignored(a, "cell");
    }
  }
  for (const auto& a : read.pointArrays) {
    if (a.name.empty()) {
      out.notes.push_back("ignored a point data array without a name");
      continue;
    }
    if (a.components == 1 && a.type == "UInt8" && wholeIn(a.values, 0, 1)) {
      FileGroup g{.name = a.name, .kind = FileGroupKind::Vertices};
      for (std::size_t v = 0; v < a.values.size(); ++v)
        if (a.values[v] == 1) g.members.push_back(static_cast<std::uint32_t>(v));
      out.groups.push_back(std::move(g));
    } else {
      ignored(a, "point");
    }
  }
  return out;
}

std::vector<std::array<std::uint32_t, 8>> vtkHexCells(const std::vector<double>& ends,
                                                      const std::vector<double>& connectivity,
                                                      const std::vector<double>& types, std::size_t points,
                                                      const std::function<void(const std::string&)>& fail) {
  if (types.size() != ends.size())
    fail(std::to_string(ends.size()) + " cells but " + std::to_string(types.size()) + " cell types");
  std::size_t others = 0;
  double firstOther = 0;
  for (double t : types)
    if (t != 12 && others++ == 0) firstOther = t;
  if (others) {
    const auto t = firstOther >= 0 && firstOther < 1000 ? static_cast<std::int64_t>(firstOther) : -1;
    fail(std::to_string(others) + " of the " + std::to_string(types.size()) + " cells are not hexahedra (the first is VTK type " +
         numberText(firstOther) + ", " + vtkCellTypeName(t) + "): Hexforge reads hexahedra (type 12) only");
  }
  std::vector<std::array<std::uint32_t, 8>> hexes;
  kernel::reserveHuge(hexes, ends.size());
  hexes.resize(ends.size());
  for (std::size_t c = 0; c < ends.size(); ++c) {
    if (ends[c] != 8.0 * static_cast<double>(c + 1))
      fail("cell " + std::to_string(c) + " does not have 8 points (offsets must be 8, 16, 24, …)");
    for (std::size_t k = 0; k < 8; ++k) {
      const double v = connectivity.size() > 8 * c + k ? connectivity[8 * c + k] : -1;
      if (connectivity.size() <= 8 * c + k) fail("the connectivity ends within cell " + std::to_string(c));
      if (!(v >= 0 && v < static_cast<double>(points)) || v != std::floor(v))
        fail("cell " + std::to_string(c) + ": point index " + numberText(v) +
             " out of range 0.." + std::to_string(points == 0 ? 0 : points - 1));
      hexes[c][k] = static_cast<std::uint32_t>(v);
      for (std::size_t j = 0; j < k; ++j)
        if (hexes[c][j] == hexes[c][k])
          fail("cell " + std::to_string(c) + ": point " + std::to_string(hexes[c][k]) + " appears twice (corners " +
               std::to_string(j) + " and " + std::to_string(k) + ")");
    }
  }
  if (connectivity.size() != 8 * ends.size())
    fail("the connectivity has " + std::to_string(connectivity.size()) + " entries for " + std::to_string(ends.size()) +
         " hexahedra");
  return hexes;
}

const char* vtkCellTypeName(std::int64_t type) {
  switch (type) {
    case 1: return "vertex";
    case 3: return "line";
    case 5: return "triangle";
    case 7: return "polygon";
    case 9: return "quad";
    case 10: return "tetra";
    case 12: return "hexahedron";
    case 13: return "wedge";
    case 14: return "pyramid";
    case 25: return "quadratic hexahedron";
    case 42: return "polyhedron";
    default: return "unknown";
  }
}

}  // namespace detail

VtkHexMesh vtkHexMesh(const GroupedSoup& mesh) {
  VtkHexMesh vtk;
  vtk.points.reserve(mesh.soup.points.size());
  for (const auto& p : mesh.soup.points) vtk.points.push_back({p.x(), p.y(), p.z()});
  vtk.hexes = mesh.soup.hexes;
  CellScalar sj{.name = "scaled_jacobian", .values = {}};
  sj.values.reserve(mesh.soup.hexes.size());
  for (const auto& hex : mesh.soup.hexes) {
    std::array<kernel::Vec3, 8> corners;
    for (int c = 0; c < 8; ++c) corners[c] = mesh.soup.points[hex[c]];
    sj.values.push_back(kernel::scaledJacobian(corners));
  }
  vtk.cellData.push_back(std::move(sj));
  for (const auto& g : mesh.groups) {
    switch (g.kind) {
      case FileGroupKind::Hexes: {
        CellScalar a{.name = g.name, .values = std::vector<double>(mesh.soup.hexes.size(), 0.0), .type = VtkScalarType::UInt8};
        for (std::uint32_t h : g.members) a.values[h] = 1;
        vtk.cellData.push_back(std::move(a));
        break;
      }
      case FileGroupKind::Faces: {
        CellScalar a{.name = g.name, .values = std::vector<double>(mesh.soup.hexes.size(), 0.0), .type = VtkScalarType::Int8};
        for (std::uint32_t m : g.members) a.values[m / 6] += static_cast<double>(1u << (m % 6));
        vtk.cellData.push_back(std::move(a));
        break;
      }
      case FileGroupKind::Vertices: {
        CellScalar a{.name = g.name, .values = std::vector<double>(mesh.soup.points.size(), 0.0), .type = VtkScalarType::UInt8};
        for (std::uint32_t v : g.members) a.values[v] = 1;
        vtk.pointData.push_back(std::move(a));
        break;
      }
    }
  }
  return vtk;
}

}  // namespace hexforge::storage
