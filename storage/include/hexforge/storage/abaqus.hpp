#pragma once
// Abaqus `.inp` files at the file level: C3D8 elements, nodes, element sets, node sets and
// element-based surfaces, as a GroupedSoup. docs/mesh-formats.md ("Abaqus .inp") has the
// subset read and written and the face numbering.

#include <filesystem>
#include <string>
#include <string_view>

#include "hexforge/storage/file_error.hpp"
#include "hexforge/storage/grouped_soup.hpp"

namespace hexforge::storage {

// Parses a whole .inp file. `sourceName` is used in error messages only. Throws
// FileError(sourceName, line, problem) on anything malformed or not hexahedral; never
// returns a partially read mesh.
GroupedSoup parseAbaqus(std::string_view text, const std::string& sourceName);
GroupedSoup readAbaqus(const std::filesystem::path& path);

// Deterministic; coordinates are the shortest text that reads back as the same double.
std::string formatAbaqus(const GroupedSoup& mesh);
void writeAbaqus(const std::filesystem::path& path, const GroupedSoup& mesh);

}  // namespace hexforge::storage
