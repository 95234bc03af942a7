// Gmsh .msh reader: MSH 2.2 and 4.1, ASCII and binary, in one pass over the bytes. The file
// is untrusted: every count is bounded by the bytes left before anything is allocated from
// it, every tag is checked, and an error names the line (ASCII) or the byte offset (binary).

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "hex_face_lookup.hpp"
#include "hexforge/kernel/huge_pages.hpp"
#include "hexforge/storage/gmsh.hpp"
#include "soup_groups.hpp"
#include "token_text.hpp"
#include "whole_file.hpp"

namespace hexforge::storage {

namespace {

// Ids are 32-bit everywhere in Hexforge, so no file can hold more nodes or hexes.
constexpr std::uint64_t kMaxCount = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint32_t kNoNode = std::numeric_limits<std::uint32_t>::max();

struct ElementType {
  int type;
  int nodes;
  int dim;
  const char* name;  // plural, for messages
};

// Gmsh's element types (GmshDefines.h) up to the common high orders: the node count is
// needed to step over a record, the name to say what was refused.
constexpr ElementType kElementTypes[] = {
    {1, 2, 1, "lines"},
    {2, 3, 2, "triangles"},
    {3, 4, 2, "quadrangles"},
    {4, 4, 3, "tetrahedra"},
    {5, 8, 3, "hexahedra"},
    {6, 6, 3, "prisms"},
    {7, 5, 3, "pyramids"},
    {8, 3, 1, "second-order lines"},
    {9, 6, 2, "second-order triangles"},
    {10, 9, 2, "9-node quadrangles"},
    {11, 10, 3, "10-node tetrahedra"},
    {12, 27, 3, "27-node hexahedra"},
    {13, 18, 3, "18-node prisms"},
    {14, 14, 3, "14-node pyramids"},
    {15, 1, 0, "points"},
    {16, 8, 2, "8-node quadrangles"},
    {17, 20, 3, "20-node hexahedra"},
    {18, 15, 3, "15-node prisms"},
    {19, 13, 3, "13-node pyramids"},
    {20, 9, 2, "9-node triangles"},
    {21, 10, 2, "10-node triangles"},
    {22, 12, 2, "12-node triangles"},
    {23, 15, 2, "15-node triangles"},
    {24, 15, 2, "15-node incomplete triangles"},
    {25, 21, 2, "21-node triangles"},
    {26, 4, 1, "fourth-order lines"},
    {27, 5, 1, "fifth-order lines"},
    {28, 6, 1, "sixth-order lines"},
    {29, 20, 3, "20-node tetrahedra"},
    {30, 35, 3, "35-node tetrahedra"},
    {31, 56, 3, "56-node tetrahedra"},
    {92, 64, 3, "64-node hexahedra"},
    {93, 125, 3, "125-node hexahedra"},
};

const ElementType* elementType(std::int64_t type) {
  for (const auto& t : kElementTypes)
    if (t.type == type) return &t;
  return nullptr;
}

constexpr int kHex = 5, kQuad = 3, kPoint = 15, kLine = 1, kTriangle = 2;

const char* dimensionWord(int dim) {
  static constexpr const char* kWords[] = {"point", "curve", "surface", "volume"};
  return dim >= 0 && dim <= 3 ? kWords[dim] : "?";
}

// What a number is, for messages. Records are the hot path of a large import, so their
// fields are described by parts and turned into text only for an error.
class Field {
 public:
  // Cold paths pass the whole text.
  Field(std::string text) : text_(std::move(text)) {}
  Field(const char* text) : text_(text) {}
  Field(const char* section, std::uint64_t number, const char* item, std::uint64_t itemNumber, const char* name)
      : section_(section), number_(number), item_(item), itemNumber_(itemNumber), name_(name) {}
  Field named(const char* name) const {
    Field f = *this;
    f.name_ = name;
    return f;
  }
  std::string str() const {
    if (!section_) return text_;
    std::string s = section_;
    if (number_) s += " " + std::to_string(number_);
    if (item_) s += std::string(", ") + item_ + " " + std::to_string(itemNumber_);
    if (name_) s += std::string(": ") + name_;
    return s;
  }

 private:
  std::string text_;
  const char* section_ = nullptr;
  std::uint64_t number_ = 0;
  const char* item_ = nullptr;
  std::uint64_t itemNumber_ = 0;
  const char* name_ = nullptr;
};

struct PhysicalKey {
  int dim;
  std::int32_t tag;
  auto operator<=>(const PhysicalKey&) const = default;
};

// A hex as read: its element tag (the order Hexforge numbers hexes in) and which set of
// physical tags its entity (4.1) or its own tags (2.2) give it.
struct RawHex {
  std::uint64_t tag;
  std::uint32_t physicals;  // index into Parser::physicalSets_
  kernel::HexVertices nodes;
};

struct RawQuad {
  std::uint32_t physicals;
  std::array<std::uint32_t, 4> nodes;
};

struct RawPoint {
  std::uint32_t physicals;
  std::uint32_t node;
};

class Parser {
 public:
  Parser(std::string_view bytes, const std::string& source) : data_(bytes), source_(source) {}

  GroupedSoup run() {
    if (data_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // a UTF-8 byte-order mark from an editor
    meshFormat();
    while (skipBlanks()) {
      const std::size_t line = line_;
      const std::size_t at = pos_;
      const std::string_view name = token();
      if (name.empty() || name.front() != '$')
        fail(line, at, "expected a section such as $Nodes, got " + detail::quotedToken(name));
      endOfLine(name);  // binary data may follow the header's newline
      section(name, line, at);
    }
    if (nodesLine_ == 0) fail(0, 0, "no $Nodes section");
    if (elementsLine_ == 0) fail(0, 0, "no $Elements section");
    return assemble();
  }

 private:
  // ---- positions and errors --------------------------------------------------------------

  [[noreturn]] void fail(std::size_t line, std::size_t at, const std::string& problem) const {
    // Line numbers mean nothing once binary data has passed, so binary files give offsets.
    if (binary_) throw FileError(source_, 0, "byte " + std::to_string(at) + ": " + problem);
    throw FileError(source_, line, problem);
  }
  [[noreturn]] void failHere(const std::string& problem) const { fail(line_, pos_, problem); }

  std::size_t remaining() const { return data_.size() - pos_; }

  // ---- text ------------------------------------------------------------------------------

  // Moves past blanks and newlines; false at the end. Control bytes are an error in text:
  // a damaged file or binary data where text was expected.
  bool skipBlanks() {
    while (pos_ < data_.size()) {
      const char c = data_[pos_];
      if (c == '\n') {
        ++line_;
      } else if (c != ' ' && c != '\t' && c != '\r' && c != '\v' && c != '\f') {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f)
          failHere("control byte " + detail::escapedByte(u) + " where text was expected (binary data or a damaged file?)");
        return true;
      }
      ++pos_;
    }
    return false;
  }

  std::string_view token() {
    const std::size_t start = pos_;
    while (pos_ < data_.size()) {
      const auto u = static_cast<unsigned char>(data_[pos_]);
      if (u <= 0x20 || u == 0x7f) break;
      ++pos_;
    }
    return data_.substr(start, pos_ - start);
  }

  // After a line that binary data follows: the rest of the line must be blank, and exactly
  // one newline is consumed (a blank byte after it is already data).
  void endOfLine(std::string_view after) {
    while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\t' || data_[pos_] == '\r')) ++pos_;
    if (pos_ == data_.size()) failHere("file ends after " + std::string(after));
    if (data_[pos_] != '\n') failHere("expected the end of the line after " + std::string(after) + ", got " + detail::quotedToken(peek()));
    ++pos_;
    ++line_;
  }

  std::string_view peek() const {
    std::size_t q = pos_;
    while (q < data_.size() && static_cast<unsigned char>(data_[q]) > 0x20 && data_[q] != 0x7f) ++q;
    return data_.substr(pos_, q - pos_);
  }

  // The next text number; `what` names it in messages ("$Nodes: node tag").
  template <class T>
  T textNumber(const Field& what) {
    if (!skipBlanks()) failHere(what.str() + ": file ends here");
    const std::size_t at = pos_;
    const std::size_t line = line_;
    const std::string_view t = token();
    T value{};
    const char* first = t.data();
    if (!t.empty() && t.front() == '+') ++first;  // fscanf-based writers may emit it
    if constexpr (std::is_unsigned_v<T>)
      if (!t.empty() && t.front() == '-') fail(line, at, what.str() + " " + detail::quotedToken(t) + " is negative");
    const auto [end, ec] = std::from_chars(first, t.data() + t.size(), value);
    if (ec == std::errc::result_out_of_range && end == t.data() + t.size())
      fail(line, at, what.str() + " " + detail::quotedToken(t) + " is out of range");
    if (ec != std::errc() || end != t.data() + t.size()) {
      if (!t.empty() && t.front() == '$')
        fail(line, at, what.str() + ": expected a number, found " + detail::quotedToken(t) + " (does a count match its records?)");
      fail(line, at, what.str() + ": expected " + (std::is_floating_point_v<T> ? "a number" : "an integer") + ", got " +
                         detail::quotedToken(t));
    }
    if constexpr (std::is_floating_point_v<T>)
      if (!std::isfinite(value)) fail(line, at, what.str() + " " + detail::quotedToken(t) + " is not finite");
    return value;
  }

  void expectEnd(std::string_view section) {
    const std::string end = "$End" + std::string(section.substr(1));
    if (!skipBlanks()) failHere(std::string(section) + ": file ends before " + end);
    const std::size_t at = pos_;
    const std::size_t line = line_;
    const std::string_view t = token();
    if (t != end)
      fail(line, at, std::string(section) + ": expected " + end + ", got " + detail::quotedToken(t) +
                         (t.empty() || t.front() == '$' ? "" : " (does a count match its records?)"));
  }

  // ---- numbers in either encoding ---------------------------------------------------------

  template <class T>
  T raw(const Field& what) {
    if (remaining() < sizeof(T))
      failHere(what.str() + ": file ends (needs " + std::to_string(sizeof(T)) + " bytes, " + std::to_string(remaining()) +
               " remain)");
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }

  // A size_t field of MSH 4.1 (counts, node and element tags).
  std::uint64_t size(const Field& what) {
    if (binaryData_) return raw<std::uint64_t>(what);
    return textNumber<std::uint64_t>(what);
  }

  // An int field (dimensions, entity, physical and type tags; all tags of MSH 2.2 binary).
  std::int64_t integer(const Field& what) {
    if (binaryData_) return raw<std::int32_t>(what);
    const std::int64_t v = textNumber<std::int64_t>(what);
    if (v < std::numeric_limits<std::int32_t>::min() || v > std::numeric_limits<std::int32_t>::max())
      failHere(what.str() + " " + std::to_string(v) + " does not fit in 32 bits");
    return v;
  }

  double real(const Field& what) {
    if (!binaryData_) return textNumber<double>(what);
    const std::size_t at = pos_;
    const double v = raw<double>(what);
    if (!std::isfinite(v)) fail(0, at, what.str() + " is not finite (" + std::to_string(v) + ")");
    return v;
  }

  // A count whose items take at least `minBytes` each (binary) or `minChars` (text, a digit
  // and a blank per number): refused when the rest of the file could not hold them, so no
  // declared size is ever allocated blindly.
  std::uint64_t count(const std::string& what, std::uint64_t value, std::size_t minBytes, std::size_t minChars,
                      std::size_t at, std::size_t line) const {
    const std::size_t per = binaryData_ ? minBytes : minChars;
    if (per != 0 && value > remaining() / per)
      fail(line, at, what + " " + std::to_string(value) + " is more than the " + std::to_string(remaining()) +
                         " bytes left could hold");
    return value;
  }

  // Numbers are raw bytes inside a binary file's payloads and text everywhere else (the
  // headers, $PhysicalNames, 2.2's counts); errors name byte offsets in the whole file.
  struct BinaryPayload {
    explicit BinaryPayload(Parser& p) : parser(p) { parser.binaryData_ = parser.binary_; }
    ~BinaryPayload() { parser.binaryData_ = false; }
    BinaryPayload(const BinaryPayload&) = delete;
    BinaryPayload& operator=(const BinaryPayload&) = delete;
    Parser& parser;
  };

  // ---- sections ---------------------------------------------------------------------------

  void meshFormat() {
    if (!skipBlanks()) fail(0, 0, "file is empty");
    const std::size_t at = pos_;
    const std::string_view head = token();
    if (head != "$MeshFormat") fail(line_, at, "not a Gmsh .msh file: expected $MeshFormat, got " + detail::quotedToken(head));
    endOfLine("$MeshFormat");
    skipBlanks();
    const std::size_t versionAt = pos_;
    const std::size_t versionLine = line_;
    const std::string_view version = token();
    if (version == "4.1") {
      v41_ = true;
    } else if (version == "2.2" || version == "2.1" || version == "2" || version == "2.0") {
      v41_ = false;  // 2.x files share one layout
    } else {
      fail(versionLine, versionAt,
           "MSH version " + detail::quotedToken(version) + " is not supported (Hexforge reads 2.2 and 4.1; Gmsh converts: "
           "gmsh in.msh -save -format msh41 -o out.msh)");
    }
    const auto fileType = textNumber<std::int64_t>("$MeshFormat: file type");
    if (fileType != 0 && fileType != 1)
      failHere("$MeshFormat: file type " + std::to_string(fileType) + " is neither 0 (ASCII) nor 1 (binary)");
    const auto dataSize = textNumber<std::int64_t>("$MeshFormat: data size");
    if (fileType == 1) {
      if (dataSize != 8)
        failHere("$MeshFormat: data size " + std::to_string(dataSize) + " is not supported (binary files need 8)");
      endOfLine("the $MeshFormat line");
      binary_ = true;
      const std::size_t markAt = pos_;
      const auto one = raw<std::int32_t>("$MeshFormat: byte-order mark");
      if (one != 1) {
        if (one == 0x01000000) fail(0, markAt, "binary .msh written with the other byte order is not supported");
        fail(0, markAt, "$MeshFormat: byte-order mark is " + std::to_string(one) + ", not 1");
      }
    }
    expectEnd("$MeshFormat");
  }

  void section(std::string_view name, std::size_t line, std::size_t at) {
    if (name == "$PhysicalNames") return physicalNames(line, at);
    if (name == "$Entities" && v41_) return entities(line, at);
    if (name == "$PartitionedEntities")
      fail(line, at, "partitioned meshes ($PartitionedEntities) are not supported: save the mesh unpartitioned");
    if (name == "$Nodes") return v41_ ? nodes41(line, at) : nodes22(line, at);
    if (name == "$Elements") return v41_ ? elements41(line, at) : elements22(line, at);
    if (name.size() > 4 && name.substr(0, 4) == "$End") fail(line, at, detail::quotedToken(name) + " without its section");
    skipSection(name, line, at);
  }

  // Sections Hexforge has no use for ($NodeData, $Periodic, comments, and any unknown
  // section, which Gmsh's own rule says to ignore) are stepped over to their end marker.
  void skipSection(std::string_view name, std::size_t line, std::size_t at) {
    const std::string end = "\n$End" + std::string(name.substr(1));
    const std::size_t found = data_.find(end, pos_ - 1);  // the header's newline may end an empty section
    if (found == std::string_view::npos)
      fail(line, at, detail::quotedToken(name) + " has no $End" + std::string(name.substr(1)));
    if (found > pos_) line_ += std::size_t(std::count(data_.begin() + pos_, data_.begin() + found, '\n'));
    pos_ = found;
    expectEnd(name);
    notes_.push_back("skipped section " + std::string(name));
  }

  void once(std::size_t& seenAt, std::string_view name, std::size_t line, std::size_t at) const {
    if (seenAt != 0) fail(line, at, "second " + std::string(name) + " section");
    seenAt = line;
  }

  void physicalNames(std::size_t line, std::size_t at) {
    once(physicalNamesLine_, "$PhysicalNames", line, at);
    // Text in binary files too.
    const auto n = textNumber<std::uint64_t>("$PhysicalNames: count");
    count("$PhysicalNames: count", n, 0, 6, pos_, line_);
    for (std::uint64_t i = 0; i < n; ++i) {
      const std::string what = "$PhysicalNames entry " + std::to_string(i + 1);
      const auto dim = textNumber<std::int64_t>(what + ": dimension");
      if (dim < 0 || dim > 3) failHere(what + ": dimension " + std::to_string(dim) + " is not 0 to 3");
      const auto tag = textNumber<std::int64_t>(what + ": physical tag");
      if (tag == 0 || tag < -std::numeric_limits<std::int32_t>::max() || tag > std::numeric_limits<std::int32_t>::max())
        failHere(what + ": physical tag " + std::to_string(tag) + " is not a non-zero 32-bit number");
      while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\t')) ++pos_;
      if (pos_ == data_.size() || data_[pos_] != '"') failHere(what + ": expected a quoted name, got " + detail::quotedToken(peek()));
      const std::size_t close = data_.find_first_of("\"\n", pos_ + 1);
      if (close == std::string_view::npos || data_[close] != '"') failHere(what + ": unterminated name");
      std::string name(data_.substr(pos_ + 1, close - pos_ - 1));
      pos_ = close + 1;
      const PhysicalKey key{.dim = int(dim), .tag = std::int32_t(std::abs(tag))};
      for (const auto& p : named_)
        if (p.first == key) failHere(what + ": physical " + std::to_string(key.tag) + " of dimension " +
                                     std::to_string(dim) + " is named twice");
      named_.emplace_back(key, std::move(name));
    }
    expectEnd("$PhysicalNames");
  }

  // Physical tags of one entity, or of one 2.2 element: deduplicated sets, so elements
  // refer to them by index.
  std::uint32_t physicalSet(int dim, std::vector<std::int32_t> tags) {
    std::sort(tags.begin(), tags.end());
    tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
    std::vector<PhysicalKey> keys;
    for (std::int32_t t : tags) keys.push_back({.dim = dim, .tag = t});
    auto [it, fresh] = setIndex_.try_emplace(keys, std::uint32_t(physicalSets_.size()));
    if (fresh) physicalSets_.push_back(std::move(keys));
    return it->second;
  }

  void entities(std::size_t line, std::size_t at) {
    once(entitiesLine_, "$Entities", line, at);
    const BinaryPayload payload(*this);
    std::array<std::uint64_t, 4> n{};
    for (int d = 0; d < 4; ++d) {
      const std::size_t here = pos_;
      n[d] = count(std::string("$Entities: number of ") + dimensionWord(d) + "s",
                   size(std::string("$Entities: number of ") + dimensionWord(d) + "s"), d == 0 ? 36 : 68, 10, here,
                   line_);
    }
    for (int d = 0; d < 4; ++d)
      for (std::uint64_t i = 0; i < n[d]; ++i) {
        const std::string what = std::string("$Entities: ") + dimensionWord(d) + " " + std::to_string(i + 1);
        const std::size_t here = pos_;
        const std::size_t hereLine = line_;
        const std::int32_t tag = std::int32_t(integer(what + " tag"));
        for (int k = 0; k < (d == 0 ? 3 : 6); ++k) real(what + (d == 0 ? " coordinate" : " bounding box"));
        const std::uint64_t np = count(what + " physical tags", size(what + " physical tags"), 4, 2, pos_, line_);
        std::vector<std::int32_t> tags;
        for (std::uint64_t k = 0; k < np; ++k) {
          const std::int64_t t = integer(what + " physical tag");
          if (t == 0 || t == std::numeric_limits<std::int32_t>::min())
            failHere(what + ": physical tag " + std::to_string(t) + " is not a non-zero 32-bit number");
          tags.push_back(std::int32_t(std::abs(t)));
        }
        if (d > 0) {
          const std::uint64_t nb = count(what + " bounding entities", size(what + " bounding entities"), 4, 2, pos_, line_);
          for (std::uint64_t k = 0; k < nb; ++k) integer(what + " bounding entity");
        }
        const std::uint32_t set = physicalSet(d, std::move(tags));
        if (!entityPhysicals_.try_emplace({.dim = d, .tag = tag}, set).second)
          fail(hereLine, here, what + ": entity tag " + std::to_string(tag) + " appears twice");
      }
    binaryData_ = false;
    expectEnd("$Entities");
  }

  void nodes41(std::size_t line, std::size_t at) {
    once(nodesLine_, "$Nodes", line, at);
    const BinaryPayload payload(*this);
    const std::size_t here = pos_;
    const std::size_t hereLine = line_;
    const std::uint64_t blocks = count("$Nodes: number of blocks", size("$Nodes: number of blocks"), 20, 8, here, hereLine);
    const std::size_t totalAt = pos_;
    const std::size_t totalLine = line_;
    const std::uint64_t total = size("$Nodes: number of nodes");
    if (total > kMaxCount)
      fail(totalLine, totalAt, "$Nodes: " + std::to_string(total) + " nodes are more than Hexforge's 32-bit ids allow");
    count("$Nodes: number of nodes", total, 32, 8, totalAt, totalLine);
    size("$Nodes: smallest node tag");
    size("$Nodes: largest node tag");
    kernel::reserveHuge(points_, std::size_t(total));
    nodeTags_.reserve(std::size_t(total));
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::string what = "$Nodes block " + std::to_string(b + 1);
      const std::int64_t dim = integer(what + ": entity dimension");
      if (dim < 0 || dim > 3) failHere(what + ": entity dimension " + std::to_string(dim) + " is not 0 to 3");
      integer(what + ": entity tag");
      const std::int64_t parametric = integer(what + ": parametric flag");
      if (parametric != 0 && parametric != 1) failHere(what + ": parametric flag " + std::to_string(parametric) + " is not 0 or 1");
      const std::size_t nAt = pos_;
      const std::size_t nLine = line_;
      const std::uint64_t n = size(what + ": number of nodes");
      if (n > total - nodeTags_.size())
        fail(nLine, nAt, what + " holds " + std::to_string(n) + " nodes, more than the " + std::to_string(total) +
                             " the section declares");
      for (std::uint64_t i = 0; i < n; ++i) nodeTags_.push_back(nodeTag(Field("$Nodes block", b + 1, nullptr, 0, "node tag")));
      const int extra = parametric ? int(dim) : 0;  // u, v, w along the entity
      for (std::uint64_t i = 0; i < n; ++i) {
        const Field coordinate("$Nodes block", b + 1, "node", i + 1, "coordinate");
        const double x = real(coordinate), y = real(coordinate), z = real(coordinate);
        for (int k = 0; k < extra; ++k) real(coordinate.named("parametric coordinate"));
        points_.emplace_back(x, y, z);
      }
    }
    if (nodeTags_.size() != total)
      failHere("$Nodes declares " + std::to_string(total) + " nodes, its blocks hold " + std::to_string(nodeTags_.size()));
    binaryData_ = false;
    expectEnd("$Nodes");
    buildNodeIndex(line, at);
  }

  void nodes22(std::size_t line, std::size_t at) {
    once(nodesLine_, "$Nodes", line, at);
    // The count is text even in binary files; the records that follow are binary there.
    const std::size_t totalAt = pos_;
    const std::size_t totalLine = line_;
    const auto total = textNumber<std::uint64_t>("$Nodes: number of nodes");
    const BinaryPayload payload(*this);
    if (total > kMaxCount)
      fail(totalLine, totalAt, "$Nodes: " + std::to_string(total) + " nodes are more than Hexforge's 32-bit ids allow");
    if (binary_) endOfLine("the $Nodes count");
    count("$Nodes: number of nodes", total, 28, 8, totalAt, totalLine);
    kernel::reserveHuge(points_, std::size_t(total));
    nodeTags_.reserve(std::size_t(total));
    for (std::uint64_t i = 0; i < total; ++i) {
      const Field what("$Nodes record", i + 1, nullptr, 0, nullptr);
      std::uint64_t tag = 0;
      if (binary_) {
        const std::size_t tagAt = pos_;
        const std::int32_t t = raw<std::int32_t>(what.named("node tag"));
        if (t <= 0) fail(0, tagAt, what.str() + ": node tag " + std::to_string(t) + " is not positive");
        tag = std::uint64_t(t);
      } else {
        tag = nodeTag(what.named("node tag"));
      }
      nodeTags_.push_back(tag);
      const Field coordinate = what.named("coordinate");
      const double x = real(coordinate), y = real(coordinate), z = real(coordinate);
      points_.emplace_back(x, y, z);
    }
    binaryData_ = false;
    expectEnd("$Nodes");
    buildNodeIndex(line, at);
  }

  std::uint64_t nodeTag(const Field& what) {
    const std::size_t at = pos_;
    const std::size_t line = line_;
    const std::uint64_t t = size(what);
    if (t == 0) fail(line, at, what.str() + " 0 (tags start at 1)");
    return t;
  }

  // Node tags may be sparse and unordered: nodes are numbered in file order, and tags map
  // to those numbers through a dense table when the tags are dense enough, else a sorted one.
  void buildNodeIndex(std::size_t line, std::size_t at) {
    std::uint64_t largest = 0;
    for (std::uint64_t t : nodeTags_) largest = std::max(largest, t);
    const std::uint64_t n = nodeTags_.size();
    if (largest <= 4 * n + 1024) {
      dense_.assign(std::size_t(largest) + 1, kNoNode);
      for (std::uint32_t i = 0; i < n; ++i) {
        auto& slot = dense_[std::size_t(nodeTags_[i])];
        if (slot != kNoNode) fail(line, at, "$Nodes: node tag " + std::to_string(nodeTags_[i]) + " appears twice");
        slot = i;
      }
    } else {
      sparse_.reserve(std::size_t(n));
      for (std::uint32_t i = 0; i < n; ++i) sparse_.emplace_back(nodeTags_[i], i);
      std::sort(sparse_.begin(), sparse_.end());
      for (std::size_t i = 1; i < sparse_.size(); ++i)
        if (sparse_[i].first == sparse_[i - 1].first)
          fail(line, at, "$Nodes: node tag " + std::to_string(sparse_[i].first) + " appears twice");
    }
    nodeTags_ = {};
  }

  std::uint32_t nodeIndex(std::uint64_t tag) const {
    if (!dense_.empty() || sparse_.empty()) return tag < dense_.size() ? dense_[std::size_t(tag)] : kNoNode;
    const auto it = std::lower_bound(sparse_.begin(), sparse_.end(), std::make_pair(tag, std::uint32_t(0)));
    return it != sparse_.end() && it->first == tag ? it->second : kNoNode;
  }

  // One element's nodes, as indices; `count` of them.
  template <std::size_t N>
  void elementNodes(std::array<std::uint32_t, N>& out, int count, const Field& what, bool int32Tags) {
    for (int k = 0; k < count; ++k) {
      const std::size_t at = pos_;
      const std::size_t line = line_;
      std::uint64_t tag = 0;
      if (int32Tags) {
        const std::int64_t t = integer(what.named("node tag"));
        tag = t < 0 ? 0 : std::uint64_t(t);
      } else {
        tag = size(what.named("node tag"));
      }
      const std::uint32_t index = nodeIndex(tag);
      if (index == kNoNode) fail(line, at, what.str() + ": node tag " + std::to_string(tag) + " is not in $Nodes");
      if (std::size_t(k) < N) {
        out[std::size_t(k)] = index;
        for (int j = 0; j < k; ++j)
          if (out[std::size_t(j)] == index)
            fail(line, at, what.str() + ": node tag " + std::to_string(tag) + " appears twice");
      }
    }
  }

  // Where an element of some type goes: kept (hex, quad, point), ignored with a note, or
  // counted for the refusal.
  void element(const ElementType& type, std::uint64_t tag, std::uint32_t physicals, const Field& what,
               bool int32Tags, std::size_t line, std::size_t at) {
    if (type.type == kHex) {
      RawHex h{.tag = tag, .physicals = physicals, .nodes = {}};
      elementNodes(h.nodes, 8, what, int32Tags);
      if (hexes_.size() == kMaxCount) failHere("more hexahedra than Hexforge's 32-bit ids allow");
      hexes_.push_back(h);
      return;
    }
    if (type.type == kQuad) {
      RawQuad q{.physicals = physicals, .nodes = {}};
      elementNodes(q.nodes, 4, what, int32Tags);
      quads_.push_back(q);
      return;
    }
    if (type.type == kPoint) {
      std::array<std::uint32_t, 1> node{};
      elementNodes(node, 1, what, int32Tags);
      pointElements_.push_back({.physicals = physicals, .node = node[0]});
      return;
    }
    std::array<std::uint32_t, 0> none{};
    elementNodes(none, type.nodes, what, int32Tags);
    ++otherCounts_[type.type];
    if (type.type != kLine && type.type != kTriangle && !firstRefused_) firstRefused_ = {line, at};
  }

  void elements41(std::size_t line, std::size_t at) {
    once(elementsLine_, "$Elements", line, at);
    if (nodesLine_ == 0) fail(line, at, "$Elements before $Nodes");
    const BinaryPayload payload(*this);
    const std::size_t here = pos_;
    const std::uint64_t blocks =
        count("$Elements: number of blocks", size("$Elements: number of blocks"), 20, 8, here, line_);
    const std::size_t totalAt = pos_;
    const std::size_t totalLine = line_;
    const std::uint64_t total = count("$Elements: number of elements", size("$Elements: number of elements"), 16, 4,
                                      totalAt, totalLine);
    size("$Elements: smallest element tag");
    size("$Elements: largest element tag");
    std::uint64_t seen = 0;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::string what = "$Elements block " + std::to_string(b + 1);
      const std::size_t blockAt = pos_;
      const std::size_t blockLine = line_;
      const std::int64_t dim = integer(what + ": entity dimension");
      if (dim < 0 || dim > 3) failHere(what + ": entity dimension " + std::to_string(dim) + " is not 0 to 3");
      const std::int64_t entity = integer(what + ": entity tag");
      const std::int64_t typeNumber = integer(what + ": element type");
      const ElementType* type = elementType(typeNumber);
      if (!type) failHere(what + ": unknown element type " + std::to_string(typeNumber));
      if (type->dim != dim)
        fail(blockLine, blockAt, what + ": " + type->name + " in an entity of dimension " + std::to_string(dim));
      const std::size_t nAt = pos_;
      const std::size_t nLine = line_;
      const std::uint64_t n = size(what + ": number of elements");
      if (n > total - seen)
        fail(nLine, nAt, what + " holds " + std::to_string(n) + " elements, more than the " + std::to_string(total) +
                             " the section declares");
      count(what + ": number of elements", n, 8 * (1 + std::size_t(type->nodes)), 2 * (1 + std::size_t(type->nodes)),
            nAt, nLine);
      seen += n;
      std::uint32_t physicals = physicalSet(int(dim), {});
      if (entitiesLine_ != 0) {
        const auto it = entityPhysicals_.find({.dim = int(dim), .tag = std::int32_t(entity)});
        if (it == entityPhysicals_.end())
          fail(blockLine, blockAt, what + ": " + dimensionWord(int(dim)) + " entity " + std::to_string(entity) +
                                       " is not in $Entities");
        physicals = it->second;
      }
      if (type->type == kHex && hexes_.empty()) kernel::reserveHuge(hexes_, std::size_t(n));
      for (std::uint64_t i = 0; i < n; ++i) {
        const std::size_t elementAt = pos_;
        const std::size_t elementLine = line_;
        const Field element_("$Elements block", b + 1, "element", i + 1, nullptr);
        const std::uint64_t tag = size(element_.named("tag"));
        element(*type, tag, physicals, element_, false, elementLine, elementAt);
      }
    }
    if (seen != total)
      failHere("$Elements declares " + std::to_string(total) + " elements, its blocks hold " + std::to_string(seen));
    binaryData_ = false;
    expectEnd("$Elements");
  }

  void elements22(std::size_t line, std::size_t at) {
    once(elementsLine_, "$Elements", line, at);
    if (nodesLine_ == 0) fail(line, at, "$Elements before $Nodes");
    const std::size_t totalAt = pos_;
    const std::size_t totalLine = line_;
    const auto total = textNumber<std::uint64_t>("$Elements: number of elements");
    const BinaryPayload payload(*this);
    if (binary_) endOfLine("the $Elements count");
    count("$Elements: number of elements", total, 8, 8, totalAt, totalLine);
    std::uint64_t seen = 0;
    while (seen < total) {
      // Binary 2.2 groups elements under headers (type, count, tags per element); text
      // gives each element its own type and tag count.
      std::int64_t typeNumber = 0, n = 1, numTags = 0;
      const std::size_t headAt = pos_;
      const std::size_t headLine = line_;
      std::uint64_t textTag = 0;
      if (binary_) {
        typeNumber = integer("$Elements header: element type");
        n = integer("$Elements header: number of elements");
        numTags = integer("$Elements header: number of tags");
        if (n <= 0 || std::uint64_t(n) > total - seen)
          fail(0, headAt, "$Elements header: " + std::to_string(n) + " elements, but " + std::to_string(total - seen) +
                              " remain of the " + std::to_string(total) + " declared");
      } else {
        textTag = nodeTag("$Elements record " + std::to_string(seen + 1) + ": element tag");
        typeNumber = integer("$Elements record " + std::to_string(seen + 1) + ": element type");
        numTags = integer("$Elements record " + std::to_string(seen + 1) + ": number of tags");
      }
      const ElementType* type = elementType(typeNumber);
      if (!type) fail(headLine, headAt, "$Elements record " + std::to_string(seen + 1) + ": unknown element type " +
                                            std::to_string(typeNumber));
      if (numTags < 0 || numTags > 64)
        fail(headLine, headAt, "$Elements record " + std::to_string(seen + 1) + ": " + std::to_string(numTags) +
                                   " tags (at most 64 are read)");
      if (binary_)
        count("$Elements header: number of elements", std::uint64_t(n), 4 * std::size_t(1 + numTags + type->nodes), 0,
              headAt, headLine);
      for (std::int64_t i = 0; i < n; ++i, ++seen) {
        const Field what("$Elements record", seen + 1, nullptr, 0, nullptr);
        const std::size_t elementAt = binary_ ? pos_ : headAt;
        std::uint64_t tag = textTag;
        if (binary_) {
          const std::int64_t t = integer(what.named("element tag"));
          if (t <= 0) fail(0, elementAt, what.str() + ": element tag " + std::to_string(t) + " is not positive");
          tag = std::uint64_t(t);
        }
        std::int64_t physical = 0;
        for (std::int64_t k = 0; k < numTags; ++k) {
          const std::int64_t t = integer(what.named("tag"));
          if (k == 0) physical = t;
        }
        if (physical < 0) failHere(what.str() + ": physical tag " + std::to_string(physical) + " is negative");
        std::vector<std::int32_t> physicalTags;
        if (physical > 0) physicalTags.push_back(std::int32_t(physical));
        const std::uint32_t set = physicalSet(type->dim, std::move(physicalTags));
        element(*type, tag, set, what, true, headLine, elementAt);
      }
    }
    binaryData_ = false;
    expectEnd("$Elements");
  }

  // ---- the result -------------------------------------------------------------------------

  std::string refusal() const {
    std::string list;
    for (const auto& [typeNumber, c] : otherCounts_) {
      const ElementType* type = elementType(typeNumber);
      if (typeNumber == kLine || typeNumber == kTriangle) continue;
      if (!list.empty()) list += ", ";
      list += std::to_string(c) + " " + type->name + " (type " + std::to_string(typeNumber) + ")";
    }
    return list;
  }

  // MSH 2 has one physical tag per element, so Gmsh writes an element of several physical
  // groups once per group, each copy with its own tag: the same nodes in the same order
  // are one hex of all those groups. The copies after the first are dropped from `order`.
  void mergeRepeatedHexes(std::vector<std::uint32_t>& order) {
    std::map<kernel::HexVertices, std::uint32_t> first;
    std::vector<std::uint32_t> kept;
    for (std::uint32_t i : order) {
      const auto [it, fresh] = first.try_emplace(hexes_[i].nodes, i);
      if (fresh) {
        kept.push_back(i);
        continue;
      }
      std::vector<std::int32_t> tags;
      for (const auto* set : {&physicalSets_[hexes_[it->second].physicals], &physicalSets_[hexes_[i].physicals]})
        for (const PhysicalKey& k : *set) tags.push_back(k.tag);
      hexes_[it->second].physicals = physicalSet(3, std::move(tags));
    }
    if (kept.size() != order.size())
      notes_.push_back("merged " + std::to_string(order.size() - kept.size()) +
                       " repeated hexahedra (MSH 2 repeats an element for each physical group it is in)");
    order = std::move(kept);
  }

  GroupedSoup assemble() {
    if (const std::string refused = refusal(); !refused.empty())
      fail(firstRefused_->first, firstRefused_->second, refused + ": Hexforge imports hexahedral meshes only");

    GroupedSoup out;
    // Hexes in element-tag order: a file written by Hexforge reads back in its hex order
    // whichever entities the hexes were split into.
    std::vector<std::uint32_t> order(hexes_.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return hexes_[a].tag < hexes_[b].tag; });
    for (std::size_t i = 1; i < order.size(); ++i)
      if (hexes_[order[i]].tag == hexes_[order[i - 1]].tag)
        fail(elementsLine_, 0, "$Elements: element tag " + std::to_string(hexes_[order[i]].tag) + " appears twice");
    if (!v41_) mergeRepeatedHexes(order);
    kernel::reserveHuge(out.soup.hexes, hexes_.size());
    for (std::uint32_t i : order) out.soup.hexes.push_back(hexes_[i].nodes);
    out.soup.points = std::move(points_);

    // Groups: named physicals in file order, then the unnamed ones any entity or element
    // carries, volumes first.
    std::vector<PhysicalKey> keys;
    std::vector<std::string> names;
    std::optional<PhysicalKey> ungrouped;
    for (const auto& [key, name] : named_) {
      if (key.dim == 3 && name == kGmshUngroupedName) {
        ungrouped = key;
        continue;
      }
      keys.push_back(key);
      names.push_back(name);
    }
    std::vector<PhysicalKey> unnamed;
    for (const auto& set : physicalSets_)
      for (const PhysicalKey& k : set)
        if (k != ungrouped && std::find(keys.begin(), keys.end(), k) == keys.end() &&
            std::find(unnamed.begin(), unnamed.end(), k) == unnamed.end())
          unnamed.push_back(k);
    std::sort(unnamed.begin(), unnamed.end(),
              [](const PhysicalKey& a, const PhysicalKey& b) { return a.dim != b.dim ? a.dim > b.dim : a.tag < b.tag; });
    for (const PhysicalKey& k : unnamed) {
      bool ambiguous = false;
      for (const PhysicalKey& other : keys) ambiguous |= other.tag == k.tag && other.dim != k.dim;
      for (const PhysicalKey& other : unnamed) ambiguous |= other.tag == k.tag && other.dim != k.dim;
      keys.push_back(k);
      names.push_back(ambiguous ? std::string("physical ") + dimensionWord(k.dim) + " " + std::to_string(k.tag)
                                : "physical " + std::to_string(k.tag));
    }
    std::map<PhysicalKey, std::size_t> groupOf;
    std::size_t curves = 0;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (keys[i].dim == 1) {
        ++curves;
        continue;
      }
      const FileGroupKind kind = keys[i].dim == 3   ? FileGroupKind::Hexes
                                 : keys[i].dim == 2 ? FileGroupKind::Faces
                                                    : FileGroupKind::Vertices;
      groupOf[keys[i]] = out.groups.size();
      out.groups.push_back({.name = names[i], .kind = kind, .members = {}, .fileId = keys[i].tag});
    }
    if (curves) notes_.push_back(std::to_string(curves) + " physical curve(s) ignored: Hexforge has no edge groups");

    for (std::uint32_t h = 0; h < order.size(); ++h)
      for (const PhysicalKey& k : physicalSets_[hexes_[order[h]].physicals])
        if (k != ungrouped) out.groups[groupOf.at(k)].members.push_back(h);

    std::uint64_t looseQuads = 0, unmatchedQuads = 0;
    if (!quads_.empty()) {
      const detail::HexFaceLookup lookup(out.soup);
      for (const RawQuad& q : quads_) {
        const auto& set = physicalSets_[q.physicals];
        if (set.empty()) {
          ++looseQuads;
          continue;
        }
        const auto face = lookup.find(q.nodes);
        if (!face) {
          ++unmatchedQuads;
          continue;
        }
        for (const PhysicalKey& k : set) out.groups[groupOf.at(k)].members.push_back(*face);
      }
    }
    std::uint64_t loosePoints = 0;
    for (const RawPoint& p : pointElements_) {
      const auto& set = physicalSets_[p.physicals];
      if (set.empty()) ++loosePoints;
      for (const PhysicalKey& k : set) out.groups[groupOf.at(k)].members.push_back(p.node);
    }
    for (auto& g : out.groups) detail::normalizeMembers(g.members);

    if (looseQuads) notes_.push_back("ignored " + std::to_string(looseQuads) + " quadrangles in no physical group: Hexforge recomputes the boundary");
    if (unmatchedQuads)
      notes_.push_back("ignored " + std::to_string(unmatchedQuads) + " quadrangles of physical groups that are no hexahedron's face");
    if (loosePoints) notes_.push_back("ignored " + std::to_string(loosePoints) + " points in no physical group");
    for (const auto& [typeNumber, c] : otherCounts_)
      notes_.push_back("ignored " + std::to_string(c) + " " + elementType(typeNumber)->name + " (type " +
                       std::to_string(typeNumber) + "): Hexforge recomputes the boundary");
    out.notes = std::move(notes_);
    return out;
  }

  std::string_view data_;
  const std::string& source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  bool binary_ = false;      // the file is binary: errors give byte offsets
  bool binaryData_ = false;  // the numbers being read are raw bytes
  bool v41_ = true;
  std::size_t physicalNamesLine_ = 0, entitiesLine_ = 0, nodesLine_ = 0, elementsLine_ = 0;

  std::vector<std::pair<PhysicalKey, std::string>> named_;
  std::vector<std::vector<PhysicalKey>> physicalSets_;
  std::map<std::vector<PhysicalKey>, std::uint32_t> setIndex_;
  std::map<PhysicalKey, std::uint32_t> entityPhysicals_;

  std::vector<kernel::Vec3> points_;
  std::vector<std::uint64_t> nodeTags_;
  std::vector<std::uint32_t> dense_;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sparse_;

  std::vector<RawHex> hexes_;
  std::vector<RawQuad> quads_;
  std::vector<RawPoint> pointElements_;
  std::map<int, std::uint64_t> otherCounts_;                        // type -> elements
  std::optional<std::pair<std::size_t, std::size_t>> firstRefused_;  // line, byte
  std::vector<std::string> notes_;
};

}  // namespace

GroupedSoup parseGmsh(std::string_view bytes, const std::string& sourceName) { return Parser(bytes, sourceName).run(); }

GroupedSoup readGmsh(const std::filesystem::path& path) {
  return parseGmsh(detail::readWholeFile(path, ".msh"), path.string());
}

}  // namespace hexforge::storage
