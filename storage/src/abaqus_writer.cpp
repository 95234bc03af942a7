// Abaqus .inp writer: nodes, one C3D8 element block, and the groups as sets. Side sets
// become element-based surfaces: for each face number an internal element set of the
// faces' hexes, and a *SURFACE listing those sets with their face labels.

#include <algorithm>
#include <array>
#include <cctype>
#include <set>
#include <stdexcept>

#include "hexforge/storage/abaqus.hpp"
#include "hexforge/storage/atomic_write.hpp"
#include "soup_groups.hpp"
#include "text_buffer.hpp"

namespace hexforge::storage {

namespace {

// Abaqus reads at most 16 entries from a data line of a set.
constexpr int kIdsPerLine = 16;
// Labels are at most 80 characters.
constexpr std::size_t kMaxLabel = 80;

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Set and surface names as Abaqus labels: letters, digits, '_' and '-', starting with a
// letter, at most 80 characters, unique ignoring case (Abaqus ignores it). Names that are
// already labels are kept as they are.
class Labels {
 public:
  std::string make(const std::string& wanted) {
    std::string s;
    for (char c : wanted) {
      const auto u = static_cast<unsigned char>(c);
      s += std::isalnum(u) || c == '_' || c == '-' ? c : '_';
    }
    if (s.empty() || !std::isalpha(static_cast<unsigned char>(s.front()))) s = "G" + s;
    s.resize(std::min(s.size(), kMaxLabel));
    std::string label = s;
    for (int k = 2; used_.count(lower(label)); ++k) {
      const std::string suffix = "_" + std::to_string(k);
      label = s.substr(0, kMaxLabel - suffix.size()) + suffix;
    }
    used_.insert(lower(label));
    return label;
  }

 private:
  std::set<std::string> used_;
};

void idLines(detail::TextBuffer& out, const std::vector<std::uint32_t>& ids) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    char* p = out.reserve(detail::kMaxIntegerChars + 2);
    p = detail::writeInteger(p, std::uint64_t{ids[i]} + 1);
    const bool last = i + 1 == ids.size() || (i + 1) % kIdsPerLine == 0;
    if (last) {
      *p++ = '\n';
    } else {
      *p++ = ',';
      *p++ = ' ';
    }
    out.commit(p);
  }
}

}  // namespace

std::string formatAbaqus(const GroupedSoup& mesh) {
  using namespace detail;
  requireValidGroups(mesh);
  std::size_t members = 0;
  for (const auto& g : mesh.groups) members += g.members.size();
  const std::size_t idChars = decimalDigits(mesh.soup.points.size() + mesh.soup.hexes.size()) + 2;
  TextBuffer out(mesh.soup.points.size() * (3 * (kMaxDoubleChars + 2) + idChars + 1) +
                 mesh.soup.hexes.size() * 9 * idChars + members * idChars + mesh.groups.size() * 256 + 256);

  out.append("*HEADING\nHexforge hexahedral mesh\n*NODE\n");
  for (std::size_t i = 0; i < mesh.soup.points.size(); ++i) {
    char* p = out.reserve(3 * (kMaxDoubleChars + 2) + kMaxIntegerChars + 1);
    p = writeInteger(p, std::uint64_t{i} + 1);
    for (int k = 0; k < 3; ++k) {
      *p++ = ',';
      *p++ = ' ';
      p = writeDouble(p, mesh.soup.points[i][k]);
    }
    *p++ = '\n';
    out.commit(p);
  }
  // C3D8's node order is VTK's: nodes 1-4 one face, 5-8 the opposite one, 1-5 an edge.
  out.append("*ELEMENT, TYPE=C3D8\n");
  for (std::size_t h = 0; h < mesh.soup.hexes.size(); ++h) {
    char* p = out.reserve(9 * (kMaxIntegerChars + 2) + 1);
    p = writeInteger(p, std::uint64_t{h} + 1);
    for (std::uint32_t v : mesh.soup.hexes[h]) {
      *p++ = ',';
      *p++ = ' ';
      p = writeInteger(p, std::uint64_t{v} + 1);
    }
    *p++ = '\n';
    out.commit(p);
  }

  Labels labels;
  std::vector<std::string> names;
  for (const auto& g : mesh.groups) names.push_back(labels.make(g.name));
  for (std::size_t gi = 0; gi < mesh.groups.size(); ++gi) {
    const FileGroup& g = mesh.groups[gi];
    switch (g.kind) {
      case FileGroupKind::Hexes:
        out.append("*ELSET, ELSET=" + names[gi] + "\n");
        idLines(out, g.members);
        break;
      case FileGroupKind::Vertices:
        out.append("*NSET, NSET=" + names[gi] + "\n");
        idLines(out, g.members);
        break;
      case FileGroupKind::Faces: {
        // Hexforge's f0..f5 are Abaqus' S1..S6 (docs/mesh-formats.md has the table).
        std::array<std::vector<std::uint32_t>, 6> byFace;
        for (std::uint32_t m : g.members) byFace[m % 6].push_back(m / 6);
        std::array<std::string, 6> sets;
        for (int f = 0; f < 6; ++f) {
          if (byFace[f].empty()) continue;
          sets[f] = labels.make(names[gi] + "_S" + std::to_string(f + 1));
          // INTERNAL: a helper of the surface, not a set of its own (Abaqus/CAE's usage).
          out.append("*ELSET, ELSET=" + sets[f] + ", INTERNAL\n");
          idLines(out, byFace[f]);
        }
        out.append("*SURFACE, TYPE=ELEMENT, NAME=" + names[gi] + "\n");
        for (int f = 0; f < 6; ++f)
          if (!sets[f].empty()) out.append(sets[f] + ", S" + std::to_string(f + 1) + "\n");
        break;
      }
    }
  }
  return std::move(out).take();
}

void writeAbaqus(const std::filesystem::path& path, const GroupedSoup& mesh) {
  std::string text;
  try {
    text = formatAbaqus(mesh);
  } catch (const std::invalid_argument& e) {
    throw FileError(path.string(), 0, std::string("cannot write: ") + e.what());
  }
  writeFileAtomically(path, text);
}

}  // namespace hexforge::storage
