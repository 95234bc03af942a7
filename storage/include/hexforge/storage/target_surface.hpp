#pragma once
// Target surfaces: the triangle meshes a hex mesh is projected onto (docs/targets.md).
// Read from OBJ, OFF, STL (ASCII and binary) and PLY; polygons are fan-triangulated. The
// file is untrusted input: anything malformed is a FileError naming a line (text formats)
// or a byte offset (binary formats), and nothing is returned. Defects that still leave a
// usable surface (holes, non-manifold edges, zero-area or duplicate triangles) are counted
// in a TargetReport for the user instead.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hexforge/kernel/ids.hpp"
#include "hexforge/kernel/triangle_surface.hpp"
#include "hexforge/storage/file_error.hpp"

namespace hexforge::storage {

// The document's triangle surface (points and triangles in file order).
using TargetSurface = kernel::TriangleSurface;

struct TargetReport {
  std::size_t boundaryLoops = 0;        // holes: connected chains of edges used by one triangle
  std::size_t nonManifoldEdges = 0;     // edges used by three or more triangles
  std::size_t degenerateTriangles = 0;  // zero area (kept in the surface)
  std::size_t duplicateTriangles = 0;   // same three corners as an earlier triangle (kept)
  std::size_t droppedFaces = 0;         // faces with fewer than three distinct corners (not kept)
  std::size_t mergedCorners = 0;        // binary STL: corners merged into shared points
  std::vector<std::string> notes;       // one sentence per non-zero figure above, for the user
};

struct TargetRead {
  TargetSurface surface;
  TargetReport report;
};

enum class TargetFormat { Obj, Off, Stl, Ply };

// By extension (case-insensitive): .obj, .off, .stl, .ply; nullopt for anything else.
std::optional<TargetFormat> targetFormatOf(const std::filesystem::path& path);

// Parses a whole file held in memory. `sourceName` is used in error messages only.
TargetRead parseTargetSurface(std::string_view bytes, TargetFormat format, const std::string& sourceName);

// Reads a file (its format from the extension) and parses it.
TargetRead readTargetSurface(const std::filesystem::path& path);

// The report's figures and notes for a surface (what parseTargetSurface fills in, except
// droppedFaces and mergedCorners, which only the reader knows).
TargetReport inspectTargetSurface(const TargetSurface& surface);

}  // namespace hexforge::storage
