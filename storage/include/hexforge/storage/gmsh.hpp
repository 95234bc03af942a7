#pragma once
// Gmsh `.msh` files at the file level: hexahedra, their points and physical groups, as a
// GroupedSoup. Writes MSH 4.1 (ASCII or binary); reads MSH 2.2 and 4.1, both encodings.
// docs/mesh-formats.md ("Gmsh .msh") has the mapping of groups, faces and node order.

#include <filesystem>
#include <string>
#include <string_view>

#include "hexforge/storage/file_error.hpp"
#include "hexforge/storage/grouped_soup.hpp"

namespace hexforge::storage {

enum class GmshEncoding { Ascii, Binary };

// The physical volume the writer puts hexes of no group in when the mesh has groups (Gmsh
// drops elements outside physical groups on saving, meshio cannot read a mix); the reader
// leaves its hexes ungrouped instead of making it a group.
inline constexpr std::string_view kGmshUngroupedName = "hexforge:ungrouped";

// Parses a whole .msh file (text or binary; `bytes` is the file as it is on disk).
// `sourceName` is used in error messages only. Throws FileError(sourceName, line, problem)
// on anything malformed or not hexahedral; binary files name a byte offset ("byte N: ")
// in the problem, with line 0. Never returns a partially read mesh.
GroupedSoup parseGmsh(std::string_view bytes, const std::string& sourceName);
GroupedSoup readGmsh(const std::filesystem::path& path);

// MSH 4.1. Deterministic: the same mesh gives the same bytes. ASCII coordinates are the
// shortest text that reads back as the same double; binary ones are the doubles' bytes.
std::string formatGmsh(const GroupedSoup& mesh, GmshEncoding encoding);
void writeGmshAscii(const std::filesystem::path& path, const GroupedSoup& mesh);
void writeGmshBinary(const std::filesystem::path& path, const GroupedSoup& mesh);

}  // namespace hexforge::storage
