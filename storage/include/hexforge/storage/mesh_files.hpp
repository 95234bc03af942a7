#pragma once
// Kernel meshes to and from files, chosen by extension. This is where file-level
// content (medit.hpp, vtk.hpp) meets the kernel's invariants.

#include <filesystem>
#include <string>
#include <vector>

#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/storage/grouped_soup.hpp"

namespace hexforge::storage {

struct LoadedMesh {
  kernel::Mesh mesh;
  kernel::BuildReport report;      // what a lenient load had to leave unpaired
  std::vector<std::string> notes;  // e.g. "skipped Quadrilaterals (24): recomputed from the hexes"
  // The file's groups; members are ids of `mesh` (fromSoup keeps the file's order, so a
  // hex's id is its index in the file, counted from 0).
  std::vector<FileGroup> groups;
};

// Formats Hexforge reads meshes from / writes meshes to (lower-case extensions).
std::vector<std::string> readableMeshExtensions();
std::vector<std::string> writableMeshExtensions();
// The formats by name, as `--format` takes them: "medit", "vtu", "msh", … with what each
// is, one per line ("  msh-binary  Gmsh 4.1 binary (.msh)"), for --help.
std::vector<std::string> meshFormatNames();
std::string describeMeshFormats();

// Throws FileError unless saveMesh can write this path (by its extension, or `format`
// when non-empty): lets callers refuse a bad output name before a long load.
void requireWritableMeshPath(const std::filesystem::path& path, const std::string& format = "");

// Reads a mesh file. Strict: a topological violation (a quad shared by more than two
// hexes) is a FileError naming the hex record; Lenient: it is loaded and reported, for
// diagnostics (`hexforge stats`).
// `format` non-empty: read as that format whatever the extension.
LoadedMesh loadMesh(const std::filesystem::path& path, kernel::BuildPolicy policy = kernel::BuildPolicy::Strict,
                    const std::string& format = "");

struct SaveOptions {
  bool overwrite = false;  // replace an existing file (never a file that is an input)
  std::string format;      // a meshFormatNames() entry; empty: by the path's extension
};

// Writes `mesh` in the format the path's extension (or options.format) names. The write
// is atomic: the path holds the old file or the whole new one.
void saveMesh(const std::filesystem::path& path, const GroupedSoup& mesh, const SaveOptions& options = {});
// The live part of the mesh (vertices renumbered compactly in id order, hexes in id
// order), without groups.
void saveMesh(const std::filesystem::path& path, const kernel::Mesh& mesh, const SaveOptions& options = {});

// The live hexes with compact vertex numbering, as written to files.
kernel::HexSoup compactSoup(const kernel::Mesh& mesh);

// What a file gets of a state: compactSoup(mesh) and the groups' live members in its
// numbering (groups in id order, each with fileId = its group id).
GroupedSoup exportedMesh(const kernel::Mesh& mesh, const kernel::DocumentState& state);
// A loaded file as it is written again (convert): its mesh compacted, its groups kept.
GroupedSoup exportedMesh(const LoadedMesh& loaded);

// A document whose root is the loaded mesh with the file's groups (names made valid and
// distinct; faces that are not boundary faces dropped, with a note). `notes` gets what
// was changed.
kernel::Document documentFromFile(LoadedMesh loaded, std::string rootLabel, std::vector<std::string>* notes = nullptr);

}  // namespace hexforge::storage
