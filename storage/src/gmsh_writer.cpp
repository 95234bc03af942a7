// MSH 4.1 writer. Gmsh tags *entities* with physical groups, not elements, so each kind of
// item (hexes, side-set faces, node-set points) is split by its exact set of groups and
// each part becomes one entity carrying all of its groups' physical tags.

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/storage/atomic_write.hpp"
#include "hexforge/storage/gmsh.hpp"
#include "soup_groups.hpp"
#include "text_buffer.hpp"

namespace hexforge::storage {

namespace {

using detail::GroupPartition;

constexpr int kHexType = 5;
constexpr int kQuadType = 3;
constexpr int kPointType = 15;

// Numbers in either encoding: ASCII separates them with blanks and ends records with a
// newline; binary appends native-endian bytes (the file's leading int 1 tells a reader
// the byte order). One emitter keeps the two encodings from drifting apart.
class Emitter {
 public:
  Emitter(GmshEncoding encoding, std::size_t bound) : binary_(encoding == GmshEncoding::Binary), out_(bound) {}

  void text(std::string_view s) { out_.append(s); }
  void size(std::uint64_t v) {
    if (binary_) return raw(v);
    char* p = out_.reserve(detail::kMaxIntegerChars + 1);
    p = detail::writeInteger(p, v);
    *p++ = ' ';
    out_.commit(p);
  }
  void i32(std::int32_t v) {
    if (binary_) return raw(v);
    char* p = out_.reserve(detail::kMaxIntegerChars + 1);
    p = detail::writeInteger(p, v);
    *p++ = ' ';
    out_.commit(p);
  }
  void f64(double v) {
    if (binary_) return raw(v);
    char* p = out_.reserve(detail::kMaxDoubleChars + 1);
    p = detail::writeDouble(p, v);
    *p++ = ' ';
    out_.commit(p);
  }
  // Ends an ASCII record (the last blank becomes the newline); binary records have no end.
  void endRecord() {
    if (binary_) return;
    char* p = out_.reserve(1);
    if (p[-1] == ' ') --p;  // every record has at least one number before it ends
    *p++ = '\n';
    out_.commit(p);
  }
  // Binary data is followed by a newline before the next "$End…" line.
  void endBinary() {
    if (binary_) text("\n");
  }
  std::string take() && { return std::move(out_).take(); }

 private:
  template <class T>
  void raw(T v) {
    char* p = out_.reserve(sizeof v);
    std::memcpy(p, &v, sizeof v);
    out_.commit(p + sizeof v);
  }

  bool binary_;
  detail::TextBuffer out_;
};

// Gmsh reads a name up to the next double quote and a line is one record, so quotes and
// control characters cannot appear; they become '_'.
std::string quotedName(const std::string& name) {
  std::string out = "\"";
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    out += (c == '"' || u < 0x20 || u == 0x7f) ? '_' : c;
  }
  return out + "\"";
}

int dimensionOf(FileGroupKind kind) {
  switch (kind) {
    case FileGroupKind::Hexes: return 3;
    case FileGroupKind::Faces: return 2;
    case FileGroupKind::Vertices: return 0;
  }
  return 0;
}

// Physical tags per group: its fileId when that is a valid tag not yet taken in its
// dimension (so tags survive a round trip), else the smallest free one.
std::vector<std::int32_t> physicalTags(const GroupedSoup& mesh) {
  std::vector<std::int32_t> tags(mesh.groups.size(), 0);
  std::array<std::vector<std::int32_t>, 4> used;
  auto taken = [&](int dim, std::int32_t t) {
    return std::find(used[dim].begin(), used[dim].end(), t) != used[dim].end();
  };
  for (std::size_t g = 0; g < mesh.groups.size(); ++g) {
    const std::int64_t id = mesh.groups[g].fileId;
    const int dim = dimensionOf(mesh.groups[g].kind);
    if (id >= 1 && id <= std::numeric_limits<std::int32_t>::max() && !taken(dim, std::int32_t(id))) {
      tags[g] = std::int32_t(id);
      used[dim].push_back(tags[g]);
    }
  }
  for (std::size_t g = 0; g < mesh.groups.size(); ++g) {
    if (tags[g] != 0) continue;
    const int dim = dimensionOf(mesh.groups[g].kind);
    std::int32_t t = 1;
    while (taken(dim, t)) ++t;
    tags[g] = t;
    used[dim].push_back(t);
  }
  return tags;
}

struct Box {
  std::array<double, 3> lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity()};
  std::array<double, 3> hi{-lo[0], -lo[1], -lo[2]};
  void add(const kernel::Vec3& p) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
};

class Writer {
 public:
  Writer(const GroupedSoup& mesh, GmshEncoding encoding)
      : mesh_(mesh),
        encoding_(encoding),
        out_(encoding, estimate(mesh)),
        tags_(physicalTags(mesh)),
        volumes_(detail::partitionByGroups(mesh, FileGroupKind::Hexes, mesh.soup.hexes.size())),
        surfaces_(detail::partitionByGroups(mesh, FileGroupKind::Faces, 0)),
        points_(detail::partitionByGroups(mesh, FileGroupKind::Vertices, 0)) {
    // Hexes in no group get a physical group of their own once the file has any: Gmsh saves
    // only elements of physical groups when there are some, and meshio cannot read a file
    // where some element blocks have physical tags and others none.
    const bool someUngrouped =
        std::any_of(volumes_.begin(), volumes_.end(), [](const GroupPartition& p) { return p.groups.empty(); });
    if (someUngrouped && !mesh.groups.empty()) {
      // One past the largest volume tag; when that is INT32_MAX (a file's own tag), the
      // smallest free one instead.
      std::vector<std::int32_t> used;
      for (std::size_t g = 0; g < mesh.groups.size(); ++g)
        if (mesh.groups[g].kind == FileGroupKind::Hexes) used.push_back(tags_[g]);
      std::sort(used.begin(), used.end());
      std::int32_t t = used.empty() ? 1 : used.back();
      if (t < std::numeric_limits<std::int32_t>::max()) {
        t = std::max<std::int32_t>(t + 1, 1);
      } else {
        t = 1;
        for (std::int32_t u : used)
          if (u == t) ++t;
          else if (u > t) break;
      }
      ungroupedTag_ = t;
    }
  }

  std::string run() && {
    header();
    physicalNames();
    entities();
    nodes();
    elements();
    return std::move(out_).take();
  }

 private:
  static std::size_t estimate(const GroupedSoup& mesh) {
    std::size_t members = 0;
    for (const auto& g : mesh.groups) members += g.members.size();
    const std::size_t idChars = detail::decimalDigits(mesh.soup.points.size() + 6 * mesh.soup.hexes.size()) + 1;
    return mesh.soup.points.size() * (3 * (detail::kMaxDoubleChars + 1) + idChars) +
           mesh.soup.hexes.size() * 9 * std::max<std::size_t>(idChars, 8) + members * 5 * std::max<std::size_t>(idChars, 8) +
           mesh.groups.size() * 128 + 1024;
  }

  void header() {
    if (encoding_ == GmshEncoding::Ascii) {
      out_.text("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
    } else {
      out_.text("$MeshFormat\n4.1 1 8\n");
      out_.i32(1);
      out_.text("\n$EndMeshFormat\n");
    }
  }

  void physicalNames() {
    if (mesh_.groups.empty()) return;
    std::string s = "$PhysicalNames\n" + std::to_string(mesh_.groups.size() + (ungroupedTag_ ? 1 : 0)) + "\n";
    for (std::size_t g = 0; g < mesh_.groups.size(); ++g)
      s += std::to_string(dimensionOf(mesh_.groups[g].kind)) + " " + std::to_string(tags_[g]) + " " +
           quotedName(mesh_.groups[g].name) + "\n";
    if (ungroupedTag_) s += "3 " + std::to_string(ungroupedTag_) + " \"" + std::string(kGmshUngroupedName) + "\"\n";
    out_.text(s + "$EndPhysicalNames\n");
  }

  void physicals(const GroupPartition& part, bool volume = false) {
    if (volume && part.groups.empty() && ungroupedTag_) {
      out_.size(1);
      out_.i32(ungroupedTag_);
      return;
    }
    out_.size(part.groups.size());
    for (std::uint32_t g : part.groups) out_.i32(tags_[g]);
  }

  void entities() {
    out_.text("$Entities\n");
    // Nodes need an entity to live on: with points but no hexes, an empty volume holds them.
    const bool nodeVolume = volumes_.empty() && !mesh_.soup.points.empty();
    out_.size(points_.size());
    out_.size(0);
    out_.size(surfaces_.size());
    out_.size(volumes_.size() + (nodeVolume ? 1 : 0));
    out_.endRecord();
    for (std::size_t e = 0; e < points_.size(); ++e) {
      // A Gmsh point entity has one position: that of its first node.
      out_.i32(std::int32_t(e + 1));
      const kernel::Vec3& p = mesh_.soup.points[points_[e].members.front()];
      for (int k = 0; k < 3; ++k) out_.f64(p[k]);
      physicals(points_[e]);
      out_.endRecord();
    }
    for (std::size_t e = 0; e < surfaces_.size(); ++e) {
      Box box;
      for (std::uint32_t m : surfaces_[e].members)
        for (int c : kernel::hex::kFaceCorners[m % 6]) box.add(mesh_.soup.points[mesh_.soup.hexes[m / 6][c]]);
      boundedEntity(e, box, surfaces_[e]);
    }
    for (std::size_t e = 0; e < volumes_.size(); ++e) {
      Box box;
      for (std::uint32_t h : volumes_[e].members)
        for (std::uint32_t v : mesh_.soup.hexes[h]) box.add(mesh_.soup.points[v]);
      boundedEntity(e, box, volumes_[e], true);
    }
    if (nodeVolume) {
      Box box;
      for (const auto& p : mesh_.soup.points) box.add(p);
      boundedEntity(0, box, GroupPartition{});
    }
    out_.endBinary();
    out_.text("$EndEntities\n");
  }

  // Curves, surfaces and volumes: tag, bounding box, physicals, and no bounding entities
  // (the file carries a mesh, not Gmsh's geometric model).
  void boundedEntity(std::size_t index, const Box& box, const GroupPartition& part, bool volume = false) {
    out_.i32(std::int32_t(index + 1));
    for (double v : box.lo) out_.f64(v);
    for (double v : box.hi) out_.f64(v);
    physicals(part, volume);
    out_.size(0);
    out_.endRecord();
  }

  void nodes() {
    out_.text("$Nodes\n");
    const std::size_t n = mesh_.soup.points.size();
    out_.size(n == 0 ? 0 : 1);
    out_.size(n);
    out_.size(n == 0 ? 0 : 1);
    out_.size(n);
    out_.endRecord();
    if (n != 0) {
      // Every node on volume 1: Gmsh does not require a node to lie on the entity of the
      // elements that use it, and one block keeps the file's node order the soup's.
      out_.i32(3);
      out_.i32(1);
      out_.i32(0);
      out_.size(n);
      out_.endRecord();
      for (std::size_t i = 0; i < n; ++i) {
        out_.size(i + 1);
        out_.endRecord();
      }
      for (const auto& p : mesh_.soup.points) {
        out_.f64(p.x());
        out_.f64(p.y());
        out_.f64(p.z());
        out_.endRecord();
      }
    }
    out_.endBinary();
    out_.text("$EndNodes\n");
  }

  static std::size_t total(const std::vector<GroupPartition>& parts) {
    std::size_t n = 0;
    for (const auto& p : parts) n += p.members.size();
    return n;
  }

  void blockHeader(int dim, std::size_t entity, int type, std::size_t count) {
    out_.i32(dim);
    out_.i32(std::int32_t(entity + 1));
    out_.i32(type);
    out_.size(count);
    out_.endRecord();
  }

  void elements() {
    out_.text("$Elements\n");
    const std::size_t hexes = mesh_.soup.hexes.size();
    const std::size_t count = hexes + total(surfaces_) + total(points_);
    out_.size(volumes_.size() + surfaces_.size() + points_.size());
    out_.size(count);
    out_.size(count == 0 ? 0 : 1);
    out_.size(count);
    out_.endRecord();
    // A hex's tag is its index + 1 whatever entity it lands in, so readers that order
    // elements by tag (Hexforge's does) get the soup's hex order back.
    for (std::size_t e = 0; e < volumes_.size(); ++e) {
      blockHeader(3, e, kHexType, volumes_[e].members.size());
      for (std::uint32_t h : volumes_[e].members) {
        out_.size(std::uint64_t{h} + 1);
        for (std::uint32_t v : mesh_.soup.hexes[h]) out_.size(std::uint64_t{v} + 1);
        out_.endRecord();
      }
    }
    std::uint64_t tag = hexes;
    for (std::size_t e = 0; e < surfaces_.size(); ++e) {
      blockHeader(2, e, kQuadType, surfaces_[e].members.size());
      for (std::uint32_t m : surfaces_[e].members) {
        out_.size(++tag);
        // Hexforge's local faces are counter-clockwise seen from outside: outward normals.
        for (int c : kernel::hex::kFaceCorners[m % 6]) out_.size(std::uint64_t{mesh_.soup.hexes[m / 6][c]} + 1);
        out_.endRecord();
      }
    }
    for (std::size_t e = 0; e < points_.size(); ++e) {
      blockHeader(0, e, kPointType, points_[e].members.size());
      for (std::uint32_t v : points_[e].members) {
        out_.size(++tag);
        out_.size(std::uint64_t{v} + 1);
        out_.endRecord();
      }
    }
    out_.endBinary();
    out_.text("$EndElements\n");
  }

  const GroupedSoup& mesh_;
  GmshEncoding encoding_;
  Emitter out_;
  std::vector<std::int32_t> tags_;
  std::vector<GroupPartition> volumes_;
  std::vector<GroupPartition> surfaces_;
  std::vector<GroupPartition> points_;
  std::int32_t ungroupedTag_ = 0;  // the physical volume of hexes in no group; 0: none
};

void writeGmsh(const std::filesystem::path& path, const GroupedSoup& mesh, GmshEncoding encoding) {
  std::string bytes;
  try {
    bytes = formatGmsh(mesh, encoding);
  } catch (const std::invalid_argument& e) {
    throw FileError(path.string(), 0, std::string("cannot write: ") + e.what());
  }
  writeFileAtomically(path, bytes);
}

}  // namespace

std::string formatGmsh(const GroupedSoup& mesh, GmshEncoding encoding) {
  detail::requireValidGroups(mesh);
  return Writer(mesh, encoding).run();
}

void writeGmshAscii(const std::filesystem::path& path, const GroupedSoup& mesh) {
  writeGmsh(path, mesh, GmshEncoding::Ascii);
}

void writeGmshBinary(const std::filesystem::path& path, const GroupedSoup& mesh) {
  writeGmsh(path, mesh, GmshEncoding::Binary);
}

}  // namespace hexforge::storage
