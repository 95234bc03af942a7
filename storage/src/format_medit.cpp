#include "format_medit.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <unordered_map>

#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/storage/atomic_write.hpp"
#include "hexforge/storage/medit.hpp"
#include "written_groups.hpp"

namespace hexforge::storage {

namespace {

using Quad = std::array<std::uint32_t, 4>;

Quad sortedCorners(Quad q) {
  std::sort(q.begin(), q.end());
  return q;
}

struct QuadHash {
  std::size_t operator()(const Quad& q) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint32_t v : q) h = (h ^ v) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

// For each quad, the boundary face of the hexes it is (hex * 6 + local face), matched by
// corner set; kNoFace when no hex or two hexes have it. Only the quads are hashed and the
// hex faces are scanned once, so a file with a few side-set quads on a large mesh stays fast.
constexpr std::uint32_t kNoFace = std::numeric_limits<std::uint32_t>::max();

std::vector<std::uint32_t> boundaryFacesOf(const std::vector<Quad>& quads, const kernel::HexSoup& soup) {
  struct Match {
    std::uint32_t face = kNoFace;
    std::uint32_t hexes = 0;  // how many hexes have this face
  };
  std::unordered_map<Quad, Match, QuadHash> byCorners;
  byCorners.reserve(quads.size());
  for (const auto& q : quads) byCorners.emplace(sortedCorners(q), Match{});
  for (std::size_t h = 0; h < soup.hexes.size(); ++h)
    for (int f = 0; f < kernel::hex::kFaces; ++f) {
      Quad q;
      for (int k = 0; k < 4; ++k) q[k] = soup.hexes[h][kernel::hex::kFaceCorners[f][k]];
      const auto it = byCorners.find(sortedCorners(q));
      if (it == byCorners.end()) continue;
      if (it->second.hexes++ == 0) it->second.face = static_cast<std::uint32_t>(h * 6 + f);
    }
  std::vector<std::uint32_t> out;
  out.reserve(quads.size());
  for (const auto& q : quads) {
    const Match& m = byCorners.at(sortedCorners(q));
    out.push_back(m.hexes == 1 ? m.face : kNoFace);
  }
  return out;
}

// Hexahedra refs become hex groups "ref N"; ref 0 is MEDIT's "no material" and no group.
void hexGroups(const MeditMesh& file, GroupedSoup& out) {
  std::map<std::int32_t, std::vector<std::uint32_t>> byRef;
  for (std::size_t h = 0; h < file.hexRefs.size(); ++h)
    if (file.hexRefs[h] != 0) byRef[file.hexRefs[h]].push_back(static_cast<std::uint32_t>(h));
  for (auto& [ref, members] : byRef)
    out.groups.push_back(
        {.name = "ref " + std::to_string(ref), .kind = FileGroupKind::Hexes, .members = std::move(members), .fileId = ref});
}

// Quadrilaterals with a non-zero ref that are boundary faces become face groups "face ref N";
// the rest are what Hexforge recomputes from the hexes anyway, and are reported.
void faceGroups(const MeditMesh& file, GroupedSoup& out) {
  if (file.quads.empty()) return;
  std::vector<Quad> referenced;
  std::vector<std::int32_t> refs;
  std::size_t unreferenced = 0, notBoundary = 0, firstNotBoundary = 0;
  std::vector<std::size_t> record;  // file record of each referenced quad
  for (std::size_t i = 0; i < file.quads.size(); ++i) {
    const std::int32_t ref = i < file.quadRefs.size() ? file.quadRefs[i] : 0;
    if (ref == 0) {
      ++unreferenced;
      continue;
    }
    referenced.push_back(file.quads[i]);
    refs.push_back(ref);
    record.push_back(i);
  }
  const auto faces = boundaryFacesOf(referenced, out.soup);
  std::map<std::int32_t, std::vector<std::uint32_t>> byRef;
  for (std::size_t i = 0; i < referenced.size(); ++i) {
    if (faces[i] == kNoFace) {
      if (notBoundary++ == 0) firstNotBoundary = record[i];
      continue;
    }
    byRef[refs[i]].push_back(faces[i]);
  }
  for (auto& [ref, members] : byRef) {
    std::sort(members.begin(), members.end());
    members.erase(std::unique(members.begin(), members.end()), members.end());
    out.groups.push_back({.name = "face ref " + std::to_string(ref),
                          .kind = FileGroupKind::Faces,
                          .members = std::move(members),
                          .fileId = ref});
  }
  if (unreferenced)
    out.notes.push_back("skipped Quadrilaterals with ref 0 (" + std::to_string(unreferenced) +
                        "): recomputed from the hexes");
  if (notBoundary)
    out.notes.push_back("skipped Quadrilaterals with a ref that are no boundary face of the hexes (" +
                        std::to_string(notBoundary) + ", the first is record " + std::to_string(firstNotBoundary + 1) +
                        ")");
}

std::int32_t meditRef(std::int64_t id, const FileGroup& group, const std::filesystem::path& path) {
  if (id > std::numeric_limits<std::int32_t>::max())
    throw FileError(path.string(), 0,
                    "group '" + group.name + "' has number " + std::to_string(id) + ", too large for a MEDIT ref");
  return static_cast<std::int32_t>(id);
}

}  // namespace

GroupedSoup readMeditGrouped(const std::filesystem::path& path) {
  MeditMesh file = readMedit(path);
  GroupedSoup out;
  out.soup.points.reserve(file.vertices.size());
  for (const auto& p : file.vertices) out.soup.points.emplace_back(p[0], p[1], p[2]);
  out.soup.hexes = std::move(file.hexes);
  for (const auto& s : file.skippedSections) out.notes.push_back("skipped " + s + ": recomputed from the hexes");
  hexGroups(file, out);
  faceGroups(file, out);
  return out;
}

void writeMeditGrouped(const std::filesystem::path& path, const GroupedSoup& mesh) {
  detail::checkGroups(mesh, "MEDIT export");
  const auto ids = detail::writtenGroupIds(mesh);
  // Checked before anything is built: a hex in two hex groups cannot have one ref.
  const auto block = detail::hexBlockOf(mesh, path.string(), "MEDIT");
  MeditMesh file;
  file.vertices.reserve(mesh.soup.points.size());
  for (const auto& p : mesh.soup.points) file.vertices.push_back({p.x(), p.y(), p.z()});
  file.vertexRefs.assign(mesh.soup.points.size(), 0);
  file.hexes = mesh.soup.hexes;
  file.hexRefs.assign(mesh.soup.hexes.size(), 0);
  for (std::size_t h = 0; h < block.size(); ++h)
    if (block[h] >= 0) {
      const auto g = static_cast<std::size_t>(block[h]);
      file.hexRefs[h] = meditRef(ids[g], mesh.groups[g], path);
    }
  // A face in several face groups is one Quadrilateral per group, which reads back as
  // the face in each of them.
  for (std::size_t g = 0; g < mesh.groups.size(); ++g) {
    if (mesh.groups[g].kind != FileGroupKind::Faces) continue;
    const std::int32_t ref = meditRef(ids[g], mesh.groups[g], path);
    for (std::uint32_t member : mesh.groups[g].members) {
      const auto& hex = mesh.soup.hexes[member / 6];
      const auto& corners = kernel::hex::kFaceCorners[member % 6];
      file.quads.push_back({hex[corners[0]], hex[corners[1]], hex[corners[2]], hex[corners[3]]});
      file.quadRefs.push_back(ref);
    }
  }
  writeFileAtomically(path, formatMedit(file));
}

}  // namespace hexforge::storage
