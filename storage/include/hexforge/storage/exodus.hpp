#pragma once
// Exodus II (`.exo`, `.e`, `.ex2`) through libexodusii: points, HEX8 element blocks, side
// sets and node sets, as a GroupedSoup. docs/mesh-formats.md ("Exodus II") says how groups
// map to blocks and sets.

#include <filesystem>

#include "hexforge/storage/file_error.hpp"
#include "hexforge/storage/grouped_soup.hpp"

namespace hexforge::storage {

// Reads an Exodus II file: every element block must be HEX8 (or HEX/HEXAHEDRON with 8
// nodes). Blocks become hex groups, side sets face groups, node sets vertex groups, named
// as in the file or "block 3", "side set 2", "node set 5" after their ids; a block named
// "unassigned" (what writeExodus calls the hexes in no group) becomes no group. Hexes are
// in the file's element order. Throws FileError(path, 0, problem) with the Exodus/NetCDF
// error text on anything it cannot read.
GroupedSoup readExodus(const std::filesystem::path& path);

// Writes an Exodus II file atomically (a temporary in the target's directory, renamed into
// place). One HEX8 block per hex group, in group order, then the hexes in no group as a block
// "unassigned"; elements are numbered in that output order (block by block, each block in
// hex order). A hex in two hex groups is a FileError: Exodus gives each element one block.
void writeExodus(const std::filesystem::path& path, const GroupedSoup& mesh);

}  // namespace hexforge::storage
