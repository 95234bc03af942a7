#include "hexforge/storage/mesh_files.hpp"

#include <algorithm>
#include <cctype>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/groups.hpp"
#include "hexforge/kernel/hex_tables.hpp"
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

namespace {

// Every corner's frame left-handed: the hex's nodes are in mirrored order (another
// convention, or a writer's bug), not a tangled element, which keeps some positive
// corners and stays importable for untangling.
bool insideOut(const kernel::HexSoup& soup, const kernel::HexVertices& hv) {
  for (int c = 0; c < 8; ++c) {
    const auto& f = kernel::hex::kCornerFrame[c];
    const kernel::Vec3& o = soup.points[hv[c]];
    if ((soup.points[hv[f[0]]] - o).dot((soup.points[hv[f[1]]] - o).cross(soup.points[hv[f[2]]] - o)) > 0) return false;
  }
  return true;
}

}  // namespace

LoadedMesh loadMesh(const std::filesystem::path& path, kernel::BuildPolicy policy, const std::string& format) {
  const MeshFormat& reader = formatFor(path, format, Use::Read);
  GroupedSoup file = reader.read(path);
  for (std::size_t h = 0; h < file.soup.hexes.size(); ++h)
    if (insideOut(file.soup, file.soup.hexes[h]))
      throw FileError(path.string(), 0,
                      "hexahedron " + std::to_string(h + 1) + " (in file order, from 1) is inside out: every corner has a " +
                          "negative Jacobian, so its nodes are in mirrored order (Hexforge reads hexes in VTK " +
                          "order: the bottom quad counter-clockwise seen from above, then the top above it)");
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

namespace {

struct Numbering {
  std::vector<std::uint32_t> vertex, hex;  // kernel id → file index (kNone: not written)
};

Numbering compactNumbering(const kernel::Mesh& mesh) {
  Numbering n{.vertex = std::vector<std::uint32_t>(mesh.vertexCount(), kernel::kNone),
              .hex = std::vector<std::uint32_t>(mesh.hexCount(), kernel::kNone)};
  std::uint32_t next = 0;
  for (kernel::VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (mesh.isVertexLive(v)) n.vertex[v] = next++;
  next = 0;
  for (kernel::HexId h = 0; h < mesh.hexCount(); ++h)
    if (mesh.isLive(h)) n.hex[h] = next++;
  return n;
}

FileGroupKind fileKind(kernel::GroupKind k) {
  switch (k) {
    case kernel::GroupKind::Hexes: return FileGroupKind::Hexes;
    case kernel::GroupKind::Faces: return FileGroupKind::Faces;
    case kernel::GroupKind::Vertices: return FileGroupKind::Vertices;
  }
  return FileGroupKind::Hexes;
}

kernel::GroupKind kernelKind(FileGroupKind k) {
  switch (k) {
    case FileGroupKind::Hexes: return kernel::GroupKind::Hexes;
    case FileGroupKind::Faces: return kernel::GroupKind::Faces;
    case FileGroupKind::Vertices: return kernel::GroupKind::Vertices;
  }
  return kernel::GroupKind::Hexes;
}

// Members (kernel ids of `kind`) in the file's numbering, ascending.
std::vector<std::uint32_t> renumbered(const std::vector<std::uint32_t>& members, kernel::GroupKind kind, const Numbering& n) {
  std::vector<std::uint32_t> out;
  out.reserve(members.size());
  for (std::uint32_t e : members) switch (kind) {
      case kernel::GroupKind::Hexes: out.push_back(n.hex[e]); break;
      case kernel::GroupKind::Faces: out.push_back(n.hex[e / 6] * 6 + e % 6); break;
      case kernel::GroupKind::Vertices: out.push_back(n.vertex[e]); break;
    }
  // Compact numbering keeps the kernel's order, so `out` is ascending already.
  return out;
}

}  // namespace

GroupedSoup exportedMesh(const kernel::Mesh& mesh, const kernel::DocumentState& state) {
  GroupedSoup out;
  out.soup = compactSoup(mesh);
  if (state.groups().empty()) return out;
  const Numbering n = compactNumbering(mesh);
  for (const kernel::Group& g : state.groups())
    out.groups.push_back({.name = g.name,
                          .kind = fileKind(g.kind),
                          .members = renumbered(state.liveMembers(g, mesh), g.kind, n),
                          .fileId = std::int64_t(g.id)});
  return out;
}

GroupedSoup exportedMesh(const LoadedMesh& loaded) {
  GroupedSoup out;
  out.soup = compactSoup(loaded.mesh);
  const Numbering n = compactNumbering(loaded.mesh);
  for (const FileGroup& g : loaded.groups) {
    FileGroup copy = g;
    if (g.kind == FileGroupKind::Vertices) {
      copy.members.clear();
      for (std::uint32_t v : g.members)
        if (v < n.vertex.size() && n.vertex[v] != kernel::kNone) copy.members.push_back(n.vertex[v]);
    }
    out.groups.push_back(std::move(copy));
  }
  return out;
}

kernel::Document documentFromFile(LoadedMesh loaded, std::string rootLabel, std::vector<std::string>* notes) {
  const Numbering n = compactNumbering(loaded.mesh);
  std::vector<kernel::InitialGroup> groups;
  std::vector<std::string> taken;
  for (const FileGroup& g : loaded.groups) {
    kernel::InitialGroup ig{.name = kernel::sanitizedGroupName(g.name, taken), .kind = kernelKind(g.kind), .members = {}};
    if (ig.name != g.name && notes) notes->push_back("group '" + g.name + "' is called '" + ig.name + "'");
    std::size_t dropped = 0;
    for (std::uint32_t e : g.members) switch (g.kind) {
        case FileGroupKind::Hexes:
          if (e < loaded.mesh.hexCount()) ig.members.push_back(e);
          else ++dropped;
          break;
        case FileGroupKind::Faces:
          if (e / 6 < loaded.mesh.hexCount() && loaded.mesh.isBoundaryFace(kernel::unpackFace(e))) ig.members.push_back(e);
          else ++dropped;
          break;
        case FileGroupKind::Vertices:
          if (e < n.vertex.size() && n.vertex[e] != kernel::kNone) ig.members.push_back(n.vertex[e]);
          else ++dropped;
          break;
      }
    if (dropped > 0 && notes)
      notes->push_back("group '" + ig.name + "': " + std::to_string(dropped) + " members dropped (" +
                       (g.kind == FileGroupKind::Faces ? "interior faces: side sets hold boundary faces"
                                                       : "not in the mesh") + ")");
    taken.push_back(ig.name);
    groups.push_back(std::move(ig));
  }
  return kernel::Document(compactSoup(loaded.mesh), std::move(rootLabel), -1, groups);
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
