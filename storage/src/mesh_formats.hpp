#pragma once
// The table of mesh file formats: one row per format, what it is called on the command
// line (`--format`), the extensions that pick it, and how it reads into and writes from a
// GroupedSoup. mesh_files.cpp dispatches through it; a new format is one row here and its
// own reader/writer files.

#include <filesystem>
#include <string>
#include <vector>

#include "hexforge/storage/grouped_soup.hpp"

namespace hexforge::storage {

struct MeshFormat {
  std::string name;                     // "medit", "vtu", "msh", "msh-binary", …
  std::string description;              // "MEDIT ASCII (.mesh)", for --help and errors
  std::vector<std::string> extensions;  // lower case with the dot; the first row with one wins
  // Reads a whole file; FileError (file, line or byte, problem) on anything malformed.
  // nullptr: Hexforge does not read this format.
  GroupedSoup (*read)(const std::filesystem::path& path) = nullptr;
  // Writes `mesh` to `path` so that `path` holds the old file or the whole new one
  // (writeFileAtomically, or a temporary renamed into place). nullptr: not writable.
  void (*write)(const std::filesystem::path& path, const GroupedSoup& mesh) = nullptr;
};

const std::vector<MeshFormat>& meshFormats();

}  // namespace hexforge::storage
