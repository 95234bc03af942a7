#pragma once
// MEDIT ASCII `.mesh` files at the file level: what the file says, nothing more.
// Turning this into a kernel mesh (and checking mesh invariants) is mesh_files.hpp's job.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hexforge/storage/file_error.hpp"

namespace hexforge::storage {

struct MeditMesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::int32_t> vertexRefs;          // one per vertex
  std::vector<std::array<std::uint32_t, 8>> hexes;  // 0-based vertex indices, VTK/MEDIT order
  std::vector<std::int32_t> hexRefs;             // one per hex
  // Boundary quads as the file lists them (0-based, the file's corner order); their refs
  // are how MEDIT files mark side sets.
  std::vector<std::array<std::uint32_t, 4>> quads;
  std::vector<std::int32_t> quadRefs;  // one per quad
  // Sections that were read and skipped because Hexforge recomputes them (e.g.
  // "Quadrilaterals (24)"), so the CLI can tell the user what was not imported.
  std::vector<std::string> skippedSections;

  // Memberwise with double ==, so -0.0 equals 0.0; identicalRecords() is the bitwise test.
  friend bool operator==(const MeditMesh&, const MeditMesh&) = default;
};

// True when both hold the same vertices, hexes and refs bit for bit (a coordinate -0.0 differs
// from 0.0). skippedSections are not compared: formatMedit does not write them, so this is
// the relation parseMedit(formatMedit(m)) keeps.
bool identicalRecords(const MeditMesh& a, const MeditMesh& b);

// Parses MEDIT ASCII text. `sourceName` is used in error messages only.
// Throws FileError(sourceName, line, problem) on any malformed input; never returns a
// partially filled mesh.
MeditMesh parseMedit(std::string_view text, const std::string& sourceName);

// Reads a whole file and parses it (FileError with line 0 for I/O problems).
MeditMesh readMedit(const std::filesystem::path& path);

// Writes MEDIT ASCII with shortest round-trip coordinates (parse(write(m)) == m exactly).
// Refs missing from shorter vertexRefs/hexRefs/quadRefs vectors are written as 0; a
// Quadrilaterals section is written when there are quads.
std::string formatMedit(const MeditMesh& mesh);

}  // namespace hexforge::storage
