// OpenVolumeMesh ASCII writer: the hexes' edges and faces made explicit once each, in the
// order the hexes first use them, so the same mesh always gives the same text.

#include <algorithm>

#include "hexforge/kernel/huge_pages.hpp"

#include "hexforge/storage/atomic_write.hpp"
#include "hexforge/storage/ovm.hpp"
#include "ovm_faces.hpp"
#include "text_buffer.hpp"
#include "written_groups.hpp"

namespace hexforge::storage {

namespace {

using namespace detail;

constexpr std::uint32_t kNone = 0xffffffffu;

// Edges and faces are found through singly linked lists hung off their smallest vertex
// (arrays only): a hex mesh has a handful of each per vertex, so this is a few compares
// per lookup with no hashing or per-entry allocation (a hash map took ~10 s for 1M hexes).
class Builder {
 public:
  explicit Builder(const kernel::HexSoup& soup)
      : soup_(soup) {
    // Large and touched once: huge pages save most of the page-fault time (huge_pages.hpp).
    kernel::reserveHuge(edgeHead_, soup.points.size());
    kernel::reserveHuge(faceHead_, soup.points.size());
    edgeHead_.assign(soup.points.size(), kNone);
    faceHead_.assign(soup.points.size(), kNone);
  }

  void build() {
    const std::size_t n = soup_.hexes.size();
    kernel::reserveHuge(cells_, n);
    kernel::reserveHuge(loops_, 3 * n + 3);
    kernel::reserveHuge(keys_, 3 * n + 3);
    kernel::reserveHuge(faceNext_, 3 * n + 3);
    for (const auto& hex : soup_.hexes) {
      std::array<std::uint32_t, 6> cell;
      for (int f = 0; f < 6; ++f) {
        std::array<std::uint32_t, 4> loop;
        for (int k = 0; k < 4; ++k) loop[k] = hex[kInwardFaceCorners[f][k]];
        cell[f] = halfFace(loop);
      }
      cells_.push_back(cell);
    }
    // A face's loop starts where the hex that has it as f0 has corner 0, so that hex's first
    // half-face reads back with its own corner 0 first (ovm_faces.hpp). Both half-faces of
    // a face start at the same vertex, so rotating the loop changes no orientation.
    for (std::size_t h = 0; h < n; ++h) {
      auto& loop = loops_[cells_[h][0] / 2];
      std::rotate(loop.begin(), std::find(loop.begin(), loop.end(), soup_.hexes[h][0]), loop.end());
    }
    kernel::reserveHuge(edgeNext_, 3 * n + 3 * soup_.points.size());
    kernel::reserveHuge(edges_, edgeNext_.capacity());
    kernel::reserveHuge(faces_, loops_.size());
    for (const auto& loop : loops_) {
      std::array<std::uint32_t, 4> hes;
      for (int k = 0; k < 4; ++k) hes[k] = halfEdge(loop[k], loop[(k + 1) % 4]);
      faces_.push_back(hes);
    }
  }

  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges_;
  std::vector<std::array<std::uint32_t, 4>> faces_;  // half-edge loops
  std::vector<std::array<std::uint32_t, 6>> cells_;  // half-faces, Hexforge's f0..f5

 private:
  std::uint32_t halfEdge(std::uint32_t from, std::uint32_t to) {
    const std::uint32_t low = std::min(from, to), high = std::max(from, to);
    for (std::uint32_t e = edgeHead_[low]; e != kNone; e = edgeNext_[e])
      if (std::max(edges_[e].first, edges_[e].second) == high) return 2 * e + (edges_[e].first == from ? 0 : 1);
    const auto e = static_cast<std::uint32_t>(edges_.size());
    edges_.emplace_back(from, to);
    edgeNext_.push_back(edgeHead_[low]);
    edgeHead_[low] = e;
    return 2 * e;
  }

  // A face seen before is the same half-face if it runs the same way round, else the other.
  std::uint32_t halfFace(const std::array<std::uint32_t, 4>& loop) {
    auto key = loop;
    std::sort(key.begin(), key.end());
    for (std::uint32_t f = faceHead_[key[0]]; f != kNone; f = faceNext_[f]) {
      if (keys_[f] != key) continue;
      const auto& first = loops_[f];
      const auto k = static_cast<std::size_t>(std::find(first.begin(), first.end(), loop[0]) - first.begin());
      return 2 * f + (first[(k + 1) % 4] == loop[1] ? 0 : 1);
    }
    const auto f = static_cast<std::uint32_t>(loops_.size());
    loops_.push_back(loop);
    keys_.push_back(key);
    faceNext_.push_back(faceHead_[key[0]]);
    faceHead_[key[0]] = f;
    return 2 * f;
  }

  const kernel::HexSoup& soup_;
  std::vector<std::uint32_t> edgeHead_, edgeNext_, faceHead_, faceNext_;
  std::vector<std::array<std::uint32_t, 4>> loops_;  // each face's vertices
  std::vector<std::array<std::uint32_t, 4>> keys_;   // and the same sorted, to compare
};

}  // namespace

std::string formatOvm(const GroupedSoup& mesh, const std::string& file) {
  checkGroups(mesh, "OVM export");
  for (const auto& g : mesh.groups)
    if (g.name.find_first_of("\"\n\r") != std::string::npos)
      throw FileError(file, 0, "group name '" + g.name + "' cannot be an OpenVolumeMesh property name (it holds '\"' or a line break)");
  Builder b(mesh.soup);
  b.build();
  const std::size_t nv = mesh.soup.points.size();
  // A tight bound: TextBuffer zero-fills what it reserves, and a loose one (21 characters a
  // number) cost more than the writing.
  const std::size_t vertexDigits = decimalDigits(nv) + 1, edgeDigits = decimalDigits(2 * b.edges_.size()) + 1,
                    faceDigits = decimalDigits(2 * b.faces_.size()) + 1;
  std::size_t flags = 0;
  for (const auto& g : mesh.groups)
    flags += 2 * (g.kind == FileGroupKind::Hexes ? mesh.soup.hexes.size()
                  : g.kind == FileGroupKind::Faces ? 2 * b.faces_.size()
                                                   : nv) + g.name.size() + 32;
  TextBuffer out(nv * 3 * (kMaxDoubleChars + 1) + b.edges_.size() * 2 * vertexDigits +
                 b.faces_.size() * (2 + 4 * edgeDigits) + b.cells_.size() * (2 + 6 * faceDigits) + flags + 1024);
  out.append("OVM ASCII\nVertices\n");
  out.appendLine(nv);
  for (const auto& p : mesh.soup.points) {
    char* q = out.reserve(3 * (kMaxDoubleChars + 1));
    q = writeDouble(q, p.x());
    *q++ = ' ';
    q = writeDouble(q, p.y());
    *q++ = ' ';
    q = writeDouble(q, p.z());
    *q++ = '\n';
    out.commit(q);
  }
  out.append("Edges\n");
  out.appendLine(b.edges_.size());
  for (const auto& [from, to] : b.edges_) {
    char* q = out.reserve(2 * (kMaxIntegerChars + 1));
    q = writeInteger(q, from);
    *q++ = ' ';
    q = writeInteger(q, to);
    *q++ = '\n';
    out.commit(q);
  }
  auto list = [&out](const auto& items) {
    out.appendLine(items.size());
    for (const auto& item : items) {
      char* q = out.reserve((item.size() + 1) * (kMaxIntegerChars + 1));
      q = writeInteger(q, item.size());
      for (std::uint32_t x : item) {
        *q++ = ' ';
        q = writeInteger(q, x);
      }
      *q++ = '\n';
      out.commit(q);
    }
  };
  out.append("Faces\n");
  list(b.faces_);
  out.append("Polyhedra\n");
  list(b.cells_);
  // In group order, so groups read back in the order they were written.
  auto values = [&out](const std::vector<char>& flags) {
    for (char f : flags) out.append(f ? "1\n" : "0\n");
  };
  for (const auto& g : mesh.groups) {
    std::vector<char> flags;
    switch (g.kind) {
      case FileGroupKind::Hexes:
        flags.assign(mesh.soup.hexes.size(), 0);
        for (auto h : g.members) flags[h] = 1;
        out.append("CProp bool \"" + g.name + "\"\n");
        break;
      case FileGroupKind::Faces:
        flags.assign(2 * b.faces_.size(), 0);
        for (auto m : g.members) flags[b.cells_[m / 6][m % 6]] = 1;
        out.append("HFProp bool \"" + g.name + "\"\n");
        break;
      case FileGroupKind::Vertices:
        flags.assign(nv, 0);
        for (auto v : g.members) flags[v] = 1;
        out.append("VProp bool \"" + g.name + "\"\n");
        break;
    }
    values(flags);
  }
  return std::move(out).take();
}

void writeOvm(const std::filesystem::path& path, const GroupedSoup& mesh) {
  writeFileAtomically(path, formatOvm(mesh, path.string()));
}

}  // namespace hexforge::storage
