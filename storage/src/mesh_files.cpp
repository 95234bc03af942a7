#include "hexforge/storage/mesh_files.hpp"

#include <algorithm>
#include <cctype>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/quality.hpp"
#include "hexforge/storage/atomic_write.hpp"
#include "hexforge/storage/file_error.hpp"
#include "hexforge/storage/medit.hpp"
#include "hexforge/storage/vtk.hpp"

namespace hexforge::storage {

namespace {

std::string extensionOf(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

std::vector<std::string> readableMeshExtensions() { return {".mesh"}; }
std::vector<std::string> writableMeshExtensions() { return {".mesh", ".vtk", ".vtu"}; }

void requireWritableMeshPath(const std::filesystem::path& path) {
  const std::string ext = extensionOf(path);
  const auto writable = writableMeshExtensions();
  if (std::find(writable.begin(), writable.end(), ext) == writable.end())
    throw FileError(path.string(), 0, "cannot write '" + ext + "' files (writable: " + joined(writable) + ")");
}

LoadedMesh loadMesh(const std::filesystem::path& path, kernel::BuildPolicy policy) {
  const std::string ext = extensionOf(path);
  if (ext != ".mesh")
    throw FileError(path.string(), 0,
                    "cannot read '" + ext + "' files (readable: " + joined(readableMeshExtensions()) + ")");
  MeditMesh file = readMedit(path);
  kernel::HexSoup soup;
  soup.points.reserve(file.vertices.size());
  for (const auto& p : file.vertices) soup.points.emplace_back(p[0], p[1], p[2]);
  soup.hexes = std::move(file.hexes);
  LoadedMesh loaded;
  try {
    loaded.mesh = kernel::Mesh::fromSoup(std::move(soup), policy, &loaded.report);
  } catch (const kernel::KernelError& e) {
    // Kernel messages count hexes from 0; the file's records count from 1.
    throw FileError(path.string(), 0, std::string(e.what()) + " (hexes counted from 0 in file order)");
  }
  for (const auto& s : file.skippedSections) loaded.notes.push_back("skipped " + s + ": recomputed from the hexes");
  if (!file.hexRefs.empty() &&
      std::any_of(file.hexRefs.begin(), file.hexRefs.end(), [](std::int32_t r) { return r != 0; }))
    loaded.notes.push_back("hexahedron references (material ids) are not kept by Hexforge yet");
  return loaded;
}

kernel::HexSoup compactSoup(const kernel::Mesh& mesh) {
  std::vector<kernel::VertexId> newId(mesh.vertexCount(), kernel::kNone);
  kernel::HexSoup soup;
  for (kernel::VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (mesh.isVertexLive(v)) {
      newId[v] = kernel::VertexId(soup.points.size());
      soup.points.push_back(mesh.position(v));
    }
  soup.hexes.reserve(mesh.liveHexCount());
  for (kernel::HexId h = 0; h < mesh.hexCount(); ++h) {
    if (!mesh.isLive(h)) continue;
    kernel::HexVertices hv = mesh.vertices(h);
    for (auto& v : hv) v = newId[v];
    soup.hexes.push_back(hv);
  }
  return soup;
}

void saveMesh(const std::filesystem::path& path, const kernel::Mesh& mesh, const SaveOptions& options) {
  requireWritableMeshPath(path);
  const std::string ext = extensionOf(path);
  std::error_code ec;
  if (!options.overwrite && std::filesystem::exists(path, ec))
    throw FileError(path.string(), 0, "file exists; refusing to overwrite it (use --force to replace it)");
  const kernel::HexSoup soup = compactSoup(mesh);
  std::string text;
  if (ext == ".mesh") {
    MeditMesh file;
    file.vertices.reserve(soup.points.size());
    for (const auto& p : soup.points) file.vertices.push_back({p.x(), p.y(), p.z()});
    file.vertexRefs.assign(soup.points.size(), 0);
    file.hexes = soup.hexes;
    file.hexRefs.assign(soup.hexes.size(), 0);
    text = formatMedit(file);
  } else {
    VtkHexMesh vtk;
    vtk.points.reserve(soup.points.size());
    for (const auto& p : soup.points) vtk.points.push_back({p.x(), p.y(), p.z()});
    vtk.hexes = soup.hexes;
    CellScalar sj{"scaled_jacobian", {}};
    sj.values.reserve(soup.hexes.size());
    for (kernel::HexId h = 0; h < mesh.hexCount(); ++h)
      if (mesh.isLive(h)) sj.values.push_back(kernel::scaledJacobian(mesh, h));
    vtk.cellData.push_back(std::move(sj));
    text = ext == ".vtk" ? formatVtkLegacy(vtk) : formatVtu(vtk);
  }
  writeFileAtomically(path, text);
}

}  // namespace hexforge::storage
