// The strict checks of the text target formats (OBJ, OFF, ASCII STL); see target_checks.hpp.

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstring>

#include "target_checks.hpp"

namespace hexforge::storage::detail {

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

bool TextLines::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  const char* begin = text_.data() + pos_;
  const void* nl = std::memchr(begin, '\n', text_.size() - pos_);
  const std::size_t length = nl ? std::size_t(static_cast<const char*>(nl) - begin) : text_.size() - pos_;
  pos_ += length + (nl ? 1 : 0);
  ++line_;
  line = std::string_view(begin, length);
  for (char c : line) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && !isBlank(c)) || u == 0x7f)
      fail("control byte " + quotedWord(std::string_view(&c, 1)) + " in a text file (binary data or a damaged file?)");
  }
  line = trimmed(line);
  return true;
}

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isBlank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !isBlank(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::string quotedWord(std::string_view word) {
  static constexpr char kHex[] = "0123456789abcdef";
  constexpr std::size_t kMaxShown = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < word.size() && i < kMaxShown; ++i) {
    const auto c = static_cast<unsigned char>(word[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += char(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (word.size() > kMaxShown) out += "...";
  return out + "'";
}

double finiteNumber(const TextLines& lines, std::string_view word, const char* what) {
  // Writers never need '+', but scanf-based ones accept it; std::from_chars does not.
  std::string_view digits = word;
  if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range)
    lines.fail(std::string(what) + " " + quotedWord(word) + " is out of the range of a double");
  if (ec != std::errc() || end != digits.data() + digits.size())
    lines.fail("expected a number (" + std::string(what) + "), got " + quotedWord(word));
  if (!std::isfinite(value)) lines.fail(std::string(what) + " " + quotedWord(word) + " is not finite");
  return value;
}

double floatNumber(const TextLines& lines, std::string_view word, const char* what) {
  const double value = finiteNumber(lines, word, what);
  const auto single = float(value);
  // Outside the normal float range OpenMesh's stream extraction fails and keeps a stale
  // value, so such numbers are refused rather than read differently from what the file says.
  if (!std::isfinite(single) || (value != 0 && std::fabs(single) < FLT_MIN))
    lines.fail(std::string(what) + " " + quotedWord(word) + " is outside the range of a float (OpenMesh reads floats)");
  return value;
}

std::int64_t wholeInteger(const TextLines& lines, std::string_view word, const char* what) {
  std::string_view digits = word;
  if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size())
    lines.fail("expected an integer (" + std::string(what) + "), got " + quotedWord(word));
  return value;
}

// ---- OBJ ---------------------------------------------------------------------------------

namespace {

// One corner of an OBJ face, "v", "v/t", "v//n" or "v/t/n" (1-based, or negative =
// counted back from the last one defined so far); each reference must name an element
// defined above it, as OpenMesh resolves them while reading.
void checkObjCorner(const TextLines& lines, std::string_view corner, std::size_t vertices, std::size_t texcoords,
                    std::size_t normals) {
  const std::size_t defined[3] = {vertices, texcoords, normals};
  static constexpr const char* kWhat[3] = {"vertex", "texture coordinate", "normal"};
  std::size_t part = 0;
  while (true) {
    const std::size_t slash = corner.find('/');
    const std::string_view ref = corner.substr(0, slash);
    if (part > 2) lines.fail("face corner with more than three references: " + quotedWord(corner));
    if (!ref.empty() || part == 0) {
      const std::int64_t i = wholeInteger(lines, ref, "face corner");
      const auto count = std::int64_t(defined[part]);
      if (i == 0 || i > count || i < -count)
        lines.fail("face corner " + quotedWord(corner) + " names " + kWhat[part] + " " + std::to_string(i) + ", but " +
                   std::to_string(count) + " are defined above it");
    }
    if (slash == std::string_view::npos) return;
    corner.remove_prefix(slash + 1);
    ++part;
  }
}

}  // namespace

CheckedCounts checkObj(std::string_view text, const std::string& source) {
  TextLines lines(text, source);
  CheckedCounts counts;
  std::size_t texcoords = 0, normals = 0;
  std::string_view line;
  while (lines.next(line)) {
    if (line.empty() || line.front() == '#') continue;
    const auto w = words(line);
    const std::string_view statement = w.front();
    if (statement == "v") {
      // x y z, optionally w or an r g b colour.
      if (w.size() < 4 || w.size() > 7) lines.fail("vertex with " + std::to_string(w.size() - 1) + " numbers (3 expected)");
      for (std::size_t i = 1; i < w.size(); ++i) floatNumber(lines, w[i], "vertex coordinate");
      ++counts.points;
    } else if (statement == "vt" || statement == "vn") {
      if (w.size() < 2 || w.size() > 4) lines.fail(std::string(statement) + " with " + std::to_string(w.size() - 1) + " numbers");
      for (std::size_t i = 1; i < w.size(); ++i) floatNumber(lines, w[i], "coordinate");
      ++(statement == "vt" ? texcoords : normals);
    } else if (statement == "f") {
      if (w.size() < 4) lines.fail("face with " + std::to_string(w.size() - 1) + " corners (at least 3 needed)");
      std::vector<std::int64_t> corners;
      for (std::size_t i = 1; i < w.size(); ++i) {
        checkObjCorner(lines, w[i], counts.points, texcoords, normals);
        const std::int64_t v = wholeInteger(lines, w[i].substr(0, w[i].find('/')), "face corner");
        corners.push_back(v < 0 ? std::int64_t(counts.points) + v : v - 1);
      }
      // OpenMesh collapses repeated corners and drops a face left with fewer than three.
      std::sort(corners.begin(), corners.end());
      if (std::unique(corners.begin(), corners.end()) - corners.begin() < 3) ++counts.facesOpenMeshDrops;
      ++counts.faces;
    } else if (statement == "mtllib") {
      counts.materialLibraryOffsets.push_back(std::size_t(statement.data() - text.data()));
    } else if (statement == "g" || statement == "o" || statement == "s" || statement == "usemtl" ||
               statement == "l" || statement == "p" || statement == "vp") {
      // Groups, smoothing, materials, lines and points: no surface, ignored.
    } else {
      lines.fail("unknown OBJ statement " + quotedWord(statement));
    }
  }
  if (lines.line() == 0) throw FileError(source, 0, "file is empty");
  if (counts.points == 0) throw FileError(source, 0, "no vertices ('v' lines): not an OBJ surface");
  if (counts.faces == 0) throw FileError(source, 0, "no faces ('f' lines): not an OBJ surface");
  return counts;
}

// ---- OFF ---------------------------------------------------------------------------------

// OpenMesh's OFF reader takes the first line as the header, then reads numbers with
// operator>>: a comment line anywhere makes every later extraction fail (measured: a
// 2-billion-iteration loop over an uninitialised face count), and on a plain "OFF" file
// anything after a face's indices is read as the next face. So comments and face colours
// are refused here, with their line, rather than misread.
CheckedCounts checkOff(std::string_view text, const std::string& source) {
  TextLines lines(text, source);
  std::string_view line;
  auto nextContent = [&](const std::string& expected) {
    while (lines.next(line)) {
      if (line.starts_with('#')) lines.fail("comment in an OFF file (not supported: OpenMesh's reader misreads them)");
      if (!line.empty()) return;
    }
    throw FileError(source, lines.line(), "file ends before " + expected);
  };
  if (text.empty()) throw FileError(source, 0, "file is empty");
  lines.next(line);
  if (line.starts_with("OFF BINARY")) lines.fail("binary OFF is not supported; write ASCII OFF");
  if (line != "OFF") lines.fail("expected 'OFF' alone on the first line, got " + quotedWord(line));
  nextContent("the counts");
  const auto header = words(line);
  if (header.size() != 3) lines.fail("expected three counts (vertices faces edges), got " + quotedWord(line));
  const std::int64_t nv = wholeInteger(lines, header[0], "vertex count");
  const std::int64_t nf = wholeInteger(lines, header[1], "face count");
  wholeInteger(lines, header[2], "edge count");
  if (nv <= 0 || nf <= 0) lines.fail("an OFF surface needs vertices and faces, the counts are " + quotedWord(line));
  // Untrusted counts: a vertex takes at least 6 bytes ("0 0 0\n"), a face 8 ("3 0 1 2\n").
  if (nv > (1ll << 32) || nf > (1ll << 32) || std::uint64_t(nv) * 6 + std::uint64_t(nf) * 8 > lines.rest())
    lines.fail("counts " + quotedWord(line) + " cannot fit in the " + std::to_string(lines.rest()) + " bytes that follow");
  CheckedCounts counts{.points = std::size_t(nv), .faces = std::size_t(nf)};
  for (std::int64_t v = 0; v < nv; ++v) {
    nextContent("vertex " + std::to_string(v + 1) + " of " + std::to_string(nv));
    const auto w = words(line);
    if (w.size() != 3) lines.fail("vertex " + std::to_string(v + 1) + ": expected 3 numbers, got " + quotedWord(line));
    for (auto word : w) floatNumber(lines, word, "vertex coordinate");
  }
  for (std::int64_t f = 0; f < nf; ++f) {
    nextContent("face " + std::to_string(f + 1) + " of " + std::to_string(nf));
    const auto w = words(line);
    const std::int64_t k = wholeInteger(lines, w[0], "corner count");
    if (k < 3) lines.fail("face " + std::to_string(f + 1) + " has " + std::to_string(k) + " corners (at least 3 needed)");
    if (std::int64_t(w.size()) != k + 1)
      lines.fail("face " + std::to_string(f + 1) + ": expected " + std::to_string(k) + " corner indices and nothing else, got " +
                 quotedWord(line));
    for (std::int64_t i = 1; i <= k; ++i) {
      const std::int64_t v = wholeInteger(lines, w[std::size_t(i)], "corner index");
      if (v < 0 || v >= nv)
        lines.fail("face " + std::to_string(f + 1) + ": corner " + std::to_string(v) + " is not a vertex (0 to " +
                   std::to_string(nv - 1) + ")");
    }
  }
  while (lines.next(line))
    if (!line.empty()) lines.fail("unexpected " + quotedWord(line) + " after the last face");
  return counts;
}

// ---- ASCII STL ---------------------------------------------------------------------------

CheckedCounts checkAsciiStl(std::string_view text, const std::string& source) {
  TextLines lines(text, source);
  std::string_view line;
  auto expectLine = [&](std::string_view keyword, const char* context) -> std::vector<std::string_view> {
    do {
      if (!lines.next(line)) throw FileError(source, lines.line(), "file ends " + std::string(context));
    } while (line.empty());
    auto w = words(line);
    if (w.front() != keyword) lines.fail("expected '" + std::string(keyword) + "' " + context + ", got " + quotedWord(line));
    return w;
  };
  // OpenMesh finds facets by the substrings "outer" and "facet normal" anywhere in a line,
  // so a solid named "outer" would be read as a facet.
  auto checkName = [&] {
    if (line.find("outer") != std::string_view::npos || line.find("OUTER") != std::string_view::npos ||
        line.find("facet normal") != std::string_view::npos)
      lines.fail("solid name " + quotedWord(line) + " contains an STL keyword");
  };
  expectLine("solid", "at the start of an ASCII STL");
  checkName();
  CheckedCounts counts;
  for (;;) {
    do {
      if (!lines.next(line)) throw FileError(source, lines.line(), "file ends without 'endsolid'");
    } while (line.empty());
    auto w = words(line);
    if (w.front() == "endsolid") {
      checkName();
      break;
    }
    if (w.size() != 5 || w[0] != "facet" || w[1] != "normal")
      lines.fail("expected 'facet normal' and three numbers or 'endsolid', got " + quotedWord(line));
    for (int i = 2; i < 5; ++i) floatNumber(lines, w[i], "normal component");
    if (expectLine("outer", "after 'facet normal'").size() != 2 || words(line)[1] != "loop")
      lines.fail("expected 'outer loop', got " + quotedWord(line));
    float corner[3][3];
    for (int k = 0; k < 3; ++k) {
      // OpenMesh takes the three lines after "outer loop" as the corners, blank or not.
      if (!lines.next(line)) throw FileError(source, lines.line(), "file ends inside a facet");
      const auto v = words(line);
      if (v.empty() || v.front() != "vertex") lines.fail("expected 'vertex' (a facet has three), got " + quotedWord(line));
      if (v.size() != 4) lines.fail("expected 'vertex' and three numbers, got " + quotedWord(line));
      // OpenMesh reads STL coordinates as floats.
      for (int c = 0; c < 3; ++c) corner[k][c] = float(floatNumber(lines, v[c + 1], "vertex coordinate"));
    }
    // As OpenMesh merges them: equal floats (so 0 and -0 are one point).
    auto same = [&](int a, int b) { return corner[a][0] == corner[b][0] && corner[a][1] == corner[b][1] && corner[a][2] == corner[b][2]; };
    if (same(0, 1) || same(1, 2) || same(0, 2)) ++counts.facesOpenMeshDrops;
    if (expectLine("endloop", "after three vertices").size() != 1) lines.fail("unexpected " + quotedWord(line));
    if (expectLine("endfacet", "after 'endloop'").size() != 1) lines.fail("unexpected " + quotedWord(line));
    ++counts.faces;
  }
  while (lines.next(line))
    if (!line.empty()) lines.fail("unexpected " + quotedWord(line) + " after 'endsolid'");
  if (counts.faces == 0) throw FileError(source, 0, "ASCII STL without facets");
  return counts;
}

}  // namespace hexforge::storage::detail
