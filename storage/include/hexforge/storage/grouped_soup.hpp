#pragma once
// A mesh as a file holds it: points, hexes (VTK/MEDIT corner order, 0-based) and named
// groups (element blocks, side sets, node sets). Every mesh format reads into and writes
// from this; turning it into a kernel mesh with document groups is mesh_files.hpp's job.

#include <cstdint>
#include <string>
#include <vector>

#include "hexforge/kernel/hex_soup.hpp"

namespace hexforge::storage {

enum class FileGroupKind : std::uint8_t {
  Hexes,     // an element block / material / physical volume
  Faces,     // a side set / physical surface: boundary faces of hexes
  Vertices,  // a node set
};
const char* toString(FileGroupKind kind);  // "hexes", "faces", "vertices"

struct FileGroup {
  std::string name;  // non-empty; readers invent one ("block 3") when the file has none
  FileGroupKind kind = FileGroupKind::Hexes;
  // Sorted ascending, no repeats. Hexes: indices into soup.hexes. Faces: hex index * 6 +
  // local face (Hexforge's numbering f0..f5, see kernel/hex_tables.hpp). Vertices: indices
  // into soup.points.
  std::vector<std::uint32_t> members;
  // The file's own number for the group (Gmsh physical tag, Exodus block/set id, MEDIT
  // ref); 0 when it has none, and writers then number groups 1, 2, … in order.
  std::int64_t fileId = 0;
  friend bool operator==(const FileGroup&, const FileGroup&) = default;
};

struct GroupedSoup {
  kernel::HexSoup soup;
  std::vector<FileGroup> groups;
  // What a reader skipped or changed, for the user: "skipped 24 Quadrilaterals: …".
  std::vector<std::string> notes;
};

}  // namespace hexforge::storage
