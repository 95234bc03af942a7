#pragma once
// OpenVolumeMesh's ASCII `.ovm` files (what OpenVolumeMesh::IO::FileManager writes and
// reads): vertices, edges, faces as half-edge loops, polyhedra as half-face lists, then
// properties. Hexforge writes its groups as bool properties — hex groups `CProp`, side sets
// `HFProp` (the cell's own half-face), node sets `VProp` — which FileManager reads back as
// persistent properties. docs/mesh-formats.md ("OpenVolumeMesh") has the details.

#include <filesystem>
#include <string>
#include <string_view>

#include "hexforge/storage/file_error.hpp"
#include "hexforge/storage/grouped_soup.hpp"

namespace hexforge::storage {

// Every polyhedron must be a hexahedron (six quad half-faces that close up); its corners are
// recovered in VTK order. Integer or bool CProp/HFProp/VProp properties holding only 0 and 1
// become groups; other properties are skipped with a note. FileError(sourceName, line, …)
// on anything malformed, nothing returned.
GroupedSoup parseOvm(std::string_view text, const std::string& sourceName);
GroupedSoup readOvm(const std::filesystem::path& path);

// The text written for `mesh`: edges and faces in the order the hexes first use them, each
// face oriented as its first hex sees it (OpenVolumeMesh's half-faces point into their
// cell), shortest round-trip coordinates. Throws FileError(file, 0, …) for a group name
// OpenVolumeMesh cannot quote (one with '"' or a line break).
std::string formatOvm(const GroupedSoup& mesh, const std::string& file);
void writeOvm(const std::filesystem::path& path, const GroupedSoup& mesh);

}  // namespace hexforge::storage
