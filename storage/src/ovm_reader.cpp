// OpenVolumeMesh ASCII reader. Like FileManager it takes keywords in any case and skips
// '#' comments; unlike it, it checks every index and count (FileManager's own reader has
// "TODO: check index validity") and bounds every declared size by the rest of the text.

#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

#include "hexforge/kernel/huge_pages.hpp"
#include "hexforge/storage/ovm.hpp"
#include "ovm_faces.hpp"
#include "text_cursor.hpp"
#include "whole_file.hpp"

namespace hexforge::storage {

namespace {

using detail::quotedToken;
using detail::TextCursor;

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return out;
}

class OvmParser {
 public:
  OvmParser(std::string_view text, const std::string& source) : c_(text, source) { c_.allowComments(true); }

  GroupedSoup run() {
    if (c_.atEnd()) c_.failAt(0, "file is empty");
    if (lower(c_.peek()) == "ovm") {
      c_.token("OVM");
      const std::string kind = lower(c_.token("ASCII or BINARY"));
      if (kind == "binary") c_.fail("binary OVM is not supported; write OVM ASCII");
      if (kind != "ascii") c_.fail("expected 'OVM ASCII', got 'OVM " + kind + "'");
    }
    section("vertices");
    const std::size_t nv = c_.count("the vertex count", 6);
    kernel::reserveHuge(out_.soup.points, nv);
    for (std::size_t i = 0; i < nv; ++i) {
      const double x = c_.real("a coordinate", true), y = c_.real("a coordinate", true), z = c_.real("a coordinate", true);
      out_.soup.points.emplace_back(x, y, z);
    }
    section("edges");
    const std::size_t ne = c_.count("the edge count", 4);
    kernel::reserveHuge(edges_, ne);
    for (std::size_t e = 0; e < ne; ++e) {
      const auto a = index(nv, "edge " + std::to_string(e) + ": vertex");
      const auto b = index(nv, "edge " + std::to_string(e) + ": vertex");
      if (a == b) c_.fail("edge " + std::to_string(e) + " joins vertex " + std::to_string(a) + " to itself");
      edges_.emplace_back(a, b);
    }
    section("faces");
    const std::size_t nf = c_.count("the face count", 4);
    kernel::reserveHuge(faces_, nf);
    kernel::reserveHuge(faceNext_, nf);
    for (std::size_t f = 0; f < nf; ++f) face(f);
    section("polyhedra");
    const std::size_t nc = c_.count("the polyhedron count", 12);
    kernel::reserveHuge(out_.soup.hexes, nc);
    halfFaceOwner_.assign(2 * faces_.size(), kNoOwner);
    for (std::size_t k = 0; k < nc; ++k) cell(k);
    while (!c_.atEnd()) property();
    return std::move(out_);
  }

 private:
  void section(const char* name) {
    const std::string_view t = c_.token(std::string("the '") + name + "' section");
    if (lower(t) != name) c_.fail("expected the section '" + std::string(name) + "', got " + quotedToken(t));
  }

  std::uint32_t index(std::size_t size, const std::string& what) {
    const std::int64_t i = c_.integer(what);
    if (i < 0 || static_cast<std::uint64_t>(i) >= size)
      c_.fail(what + " " + std::to_string(i) + " out of range 0.." + (size ? std::to_string(size - 1) : std::string("(none)")));
    return static_cast<std::uint32_t>(i);
  }

  std::uint32_t heFrom(std::uint32_t he) const { return he & 1 ? edges_[he / 2].second : edges_[he / 2].first; }
  std::uint32_t heTo(std::uint32_t he) const { return he & 1 ? edges_[he / 2].first : edges_[he / 2].second; }

  // Faces other than quads are read (a file may hold them unused) but no hex can use them.
  void face(std::size_t f) {
    const std::string which = "face " + std::to_string(f);
    const std::size_t valence = c_.count(which + ": valence", 2, 1u << 16);
    if (valence < 3) c_.fail(which + " has valence " + std::to_string(valence));
    auto& loop = scratch_;  // reused: no allocation per face
    loop.clear();
    std::uint32_t first = 0, previous = 0;
    for (std::size_t k = 0; k < valence; ++k) {
      const auto he = index(2 * edges_.size(), which + ": half-edge");
      if (k == 0) first = he;
      else if (heFrom(he) != heTo(previous))
        c_.fail(which + ": half-edge " + std::to_string(he) + " does not start where half-edge " +
                std::to_string(previous) + " ends");
      loop.push_back(heFrom(he));
      previous = he;
    }
    if (heTo(previous) != heFrom(first)) c_.fail(which + ": its half-edges do not close a loop");
    if (loop.size() != 4) {
      faces_.push_back({kNotQuad, 0, 0, 0});
      faceNext_.push_back(kNoOwner);
      return;
    }
    // Two faces on the same four vertices would let two cells share a side without sharing
    // a half-face; FileManager never writes such files.
    std::array<std::uint32_t, 4> key{loop[0], loop[1], loop[2], loop[3]};
    std::sort(key.begin(), key.end());
    if (faceHead_.empty()) faceHead_.assign(out_.soup.points.size(), kNoOwner);
    for (std::uint32_t g = faceHead_[key[0]]; g != kNoOwner; g = faceNext_[g]) {
      auto other = faces_[g];
      std::sort(other.begin(), other.end());
      if (other == key) c_.fail(which + " has the same vertices as face " + std::to_string(g));
    }
    faceNext_.push_back(faceHead_[key[0]]);
    faceHead_[key[0]] = static_cast<std::uint32_t>(f);
    faces_.push_back({loop[0], loop[1], loop[2], loop[3]});
  }

  static constexpr std::uint32_t kNotQuad = 0xffffffffu;

  // The other half-face runs the loop backwards from the same first vertex.
  std::array<std::uint32_t, 4> halfFaceLoop(std::uint32_t hf) const {
    auto loop = faces_[hf / 2];
    if (hf & 1) std::reverse(loop.begin() + 1, loop.end());
    return loop;
  }

  // Recovers VTK corners from six inward half-faces: the first is the bottom (0 1 2 3), the
  // one through corners 0 and 1 gives 4 and 5, the one with none of the bottom's gives 7 and 6;
  // then all six must be exactly the hex's faces.
  void cell(std::size_t k) {
    c_.peek();  // past the blanks, so the line is the record's
    const std::size_t line = c_.line();
    const std::string which = "polyhedron " + std::to_string(k);
    const std::size_t valence = c_.count(which + ": valence", 2, 1u << 16);
    auto& hfs = scratch_;  // reused: no allocation per cell
    hfs.clear();
    for (std::size_t i = 0; i < valence; ++i) hfs.push_back(index(2 * faces_.size(), which + ": half-face"));
    auto notHex = [&](const std::string& why) {
      c_.failAt(line, which + " is not a hexahedron (" + why + "): Hexforge reads hexahedra only");
    };
    if (valence != 6) notHex(std::to_string(valence) + " faces");
    std::array<std::array<std::uint32_t, 4>, 6> loops;
    for (int i = 0; i < 6; ++i) {
      if (faces_[hfs[i] / 2][0] == kNotQuad) notHex("face " + std::to_string(hfs[i] / 2) + " is not a quad");
      loops[i] = halfFaceLoop(hfs[i]);
    }
    kernel::HexVertices hex;
    for (int i = 0; i < 4; ++i) hex[i] = loops[0][i];
    auto has = [](const std::array<std::uint32_t, 4>& l, std::uint32_t v) { return std::find(l.begin(), l.end(), v) != l.end(); };
    auto rotatedTo = [](std::array<std::uint32_t, 4> l, std::uint32_t v) {
      std::rotate(l.begin(), std::find(l.begin(), l.end(), v), l.end());
      return l;
    };
    int side = -1, top = -1;
    for (int i = 1; i < 6; ++i) {
      if (has(loops[i], hex[0]) && has(loops[i], hex[1])) side = i;
      if (!has(loops[i], hex[0]) && !has(loops[i], hex[1]) && !has(loops[i], hex[2]) && !has(loops[i], hex[3])) top = i;
    }
    if (side < 0 || top < 0) notHex("its faces do not form a hexahedron");
    const auto s = rotatedTo(loops[side], hex[0]);  // 0 4 5 1
    if (s[3] != hex[1]) notHex("its faces are not consistently oriented");
    hex[4] = s[1];
    hex[5] = s[2];
    if (!has(loops[top], hex[4])) notHex("its faces do not form a hexahedron");
    const auto t = rotatedTo(loops[top], hex[4]);  // 4 7 6 5
    if (t[3] != hex[5]) notHex("its faces are not consistently oriented");
    hex[7] = t[1];
    hex[6] = t[2];
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < i; ++j)
        if (hex[i] == hex[j]) notHex("vertex " + std::to_string(hex[i]) + " is two of its corners");
    // Every half-face must be one of the hex's inward faces, each once; record which.
    std::array<std::uint32_t, 6> local{};
    std::array<bool, 6> used{};
    for (int i = 0; i < 6; ++i) {
      int match = -1;
      for (int f = 0; f < 6 && match < 0; ++f) {
        std::array<std::uint32_t, 4> want;
        for (int q = 0; q < 4; ++q) want[q] = hex[detail::kInwardFaceCorners[f][q]];
        if (!has(loops[i], want[0])) continue;
        if (rotatedTo(loops[i], want[0]) == want) match = f;
      }
      if (match < 0 || used[match]) notHex("its faces do not form a hexahedron");
      used[match] = true;
      local[match] = hfs[i];
    }
    // In OpenVolumeMesh a half-face bounds at most one cell; one used twice is a duplicate
    // or overlapping cell (faces are unique, see face()), which only here can be named.
    for (std::uint32_t hf : local) {
      if (halfFaceOwner_[hf] != kNoOwner)
        c_.failAt(line, which + " uses half-face " + std::to_string(hf) + " of polyhedron " +
                            std::to_string(halfFaceOwner_[hf] / 6) + " (duplicate or overlapping cells)");
    }
    for (int f = 0; f < 6; ++f) halfFaceOwner_[local[f]] = static_cast<std::uint32_t>(out_.soup.hexes.size() * 6 + f);
    out_.soup.hexes.push_back(hex);
  }

  // `ENTITY TYPE "name"` and one value per entity. Group properties hold 0/1 integers.
  void property() {
    const std::size_t line = c_.line();
    const std::string entity = lower(c_.token("a property's entity"));
    const std::string type = lower(c_.token("a property's type"));
    const std::string_view rest = c_.restOfLine();
    const auto open = rest.find('"'), close = rest.rfind('"');
    if (open == std::string_view::npos || close == open) c_.failAt(line, "property without a quoted name");
    const std::string name(rest.substr(open + 1, close - open - 1));
    std::size_t count = 0;
    if (entity == "vprop") count = out_.soup.points.size();
    else if (entity == "eprop") count = edges_.size();
    else if (entity == "heprop") count = 2 * edges_.size();
    else if (entity == "fprop") count = faces_.size();
    else if (entity == "hfprop") count = 2 * faces_.size();
    else if (entity == "cprop") count = out_.soup.hexes.size();
    else if (entity == "mprop") count = 1;
    else c_.failAt(line, "unknown property entity " + quotedToken(entity) + " (vprop, eprop, heprop, fprop, hfprop, cprop, mprop)");
    static constexpr std::string_view kIntegers[] = {"bool", "int", "uint", "short", "long", "ulong", "char", "uchar"};
    const bool integer = std::find(std::begin(kIntegers), std::end(kIntegers), type) != std::end(kIntegers);
    const bool grouping = integer && (entity == "vprop" || entity == "hfprop" || entity == "cprop");
    if (!integer && type != "float" && type != "double") {
      // Values of other types (vectors, strings, maps) cannot be skipped without knowing
      // their layout, and nothing Hexforge reads comes after them.
      out_.notes.push_back("skipped the properties from line " + std::to_string(line) + " on ('" + name + "' has type " +
                           type + ")");
      while (!c_.atEnd()) c_.token("");
      return;
    }
    if (count > c_.remaining() / 2) c_.fail("property '" + name + "' is longer than the rest of the file");
    std::vector<double> values;
    values.reserve(count);
    bool flags = grouping;
    for (std::size_t i = 0; i < count; ++i) {
      const double v = c_.real("a value of property '" + name + "'", false);
      flags = flags && (v == 0 || v == 1);
      values.push_back(v);
    }
    if (flags && name.empty()) {
      out_.notes.push_back("ignored the " + entity + " without a name at line " + std::to_string(line));
      return;
    }
    if (!flags) {
      out_.notes.push_back("ignored " + entity + " " + type + " '" + name + "': not a Hexforge group property");
      return;
    }
    FileGroup g{.name = name, .kind = FileGroupKind::Hexes};
    if (entity == "vprop") {
      g.kind = FileGroupKind::Vertices;
      for (std::size_t v = 0; v < count; ++v)
        if (values[v] == 1) g.members.push_back(static_cast<std::uint32_t>(v));
    } else if (entity == "cprop") {
      for (std::size_t h = 0; h < count; ++h)
        if (values[h] == 1) g.members.push_back(static_cast<std::uint32_t>(h));
    } else {
      g.kind = FileGroupKind::Faces;
      // A flagged half-face that no hex uses (the outside of a boundary face) names no
      // hex face, so it is left out with a note.
      std::size_t orphans = 0;
      for (std::size_t hf = 0; hf < count; ++hf)
        if (values[hf] == 1) {
          if (hf >= halfFaceOwner_.size() || halfFaceOwner_[hf] == kNoOwner) ++orphans;
          else g.members.push_back(halfFaceOwner_[hf]);
        }
      std::sort(g.members.begin(), g.members.end());
      if (orphans)
        out_.notes.push_back("hfprop '" + name + "': " + std::to_string(orphans) + " flagged half-faces belong to no hexahedron");
    }
    out_.groups.push_back(std::move(g));
  }

  TextCursor c_;
  GroupedSoup out_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges_;
  std::vector<std::array<std::uint32_t, 4>> faces_;  // vertex loops; [0] = kNotQuad for others
  // Per half-face, hex * 6 + local face of the cell that uses it.
  static constexpr std::uint32_t kNoOwner = 0xffffffffu;
  std::vector<std::uint32_t> halfFaceOwner_;
  // Quad faces in lists hung off their smallest vertex, to find repeated faces with a few
  // compares and no hashing.
  std::vector<std::uint32_t> faceHead_, faceNext_;
  std::vector<std::uint32_t> scratch_;
};

}  // namespace

GroupedSoup parseOvm(std::string_view text, const std::string& sourceName) { return OvmParser(text, sourceName).run(); }

GroupedSoup readOvm(const std::filesystem::path& path) {
  return parseOvm(detail::readWholeFile(path, ".ovm"), path.string());
}

}  // namespace hexforge::storage
