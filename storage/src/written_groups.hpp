#pragma once
// Private to storage/: what the writers share about a GroupedSoup's groups — the numbers
// they are written under and which element group each hex belongs to.

#include <cstdint>
#include <string>
#include <vector>

#include "hexforge/storage/grouped_soup.hpp"

namespace hexforge::storage::detail {

// The number each group is written under: its fileId when that is non-zero (MEDIT refs may
// be negative) and not taken
// by an earlier group of the same kind, else the smallest positive number not used by any
// group of that kind. Deterministic, and it keeps every file id a reader gave.
std::vector<std::int64_t> writtenGroupIds(const GroupedSoup& mesh);

// Throws std::invalid_argument when a group's members are out of range, unsorted or
// repeated, or its name is empty: a GroupedSoup handed to a writer is the program's data,
// not a user's file, so that is a bug.
void checkGroups(const GroupedSoup& mesh, const char* writer);

// For formats that give each element one block or ref: per hex, the index into mesh.groups
// of the Hexes group it is in, or -1. A hex in two Hexes groups is a FileError naming
// `file`, the hex (counted from 1) and both groups, since such a file cannot say it.
std::vector<std::int32_t> hexBlockOf(const GroupedSoup& mesh, const std::string& file, const char* format);

}  // namespace hexforge::storage::detail
