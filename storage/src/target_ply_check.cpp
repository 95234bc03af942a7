// The strict check of PLY target files (ASCII and binary little-endian); see
// target_checks.hpp. Only the two elements a surface needs are accepted: "vertex" with
// scalar properties including x, y, z, then "face" with one list property of corner
// indices, so every byte of the body has a known meaning and is checked.

#include <bit>
#include <cmath>
#include <cstring>

#include "target_checks.hpp"

namespace hexforge::storage::detail {

namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct ScalarName {
  std::string_view name;
  Scalar type;
};
constexpr ScalarName kScalars[] = {
    {"char", Scalar::Int8},      {"int8", Scalar::Int8},       {"uchar", Scalar::UInt8},   {"uint8", Scalar::UInt8},
    {"short", Scalar::Int16},    {"int16", Scalar::Int16},     {"ushort", Scalar::UInt16}, {"uint16", Scalar::UInt16},
    {"int", Scalar::Int32},      {"int32", Scalar::Int32},     {"uint", Scalar::UInt32},   {"uint32", Scalar::UInt32},
    {"float", Scalar::Float32},  {"float32", Scalar::Float32}, {"double", Scalar::Float64}, {"float64", Scalar::Float64},
};

std::size_t sizeOf(Scalar t) {
  switch (t) {
    case Scalar::Int8:
    case Scalar::UInt8: return 1;
    case Scalar::Int16:
    case Scalar::UInt16: return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32: return 4;
    case Scalar::Float64: return 8;
  }
  return 0;
}

bool isFloat(Scalar t) { return t == Scalar::Float32 || t == Scalar::Float64; }

// A little-endian scalar at p, as a double (every integer type fits exactly).
double loadScalar(const char* p, Scalar t) {
  static_assert(std::endian::native == std::endian::little, "the binary PLY check assumes a little-endian host");
  switch (t) {
    case Scalar::Int8: return double(std::int8_t(*p));
    case Scalar::UInt8: return double(std::uint8_t(*p));
    case Scalar::Int16: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
    case Scalar::UInt16: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    case Scalar::Int32: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
    case Scalar::UInt32: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
    case Scalar::Float32: { float v; std::memcpy(&v, p, 4); return v; }
    case Scalar::Float64: { double v; std::memcpy(&v, p, 8); return v; }
  }
  return 0;
}

struct Header {
  bool binary = false;
  std::size_t vertices = 0, faces = 0;
  std::vector<Scalar> vertexProperties;
  std::vector<bool> isCoordinate;  // per vertex property: x, y or z
  Scalar listCount = Scalar::UInt8, listIndex = Scalar::Int32;
  std::size_t bodyOffset = 0;  // byte after "end_header\n"
  std::size_t bodyLine = 0;    // line of the first body line (ASCII)
};

Header readHeader(std::string_view bytes, const std::string& source) {
  // The header is text even in a binary file: read it line by line up to end_header,
  // without letting TextLines see the binary body.
  const std::size_t end = bytes.find("end_header");
  if (bytes.empty()) throw FileError(source, 0, "file is empty");
  if (!bytes.starts_with("ply")) throw FileError(source, 1, "not a PLY file (it does not start with 'ply')");
  if (end == std::string_view::npos) throw FileError(source, 0, "PLY header without 'end_header'");
  const std::size_t nl = bytes.find('\n', end);
  if (nl == std::string_view::npos) throw FileError(source, 0, "file ends after 'end_header'");
  Header h;
  h.bodyOffset = nl + 1;
  TextLines lines(bytes.substr(0, h.bodyOffset), source);
  std::string_view line;
  enum { None, Vertex, Face } element = None;
  bool sawFormat = false, sawFaces = false, faceList = false, sawEnd = false;
  int coordinates = 0;
  lines.next(line);
  if (line != "ply") lines.fail("expected 'ply', got " + quotedWord(line));
  while (lines.next(line)) {
    const auto w = words(line);
    if (w.empty()) lines.fail("blank line in a PLY header");
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      sawEnd = true;
      break;
    }
    if (w[0] == "format") {
      if (w.size() != 3 || w[2] != "1.0") lines.fail("unsupported PLY format line " + quotedWord(line));
      if (w[1] == "ascii") h.binary = false;
      else if (w[1] == "binary_little_endian") h.binary = true;
      else if (w[1] == "binary_big_endian") lines.fail("big-endian binary PLY is not supported");
      else lines.fail("unknown PLY format " + quotedWord(w[1]));
      sawFormat = true;
    } else if (w[0] == "element") {
      if (w.size() != 3) lines.fail("expected 'element NAME COUNT', got " + quotedWord(line));
      const std::int64_t n = wholeInteger(lines, w[2], "element count");
      if (n < 0 || n > (1ll << 32)) lines.fail("element count " + quotedWord(w[2]) + " is out of range");
      if (w[1] == "vertex" && element == None) {
        element = Vertex;
        h.vertices = std::size_t(n);
      } else if (w[1] == "face" && element == Vertex) {
        element = Face;
        h.faces = std::size_t(n);
        sawFaces = true;
      } else {
        lines.fail("element " + quotedWord(w[1]) + ": a target PLY holds a 'vertex' then a 'face' element only");
      }
    } else if (w[0] == "property") {
      auto scalar = [&](std::string_view name) {
        for (const auto& s : kScalars)
          if (s.name == name) return s.type;
        lines.fail("unknown PLY type " + quotedWord(name));
      };
      if (element == Vertex) {
        if (w.size() != 3) lines.fail("expected 'property TYPE NAME' for a vertex, got " + quotedWord(line));
        h.vertexProperties.push_back(scalar(w[1]));
        const bool xyz = w[2] == "x" || w[2] == "y" || w[2] == "z";
        coordinates += xyz;
        h.isCoordinate.push_back(xyz);
      } else if (element == Face) {
        if (faceList || w.size() != 5 || w[1] != "list" || (w[4] != "vertex_indices" && w[4] != "vertex_index"))
          lines.fail("a face element must hold one 'property list TYPE TYPE vertex_indices', got " + quotedWord(line));
        h.listCount = scalar(w[2]);
        h.listIndex = scalar(w[3]);
        if (isFloat(h.listCount) || isFloat(h.listIndex)) lines.fail("face list types must be integers");
        faceList = true;
      } else {
        lines.fail("property before any element");
      }
    } else {
      lines.fail("unknown PLY header line " + quotedWord(line));
    }
  }
  // find() may have stopped at "end_header" inside a comment.
  if (!sawEnd) throw FileError(source, lines.line(), "PLY header without an 'end_header' line");
  if (!sawFormat) throw FileError(source, 0, "PLY header without a 'format' line");
  if (coordinates != 3) throw FileError(source, 0, "PLY vertices need the properties x, y and z");
  if (!sawFaces || !faceList) throw FileError(source, 0, "PLY without a face element and its index list");
  if (h.vertices == 0 || h.faces == 0) throw FileError(source, 0, "PLY surface without vertices or faces");
  h.bodyLine = lines.line() + 1;
  return h;
}

void checkAsciiBody(std::string_view bytes, const Header& h, const std::string& source) {
  const std::string_view body = bytes.substr(h.bodyOffset);
  // Untrusted counts: every number takes at least two bytes (a digit and a separator).
  const std::uint64_t least = std::uint64_t(h.vertices) * h.vertexProperties.size() * 2 + std::uint64_t(h.faces) * 8;
  if (least > body.size())
    throw FileError(source, h.bodyLine - 1, "the header declares " + std::to_string(h.vertices) + " vertices and " +
                                                std::to_string(h.faces) + " faces, which cannot fit in the " +
                                                std::to_string(body.size()) + " bytes that follow");
  TextLines lines(body, source);
  std::string_view line;
  const std::size_t offset = h.bodyLine - 1;  // TextLines counts from the body's first line
  auto fail = [&](std::string problem) { throw FileError(source, lines.line() + offset, std::move(problem)); };
  auto next = [&](const char* what, std::size_t i, std::size_t n) {
    do {
      if (!lines.next(line))
        throw FileError(source, lines.line() + offset, "file ends before " + std::string(what) + " " +
                                                           std::to_string(i + 1) + " of " + std::to_string(n));
    } while (line.empty());
  };
  auto rethrowAtLine = [&](auto&& check) {
    try {
      check();
    } catch (const FileError& e) {
      fail(e.problem());
    }
  };
  for (std::size_t v = 0; v < h.vertices; ++v) {
    next("vertex", v, h.vertices);
    const auto w = words(line);
    if (w.size() != h.vertexProperties.size())
      fail("vertex " + std::to_string(v + 1) + ": expected " + std::to_string(h.vertexProperties.size()) + " numbers, got " +
           quotedWord(line));
    rethrowAtLine([&] {
      for (auto word : w) floatNumber(lines, word, "vertex property");
    });
  }
  for (std::size_t f = 0; f < h.faces; ++f) {
    next("face", f, h.faces);
    const auto w = words(line);
    std::int64_t k = 0;
    rethrowAtLine([&] { k = wholeInteger(lines, w[0], "corner count"); });
    if (k < 3 || std::int64_t(w.size()) != k + 1)
      fail("face " + std::to_string(f + 1) + ": expected a corner count of at least 3 and that many indices, got " +
           quotedWord(line));
    for (std::int64_t i = 1; i <= k; ++i) {
      std::int64_t c = 0;
      rethrowAtLine([&] { c = wholeInteger(lines, w[std::size_t(i)], "corner index"); });
      if (c < 0 || std::uint64_t(c) >= h.vertices)
        fail("face " + std::to_string(f + 1) + ": corner " + std::to_string(c) + " is not a vertex");
    }
  }
  while (lines.next(line))
    if (!line.empty()) fail("unexpected " + quotedWord(line) + " after the last face");
}

// Binary errors name the byte offset from the start of the file, as "byte N".
void checkBinaryBody(std::string_view bytes, const Header& h, const std::string& source) {
  auto fail = [&](std::size_t at, std::string problem) {
    throw FileError(source, 0, "byte " + std::to_string(at) + ": " + std::move(problem));
  };
  std::size_t stride = 0;
  for (Scalar t : h.vertexProperties) stride += sizeOf(t);
  const std::size_t available = bytes.size() - h.bodyOffset;
  if (std::uint64_t(h.vertices) * stride + std::uint64_t(h.faces) * (sizeOf(h.listCount) + 3 * sizeOf(h.listIndex)) >
      available)
    fail(h.bodyOffset, "the header declares " + std::to_string(h.vertices) + " vertices and " + std::to_string(h.faces) +
                           " faces, more than the " + std::to_string(available) + " bytes that follow hold");
  std::size_t at = h.bodyOffset;
  for (std::size_t v = 0; v < h.vertices; ++v)
    for (std::size_t p = 0; p < h.vertexProperties.size(); ++p) {
      const Scalar t = h.vertexProperties[p];
      if (isFloat(t) && !std::isfinite(loadScalar(bytes.data() + at, t)))
        fail(at, "vertex " + std::to_string(v + 1) + " has a non-finite property");
      at += sizeOf(t);
    }
  for (std::size_t f = 0; f < h.faces; ++f) {
    if (bytes.size() - at < sizeOf(h.listCount)) fail(at, "file ends in face " + std::to_string(f + 1) + " of " + std::to_string(h.faces));
    const double k = loadScalar(bytes.data() + at, h.listCount);
    if (k < 3) fail(at, "face " + std::to_string(f + 1) + " has " + std::to_string(std::int64_t(k)) + " corners (at least 3 needed)");
    at += sizeOf(h.listCount);
    if ((bytes.size() - at) / sizeOf(h.listIndex) < std::size_t(k))
      fail(at, "file ends in face " + std::to_string(f + 1) + " of " + std::to_string(h.faces));
    for (std::size_t i = 0; i < std::size_t(k); ++i, at += sizeOf(h.listIndex)) {
      const double c = loadScalar(bytes.data() + at, h.listIndex);
      if (c < 0 || c >= double(h.vertices))
        fail(at, "face " + std::to_string(f + 1) + ": corner " + std::to_string(std::int64_t(c)) + " is not a vertex");
    }
  }
  if (at != bytes.size()) fail(at, std::to_string(bytes.size() - at) + " bytes after the last face");
}

}  // namespace

CheckedCounts checkPly(std::string_view bytes, const std::string& source) {
  const Header h = readHeader(bytes, source);
  if (h.binary) checkBinaryBody(bytes, h, source);
  else checkAsciiBody(bytes, h, source);
  return {.points = h.vertices, .faces = h.faces, .binary = h.binary};
}

}  // namespace hexforge::storage::detail
