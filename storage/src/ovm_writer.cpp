// OpenVolumeMesh ASCII writer: the hexes' edges and faces made explicit once each, in the
// order the hexes first use them, so the same mesh always gives the same text.

#include <algorithm>
#include <unordered_map>

#include "hexforge/storage/atomic_write.hpp"
#include "hexforge/storage/ovm.hpp"
#include "ovm_faces.hpp"
#include "text_buffer.hpp"
#include "written_groups.hpp"

namespace hexforge::storage {

namespace {

using namespace detail;

struct PairHash {
  std::size_t operator()(std::uint64_t key) const { return std::hash<std::uint64_t>()(key * 0x9E3779B97F4A7C15ull); }
};

struct QuadKey {
  std::array<std::uint32_t, 4> v;
  bool operator==(const QuadKey&) const = default;
};
struct QuadKeyHash {
  std::size_t operator()(const QuadKey& q) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint32_t x : q.v) h = (h ^ x) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

class Builder {
 public:
  explicit Builder(const kernel::HexSoup& soup) : soup_(soup) {}

  void build() {
    // A face's stored loop starts where the hex that has it as f0 has corner 0, so that
    // hex's first half-face reads back with its own corner 0 first (ovm_faces.hpp).
    for (const auto& hex : soup_.hexes) {
      QuadKey key;
      for (int k = 0; k < 4; ++k) key.v[k] = hex[kInwardFaceCorners[0][k]];
      std::sort(key.v.begin(), key.v.end());
      bottomStart_.emplace(key, hex[0]);
    }
    cells_.reserve(soup_.hexes.size());
    for (const auto& hex : soup_.hexes) {
      std::array<std::uint32_t, 6> cell;
      for (int f = 0; f < 6; ++f) {
        std::array<std::uint32_t, 4> loop;
        for (int k = 0; k < 4; ++k) loop[k] = hex[kInwardFaceCorners[f][k]];
        cell[f] = halfFace(loop);
      }
      cells_.push_back(cell);
    }
  }

  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges_;
  std::vector<std::array<std::uint32_t, 4>> faces_;  // half-edge loops
  std::vector<std::array<std::uint32_t, 6>> cells_;  // half-faces, Hexforge's f0..f5

 private:
  std::uint32_t halfEdge(std::uint32_t from, std::uint32_t to) {
    const std::uint64_t key = std::uint64_t{std::min(from, to)} << 32 | std::max(from, to);
    const auto [it, fresh] = edgeOf_.emplace(key, static_cast<std::uint32_t>(edges_.size()));
    if (fresh) edges_.emplace_back(from, to);
    return 2 * it->second + (edges_[it->second].first == from ? 0 : 1);
  }

  std::uint32_t halfFace(const std::array<std::uint32_t, 4>& loop) {
    QuadKey key{loop};
    std::sort(key.v.begin(), key.v.end());
    const auto [it, fresh] = faceOf_.emplace(key, static_cast<std::uint32_t>(faces_.size()));
    if (fresh) {
      auto start = loop;
      if (const auto b = bottomStart_.find(key); b != bottomStart_.end())
        std::rotate(start.begin(), std::find(start.begin(), start.end(), b->second), start.end());
      std::array<std::uint32_t, 4> hes;
      for (int k = 0; k < 4; ++k) hes[k] = halfEdge(start[k], start[(k + 1) % 4]);
      faces_.push_back(hes);
      loops_.push_back(start);
      return 2 * it->second;
    }
    // A face seen before: the same half-face if it runs the same way round, else the other.
    const auto& first = loops_[it->second];
    const auto k = static_cast<std::size_t>(std::find(first.begin(), first.end(), loop[0]) - first.begin());
    return 2 * it->second + (first[(k + 1) % 4] == loop[1] ? 0 : 1);
  }

  std::vector<std::array<std::uint32_t, 4>> loops_;  // each face's vertices, as first seen
  std::unordered_map<QuadKey, std::uint32_t, QuadKeyHash> bottomStart_;
  const kernel::HexSoup& soup_;
  std::unordered_map<std::uint64_t, std::uint32_t, PairHash> edgeOf_;
  std::unordered_map<QuadKey, std::uint32_t, QuadKeyHash> faceOf_;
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
  TextBuffer out(nv * (3 * (kMaxDoubleChars + 1)) + b.edges_.size() * 2 * (kMaxIntegerChars + 1) +
                 (b.faces_.size() + b.cells_.size()) * 7 * (kMaxIntegerChars + 1) +
                 mesh.groups.size() * 2 * (nv + 6 * b.faces_.size() + mesh.soup.hexes.size()) + 1024);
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
