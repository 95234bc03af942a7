// VTU (VTK XML UnstructuredGrid) reader: just enough XML for VTK's own files (elements,
// attributes, comments, processing instructions; no DTDs or CDATA), arrays in ascii or
// inline binary — base64, optionally zlib-compressed in VTK's block layout, which is what
// meshio writes by default. Appended data is refused with a clear message.

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hexforge/kernel/huge_pages.hpp"
#include "hexforge/storage/vtk.hpp"
#include "text_cursor.hpp"
#include "whole_file.hpp"
#include "vtk_groups.hpp"

namespace hexforge::storage {

namespace {

using detail::quotedToken;
using detail::VtkArray;

struct Tag {
  std::string_view name;
  std::map<std::string, std::string, std::less<>> attributes;
  bool closing = false;      // </name>
  bool selfClosing = false;  // <name/>
  std::size_t offset = 0;    // of '<'
};

// Bytes per value of a VTU type; 0 for an unknown one.
std::size_t typeSize(std::string_view type) {
  if (type == "Int8" || type == "UInt8") return 1;
  if (type == "Int16" || type == "UInt16") return 2;
  if (type == "Int32" || type == "UInt32" || type == "Float32") return 4;
  if (type == "Int64" || type == "UInt64" || type == "Float64") return 8;
  return 0;
}

class VtuParser {
 public:
  VtuParser(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  GroupedSoup run() {
    std::optional<Tag> root;
    while (auto tag = nextTag()) {
      if (tag->name == "VTKFile") {
        root = std::move(tag);
        break;
      }
      fail(tag->offset, "expected <VTKFile>, got <" + std::string(tag->name) + ">");
    }
    if (!root) fail(0, "not a VTK XML file (no <VTKFile> element)");
    fileAttributes(*root);
    if (root->selfClosing) fail(root->offset, "<VTKFile> is empty");
    body();
    if (!sawPiece_) fail(0, "no <Piece> in the <UnstructuredGrid>");
    if (!points_) fail(pieceOffset_, "the <Piece> has no <Points>");
    if (!connectivity_ || !offsets_ || !types_)
      fail(pieceOffset_, "the <Cells> need the arrays connectivity, offsets and types");
    if (points_->components != 3) fail(pieceOffset_, "<Points> must have 3 components");
    if (points_->values.size() != 3 * numberOfPoints_)
      fail(pieceOffset_, "<Points> has " + std::to_string(points_->values.size() / 3) + " points, NumberOfPoints says " +
                             std::to_string(numberOfPoints_));
    if (offsets_->values.size() != numberOfCells_)
      fail(pieceOffset_, "offsets has " + std::to_string(offsets_->values.size()) + " entries, NumberOfCells says " +
                             std::to_string(numberOfCells_));
    kernel::reserveHuge(read_.points, points_->values.size() / 3);
    for (std::size_t i = 0; i < points_->values.size(); i += 3) {
      const auto& v = points_->values;
      if (!std::isfinite(v[i]) || !std::isfinite(v[i + 1]) || !std::isfinite(v[i + 2]))
        fail(pointsOffset_, "point " + std::to_string(i / 3) + " has a coordinate that is not finite");
      read_.points.push_back({v[i], v[i + 1], v[i + 2]});
    }
    read_.hexes = detail::vtkHexCells(offsets_->values, connectivity_->values, types_->values, read_.points.size(),
                                      [this](const std::string& p) { fail(cellsOffset_, "<Cells>: " + p); });
    for (auto* arrays : {&read_.cellArrays, &read_.pointArrays})
      for (const auto& a : *arrays) {
        const std::size_t tuples = arrays == &read_.cellArrays ? numberOfCells_ : numberOfPoints_;
        if (a.values.size() != tuples * a.components)
          fail(pieceOffset_, "data array '" + a.name + "' has " + std::to_string(a.values.size()) + " values for " +
                                 std::to_string(tuples) + " tuples of " + std::to_string(a.components));
      }
    return detail::groupedFromVtk(std::move(read_));
  }

 private:
  [[noreturn]] void fail(std::size_t offset, const std::string& problem) const {
    // Lines are counted only for the message.
    const std::size_t line = offset == 0 ? 0 : 1 + static_cast<std::size_t>(std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(std::min(offset, text_.size())), '\n'));
    throw FileError(source_, line, problem);
  }

  // --- XML ---

  static bool isNameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-' || c == '.';
  }

  // The next tag from pos_, skipping text, comments and processing instructions; nothing at
  // the end. Text between tags is left for arrayText().
  std::optional<Tag> nextTag() {
    for (;;) {
      const std::size_t lt = text_.find('<', pos_);
      if (lt == std::string_view::npos) {
        pos_ = text_.size();
        return std::nullopt;
      }
      if (text_.compare(lt, 4, "<!--") == 0) {
        pos_ = skipPast(lt, "-->", "an unterminated comment");
        continue;
      }
      if (text_.compare(lt, 2, "<?") == 0) {
        pos_ = skipPast(lt, "?>", "an unterminated <?…?>");
        continue;
      }
      if (text_.compare(lt, 2, "<!") == 0) fail(lt, "DTDs and CDATA sections are not supported in .vtu files");
      return parseTag(lt);
    }
  }

  std::size_t skipPast(std::size_t from, std::string_view end, const char* what) const {
    const std::size_t at = text_.find(end, from);
    if (at == std::string_view::npos) fail(from, std::string("file ends in ") + what);
    return at + end.size();
  }

  Tag parseTag(std::size_t lt) {
    Tag tag{.name = {}, .attributes = {}, .closing = false, .selfClosing = false, .offset = lt};
    std::size_t p = lt + 1;
    if (p < text_.size() && text_[p] == '/') {
      tag.closing = true;
      ++p;
    }
    const std::size_t nameStart = p;
    while (p < text_.size() && isNameChar(text_[p])) ++p;
    tag.name = text_.substr(nameStart, p - nameStart);
    if (tag.name.empty()) fail(lt, "a '<' that does not start a tag");
    for (;;) {
      while (p < text_.size() && std::isspace(static_cast<unsigned char>(text_[p]))) ++p;
      if (p >= text_.size()) fail(lt, "file ends inside <" + std::string(tag.name) + ">");
      if (text_[p] == '>') {
        pos_ = p + 1;
        return tag;
      }
      if (text_[p] == '/' && p + 1 < text_.size() && text_[p + 1] == '>') {
        tag.selfClosing = true;
        pos_ = p + 2;
        return tag;
      }
      const std::size_t attrStart = p;
      while (p < text_.size() && isNameChar(text_[p])) ++p;
      const std::string_view attr = text_.substr(attrStart, p - attrStart);
      while (p < text_.size() && std::isspace(static_cast<unsigned char>(text_[p]))) ++p;
      if (attr.empty() || p >= text_.size() || text_[p] != '=')
        fail(p, "malformed attribute in <" + std::string(tag.name) + ">");
      ++p;
      while (p < text_.size() && std::isspace(static_cast<unsigned char>(text_[p]))) ++p;
      if (p >= text_.size() || (text_[p] != '"' && text_[p] != '\''))
        fail(p, "attribute " + std::string(attr) + " of <" + std::string(tag.name) + "> is not quoted");
      const char quote = text_[p];
      const std::size_t close = text_.find(quote, p + 1);
      if (close == std::string_view::npos) fail(p, "file ends in an attribute value");
      tag.attributes[std::string(attr)] = unescaped(text_.substr(p + 1, close - p - 1), p);
      p = close + 1;
    }
  }

  std::string unescaped(std::string_view s, std::size_t offset) const {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i] != '&') {
        out += s[i];
        continue;
      }
      const std::size_t semi = s.find(';', i);
      if (semi == std::string_view::npos) fail(offset, "an unterminated '&' entity");
      const std::string_view e = s.substr(i + 1, semi - i - 1);
      if (e == "amp") out += '&';
      else if (e == "lt") out += '<';
      else if (e == "gt") out += '>';
      else if (e == "quot") out += '"';
      else if (e == "apos") out += '\'';
      else if (e.size() > 1 && e[0] == '#') {
        unsigned long code = 0;
        const bool hex = e[1] == 'x';
        const auto [q, ec] = std::from_chars(e.data() + 1 + hex, e.data() + e.size(), code, hex ? 16 : 10);
        if (ec != std::errc() || q != e.data() + e.size() || code == 0 || code > 0x7f)
          fail(offset, "unsupported character reference &" + std::string(e) + ";");
        out += static_cast<char>(code);
      } else {
        fail(offset, "unknown entity &" + std::string(e) + ";");
      }
      i = semi;
    }
    return out;
  }

  // --- VTKFile structure ---

  void fileAttributes(const Tag& root) {
    const auto type = attribute(root, "type");
    if (type != "UnstructuredGrid")
      fail(root.offset, "VTKFile type '" + type + "' is not supported: Hexforge reads UnstructuredGrid (.vtu) files");
    const auto order = root.attributes.find("byte_order");
    if (order != root.attributes.end()) {
      if (order->second != "LittleEndian" && order->second != "BigEndian")
        fail(root.offset, "unknown byte_order '" + order->second + "'");
      bigEndian_ = order->second == "BigEndian";
    }
    const auto header = root.attributes.find("header_type");
    if (header != root.attributes.end()) {
      if (header->second != "UInt32" && header->second != "UInt64")
        fail(root.offset, "unsupported header_type '" + header->second + "' (UInt32 or UInt64)");
      headerSize_ = header->second == "UInt64" ? 8 : 4;
    }
    const auto compressor = root.attributes.find("compressor");
    if (compressor != root.attributes.end()) {
      if (compressor->second != "vtkZLibDataCompressor")
        fail(root.offset, "compressor '" + compressor->second +
                              "' is not supported (only vtkZLibDataCompressor; write uncompressed or zlib)");
      zlib_ = true;
    }
  }

  std::string attribute(const Tag& tag, const char* name) const {
    const auto it = tag.attributes.find(name);
    if (it == tag.attributes.end()) fail(tag.offset, "<" + std::string(tag.name) + "> has no " + name + " attribute");
    return it->second;
  }

  std::size_t countAttribute(const Tag& tag, const char* name) const {
    const std::string s = attribute(tag, name);
    std::uint64_t n = 0;
    const auto [q, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
    if (ec != std::errc() || q != s.data() + s.size() || n > UINT32_MAX)
      fail(tag.offset, std::string(name) + " '" + s + "' is not a count (0 to 2^32-1)");
    return static_cast<std::size_t>(n);
  }

  // Elements below <VTKFile>: where a DataArray belongs is the innermost open element.
  void body() {
    std::vector<std::string> open = {"VTKFile"};
    while (auto tag = nextTag()) {
      if (tag->closing) {
        if (open.empty() || open.back() != tag->name)
          fail(tag->offset, "</" + std::string(tag->name) + "> does not close <" + (open.empty() ? "" : open.back()) + ">");
        open.pop_back();
        if (open.empty()) return;
        continue;
      }
      const std::string parent = open.back();
      if (tag->name == "Piece") {
        if (parent != "UnstructuredGrid") fail(tag->offset, "<Piece> outside <UnstructuredGrid>");
        if (sawPiece_) fail(tag->offset, "more than one <Piece>: Hexforge reads single-piece .vtu files");
        sawPiece_ = true;
        pieceOffset_ = tag->offset;
        numberOfPoints_ = countAttribute(*tag, "NumberOfPoints");
        numberOfCells_ = countAttribute(*tag, "NumberOfCells");
      } else if (tag->name == "DataArray") {
        dataArray(*tag, parent);
        continue;  // dataArray consumed its content and closing tag
      } else if (tag->name == "AppendedData") {
        fail(tag->offset, "appended data (<AppendedData>) is not supported: write the .vtu with ascii or inline binary arrays");
      } else if (tag->name == "Points") {
        pointsOffset_ = tag->offset;
      } else if (tag->name == "Cells") {
        cellsOffset_ = tag->offset;
      }
      if (!tag->selfClosing) open.push_back(std::string(tag->name));
    }
    fail(0, "file ends before </" + open.back() + ">");
  }

  void dataArray(const Tag& tag, const std::string& parent) {
    VtkArray a{.name = {}, .type = attribute(tag, "type"), .components = 1, .values = {}};
    if (const auto it = tag.attributes.find("Name"); it != tag.attributes.end()) a.name = it->second;
    if (tag.attributes.count("NumberOfComponents")) a.components = countAttribute(tag, "NumberOfComponents");
    if (a.components == 0 || a.components > 65536) fail(tag.offset, "DataArray '" + a.name + "': bad NumberOfComponents");
    if (typeSize(a.type) == 0) fail(tag.offset, "DataArray '" + a.name + "': unsupported type '" + a.type + "'");
    const std::string format = tag.attributes.count("format") ? tag.attributes.at("format") : "ascii";
    if (format == "appended")
      fail(tag.offset, "DataArray '" + a.name +
                           "' uses appended data, which Hexforge does not read: write the .vtu with ascii or inline "
                           "binary (base64) arrays");
    std::string_view content;
    if (!tag.selfClosing) {
      const std::size_t end = text_.find("</DataArray", pos_);
      if (end == std::string_view::npos) fail(tag.offset, "DataArray '" + a.name + "' is not closed");
      content = text_.substr(pos_, end - pos_);
      const std::size_t contentOffset = pos_;
      pos_ = skipPast(end, ">", "</DataArray");
      if (format == "ascii")
        a.values = asciiValues(content, contentOffset, a);
      else if (format == "binary")
        a.values = binaryValues(content, contentOffset, a);
      else
        fail(tag.offset, "DataArray '" + a.name + "': unknown format '" + format + "'");
    }
    if (parent == "Points") {
      points_ = std::move(a);
    } else if (parent == "Cells") {
      if (a.name == "connectivity") connectivity_ = std::move(a);
      else if (a.name == "offsets") offsets_ = std::move(a);
      else if (a.name == "types") types_ = std::move(a);
      else if (a.name == "faces" || a.name == "faceoffsets")
        fail(tag.offset, "polyhedron cells (faces/faceoffsets) are not supported: Hexforge reads hexahedra (type 12) only");
    } else if (parent == "CellData") {
      read_.cellArrays.push_back(std::move(a));
    } else if (parent == "PointData") {
      read_.pointArrays.push_back(std::move(a));
    } else {
      read_.notes.push_back("ignored DataArray '" + a.name + "' in <" + parent + ">");
    }
  }

  std::vector<double> asciiValues(std::string_view content, std::size_t offset, const VtkArray& a) {
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
    detail::TextCursor c(content, source_, line);
    std::vector<double> values;
    // At most one number per two characters; huge pages spare most of the first-touch cost.
    kernel::reserveHuge(values, content.size() / 2 + 1);
    const std::string what = "a value of DataArray '" + a.name + "'";
    while (!c.atEnd()) values.push_back(c.real(what, false));
    return values;
  }

  // Base64 as VTK writes it: the header and the data may be encoded separately, so '='
  // padding ends a chunk and decoding goes on after it.
  std::string base64(std::string_view s, std::size_t offset) const {
    static const auto table = [] {
      std::array<int, 256> t{};
      t.fill(-1);
      const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
      for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(alphabet[i])] = i;
      return t;
    }();
    std::string out;
    out.reserve(s.size() / 4 * 3 + 3);
    std::uint32_t bits = 0;
    int have = 0;
    for (char ch : s) {
      const auto u = static_cast<unsigned char>(ch);
      if (std::isspace(u)) continue;
      if (ch == '=') {
        bits = 0;
        have = 0;
        continue;
      }
      const int v = table[u];
      if (v < 0) fail(offset, "binary DataArray: " + quotedToken(std::string_view(&ch, 1)) + " is not base64");
      bits = (bits << 6) | static_cast<std::uint32_t>(v);
      have += 6;
      if (have >= 8) {
        have -= 8;
        out += static_cast<char>((bits >> have) & 0xff);
      }
    }
    return out;
  }

  std::uint64_t headerValue(const std::string& bytes, std::size_t index, std::size_t offset) const {
    if ((index + 1) * headerSize_ > bytes.size()) fail(offset, "binary DataArray: truncated header");
    std::uint64_t v = 0;
    for (std::size_t k = 0; k < headerSize_; ++k) {
      const auto byte = static_cast<std::uint8_t>(bytes[index * headerSize_ + k]);
      v |= std::uint64_t{byte} << (8 * (bigEndian_ ? headerSize_ - 1 - k : k));
    }
    return v;
  }

  std::vector<double> binaryValues(std::string_view content, std::size_t offset, const VtkArray& a) {
    const std::string bytes = base64(content, offset);
    std::string data;
    if (!zlib_) {
      const std::uint64_t size = headerValue(bytes, 0, offset);
      if (size > bytes.size() - headerSize_)
        fail(offset, "binary DataArray '" + a.name + "' declares " + std::to_string(size) + " bytes but holds " +
                         std::to_string(bytes.size() - headerSize_));
      data = bytes.substr(headerSize_, static_cast<std::size_t>(size));
    } else {
      // [blocks, block size, last block size, compressed size of each block], then the blocks.
      const std::uint64_t blocks = headerValue(bytes, 0, offset);
      const std::uint64_t blockSize = headerValue(bytes, 1, offset);
      const std::uint64_t lastSize = headerValue(bytes, 2, offset);
      if (blocks > bytes.size() / headerSize_) fail(offset, "binary DataArray '" + a.name + "': bad block count");
      std::uint64_t at = (3 + blocks) * headerSize_;
      if (at > bytes.size()) fail(offset, "binary DataArray '" + a.name + "': truncated header");
      // zlib packs at most ~1032:1: a bound on what honest blocks can expand to.
      const std::uint64_t total = blocks == 0 ? 0 : (blocks - 1) * blockSize + (lastSize ? lastSize : blockSize);
      if (blockSize > (1u << 30) || lastSize > blockSize || total > 1032 * bytes.size() + 1024)
        fail(offset, "binary DataArray '" + a.name + "': implausible compressed sizes");
      data.reserve(static_cast<std::size_t>(total));
      for (std::uint64_t b = 0; b < blocks; ++b) {
        const std::uint64_t packed = headerValue(bytes, 3 + b, offset);
        if (packed > bytes.size() - at) fail(offset, "binary DataArray '" + a.name + "': truncated compressed data");
        const std::uint64_t want = b + 1 == blocks && lastSize ? lastSize : blockSize;
        std::string block(static_cast<std::size_t>(want), '\0');
        uLongf got = static_cast<uLongf>(want);
        if (::uncompress(reinterpret_cast<Bytef*>(block.data()), &got, reinterpret_cast<const Bytef*>(bytes.data() + at),
                         static_cast<uLong>(packed)) != Z_OK ||
            got != want)
          fail(offset, "binary DataArray '" + a.name + "': block " + std::to_string(b) + " does not decompress (zlib)");
        data += block;
        at += packed;
      }
    }
    const std::size_t size = typeSize(a.type);
    if (data.size() % size) fail(offset, "binary DataArray '" + a.name + "': byte count is not a multiple of its type size");
    std::vector<double> values(data.size() / size);
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = decode(data.data() + i * size, a.type, size);
    return values;
  }

  double decode(const char* p, const std::string& type, std::size_t size) const {
    std::uint64_t raw = 0;
    for (std::size_t k = 0; k < size; ++k)
      raw |= std::uint64_t{static_cast<std::uint8_t>(p[k])} << (8 * (bigEndian_ ? size - 1 - k : k));
    if (type == "Float64") return std::bit_cast<double>(raw);
    if (type == "Float32") return std::bit_cast<float>(static_cast<std::uint32_t>(raw));
    if (type[0] == 'U') return static_cast<double>(raw);
    // Signed: sign-extend from `size` bytes.
    const unsigned shift = static_cast<unsigned>(64 - 8 * size);
    return static_cast<double>(static_cast<std::int64_t>(raw << shift) >> shift);
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  bool bigEndian_ = false, zlib_ = false, sawPiece_ = false;
  std::size_t headerSize_ = 4;
  std::size_t numberOfPoints_ = 0, numberOfCells_ = 0;
  std::size_t pieceOffset_ = 0, pointsOffset_ = 0, cellsOffset_ = 0;
  std::optional<VtkArray> points_, connectivity_, offsets_, types_;
  detail::VtkRead read_;
};

}  // namespace

GroupedSoup parseVtu(std::string_view text, const std::string& sourceName) { return VtuParser(text, sourceName).run(); }

GroupedSoup readVtu(const std::filesystem::path& path) {
  return parseVtu(detail::readWholeFile(path, ".vtu"), path.string());
}

}  // namespace hexforge::storage
