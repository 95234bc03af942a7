#include "hexforge/storage/mesh_files.hpp"

#include <algorithm>
#include <cctype>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/storage/file_error.hpp"
#include "mesh_formats.hpp"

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

enum class Use { Read, Write };

bool supports(const MeshFormat& f, Use use) { return use == Use::Read ? f.read != nullptr : f.write != nullptr; }

std::vector<std::string> extensions(Use use) {
  std::vector<std::string> out;
  for (const auto& f : meshFormats())
    if (supports(f, use))
      for (const auto& e : f.extensions)
        if (std::find(out.begin(), out.end(), e) == out.end()) out.push_back(e);
  return out;
}

// The format that reads or writes `path`: the named one, else the first by extension.
const MeshFormat& formatFor(const std::filesystem::path& path, const std::string& format, Use use) {
  const char* verb = use == Use::Read ? "read" : "write";
  if (!format.empty()) {
    for (const auto& f : meshFormats())
      if (f.name == format) {
        if (!supports(f, use))
          throw FileError(path.string(), 0, "Hexforge cannot " + std::string(verb) + " " + f.description + " files");
        return f;
      }
    throw FileError(path.string(), 0, "unknown mesh format '" + format + "' (formats: " + joined(meshFormatNames()) + ")");
  }
  const std::string ext = extensionOf(path);
  for (const auto& f : meshFormats())
    if (supports(f, use) && std::find(f.extensions.begin(), f.extensions.end(), ext) != f.extensions.end()) return f;
  throw FileError(path.string(), 0,
                  "cannot " + std::string(verb) + " '" + ext + "' files (" + (use == Use::Read ? "readable" : "writable") +
                      ": " + joined(extensions(use)) + "; or name a format with --format)");
}

}  // namespace

const char* toString(FileGroupKind kind) {
  switch (kind) {
    case FileGroupKind::Hexes: return "hexes";
    case FileGroupKind::Faces: return "faces";
    case FileGroupKind::Vertices: return "vertices";
  }
  return "?";
}

std::vector<std::string> readableMeshExtensions() { return extensions(Use::Read); }
std::vector<std::string> writableMeshExtensions() { return extensions(Use::Write); }

std::vector<std::string> meshFormatNames() {
  std::vector<std::string> out;
  for (const auto& f : meshFormats()) out.push_back(f.name);
  return out;
}

std::string describeMeshFormats() {
  std::string out;
  for (const auto& f : meshFormats()) {
    std::string name = f.name;
    name.resize(std::max<std::size_t>(name.size(), 12), ' ');
    out += "  " + name + f.description + " (" + joined(f.extensions) + ")" + (f.read ? "" : ", write only") +
           (f.write ? "" : ", read only") + "\n";
  }
  return out;
}

void requireWritableMeshPath(const std::filesystem::path& path, const std::string& format) {
  formatFor(path, format, Use::Write);
}

LoadedMesh loadMesh(const std::filesystem::path& path, kernel::BuildPolicy policy, const std::string& format) {
  GroupedSoup file = formatFor(path, format, Use::Read).read(path);
  LoadedMesh loaded;
  try {
    loaded.mesh = kernel::Mesh::fromSoup(std::move(file.soup), policy, &loaded.report);
  } catch (const kernel::KernelError& e) {
    // Kernel messages count hexes from 0; the file's records count from 1.
    throw FileError(path.string(), 0, std::string(e.what()) + " (hexes counted from 0 in file order)");
  }
  loaded.notes = std::move(file.notes);
  loaded.groups = std::move(file.groups);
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

void saveMesh(const std::filesystem::path& path, const GroupedSoup& mesh, const SaveOptions& options) {
  const MeshFormat& format = formatFor(path, options.format, Use::Write);
  std::error_code ec;
  if (!options.overwrite && std::filesystem::exists(path, ec))
    throw FileError(path.string(), 0, "file exists; refusing to overwrite it (use --force to replace it)");
  format.write(path, mesh);
}

void saveMesh(const std::filesystem::path& path, const kernel::Mesh& mesh, const SaveOptions& options) {
  requireWritableMeshPath(path, options.format);
  GroupedSoup file;
  file.soup = compactSoup(mesh);
  saveMesh(path, file, options);
}

}  // namespace hexforge::storage
