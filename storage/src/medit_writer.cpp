#include "hexforge/storage/medit.hpp"
#include "text_buffer.hpp"

namespace hexforge::storage {

std::string formatMedit(const MeditMesh& mesh) {
  using namespace detail;
  constexpr std::size_t kVertexChars = 3 * (kMaxDoubleChars + 1) + kMaxIntegerChars + 1;
  constexpr std::size_t kHexChars = 9 * (kMaxIntegerChars + 1);
  // A bound from the widest index and ref actually present keeps the one allocation within
  // ~25% of the output for typical meshes.
  const std::size_t refChars =
      std::max({widestInteger(mesh.vertexRefs), widestInteger(mesh.hexRefs), widestInteger(mesh.quadRefs)});
  const std::size_t indexChars = decimalDigits(mesh.vertices.size());
  TextBuffer out(mesh.vertices.size() * (3 * (kMaxDoubleChars + 1) + refChars + 1) +
                 mesh.hexes.size() * (8 * (indexChars + 1) + refChars + 1) +
                 mesh.quads.size() * (4 * (indexChars + 1) + refChars + 1) + 128);

  // Version 2 is what Gmsh and MMG write for double-precision ASCII; every reader accepts it.
  out.append("MeshVersionFormatted 2\nDimension 3\nVertices\n");
  out.appendLine(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    char* p = out.reserve(kVertexChars);
    const auto& v = mesh.vertices[i];
    p = writeDouble(p, v[0]);
    *p++ = ' ';
    p = writeDouble(p, v[1]);
    *p++ = ' ';
    p = writeDouble(p, v[2]);
    *p++ = ' ';
    p = writeInteger(p, i < mesh.vertexRefs.size() ? mesh.vertexRefs[i] : 0);
    *p++ = '\n';
    out.commit(p);
  }

  out.append("Hexahedra\n");
  out.appendLine(mesh.hexes.size());
  for (std::size_t i = 0; i < mesh.hexes.size(); ++i) {
    char* p = out.reserve(kHexChars);
    for (std::uint32_t v : mesh.hexes[i]) {
      p = writeInteger(p, std::uint64_t{v} + 1);  // MEDIT indices are one-based
      *p++ = ' ';
    }
    p = writeInteger(p, i < mesh.hexRefs.size() ? mesh.hexRefs[i] : 0);
    *p++ = '\n';
    out.commit(p);
  }
  if (!mesh.quads.empty()) {
    out.append("Quadrilaterals\n");
    out.appendLine(mesh.quads.size());
    for (std::size_t i = 0; i < mesh.quads.size(); ++i) {
      char* p = out.reserve(kHexChars);
      for (std::uint32_t v : mesh.quads[i]) {
        p = writeInteger(p, std::uint64_t{v} + 1);
        *p++ = ' ';
      }
      p = writeInteger(p, i < mesh.quadRefs.size() ? mesh.quadRefs[i] : 0);
      *p++ = '\n';
      out.commit(p);
    }
  }
  out.append("End\n");
  return std::move(out).take();
}

}  // namespace hexforge::storage
