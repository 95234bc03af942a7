#pragma once
// Kernel meshes to and from files, chosen by extension. This is where file-level
// content (medit.hpp, vtk.hpp) meets the kernel's invariants.

#include <filesystem>
#include <string>
#include <vector>

#include "hexforge/kernel/mesh.hpp"

namespace hexforge::storage {

struct LoadedMesh {
  kernel::Mesh mesh;
  kernel::BuildReport report;      // what a lenient load had to leave unpaired
  std::vector<std::string> notes;  // e.g. "skipped Quadrilaterals (24): recomputed from the hexes"
};

// Formats Hexforge reads meshes from / writes meshes to (lower-case extensions).
std::vector<std::string> readableMeshExtensions();
std::vector<std::string> writableMeshExtensions();

// Throws FileError unless saveMesh can write this extension: lets callers refuse a bad
// output name before a long load.
void requireWritableMeshPath(const std::filesystem::path& path);

// Reads a mesh file. Strict: a topological violation (a quad shared by more than two
// hexes) is a FileError naming the hex record; Lenient: it is loaded and reported, for
// diagnostics (`hexforge stats`).
LoadedMesh loadMesh(const std::filesystem::path& path, kernel::BuildPolicy policy = kernel::BuildPolicy::Strict);

struct SaveOptions {
  bool overwrite = false;  // replace an existing file (never a file that is an input)
};

// Writes the live part of the mesh (vertices renumbered compactly in id order, hexes in
// id order). VTK formats carry the scaled Jacobian as cell data. The write is atomic.
void saveMesh(const std::filesystem::path& path, const kernel::Mesh& mesh, const SaveOptions& options = {});

// The live hexes with compact vertex numbering, as written to files.
kernel::HexSoup compactSoup(const kernel::Mesh& mesh);

}  // namespace hexforge::storage
