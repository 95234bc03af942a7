// MEDIT ASCII reader: one pass over the text as a token stream. The file is untrusted input
// and on the hot path of large imports, so the loop works on a string_view with
// std::from_chars, counts lines while skipping blanks, and builds strings only for errors.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "hexforge/storage/medit.hpp"
#include "hexforge/kernel/huge_pages.hpp"
#include "token_text.hpp"
#include "whole_file.hpp"

namespace hexforge::storage {

namespace {

// Ids are 32-bit everywhere in Hexforge, so no section can hold more records.
constexpr std::uint64_t kMaxCount = std::numeric_limits<std::uint32_t>::max();

// Sections Hexforge recomputes or ignores, with their record layout so they can be skipped
// while still being checked.
struct SkippedLayout {
  std::string_view keyword;
  int integers;  // integer fields per record (references included)
  int reals;     // real fields per record, read before the integers
};

constexpr SkippedLayout kSkipped[] = {
    {"Edges", 3, 0},
    {"Triangles", 4, 0},
    {"Tetrahedra", 5, 0},
    {"Prisms", 7, 0},
    {"Pyramids", 6, 0},
    {"Corners", 1, 0},
    {"Ridges", 1, 0},
    {"RequiredVertices", 1, 0},
    {"RequiredEdges", 1, 0},
    {"RequiredTriangles", 1, 0},
    {"RequiredQuadrilaterals", 1, 0},
    {"RequiredTetrahedra", 1, 0},
    {"RequiredHexahedra", 1, 0},
    {"Normals", 0, 3},
    {"Tangents", 0, 3},
    {"NormalAtVertices", 2, 0},
    {"TangentAtVertices", 2, 0},
};

constexpr std::string_view kOtherKeywords[] = {
    "MeshVersionFormatted", "Dimension", "Vertices", "Hexahedra", "Quadrilaterals", "End", "Identifier", "Geometry"};

bool isKnownKeyword(std::string_view word) {
  for (auto k : kOtherKeywords)
    if (word == k) return true;
  for (const auto& s : kSkipped)
    if (word == s.keyword) return true;
  return false;
}

bool sameIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

std::string_view keywordDifferingInCase(std::string_view word) {
  for (auto k : kOtherKeywords)
    if (sameIgnoringCase(word, k)) return k;
  for (const auto& s : kSkipped)
    if (sameIgnoringCase(word, s.keyword)) return s.keyword;
  return {};
}

// Tokens are runs of printable (or non-ASCII) bytes; a control byte ends a token so that
// skipBlanks() reports it as binary data rather than as a strange number.
bool endsTokenChar(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u <= 0x20 || u == 0x7f || c == '#';
}

// Where a record's numbers are being read: enough to word any error about them.
struct RecordContext {
  std::string_view section;
  std::uint64_t count;   // records the section announced
  std::uint64_t record;  // 0-based record being read
  const char* field;     // what the current number is, e.g. "coordinate"
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& source)
      : p_(text.data()), end_(text.data() + text.size()), source_(source) {}

  MeditMesh run() {
    checkNotBinary();
    bool sawToken = false;
    while (skipBlanks()) {
      sawToken = true;
      const std::size_t line = line_;
      const std::string_view word = takeToken();
      if (word == "End") break;
      keyword(word, line);
    }
    if (!sawToken) fail(0, "file is empty");
    if (verticesLine_ == 0) fail(0, "no Vertices section" + skippedSummary());
    if (hexahedraLine_ == 0) fail(0, "no Hexahedra section" + skippedSummary());
    if (dimensionLine_ == 0) fail(0, "no Dimension keyword (Hexforge reads 'Dimension 3' files)");
    validateHexes();
    return std::move(mesh_);
  }

 private:
  [[noreturn]] void fail(std::size_t line, std::string problem) const {
    throw FileError(source_, line, std::move(problem));
  }

  void checkNotBinary() {
    // libMeshb's binary files open with the 32-bit integer 1 as an endianness mark.
    const std::string_view head(p_, std::min<std::size_t>(4, end_ - p_));
    if (head == std::string_view("\1\0\0\0", 4) || head == std::string_view("\0\0\0\1", 4))
      fail(0, "binary MEDIT (.meshb) is not supported; only ASCII .mesh files can be read");
    if (head.substr(0, 3) == "\xEF\xBB\xBF") p_ += 3;  // a UTF-8 byte-order mark from an editor
  }

  // Moves past blanks, newlines and comments; false at the end of the text. Line counting
  // happens here so that tokens never need to be scanned twice.
  bool skipBlanks() {
    while (p_ != end_) {
      const char c = *p_;
      if (c == ' ' || c == '\t' || c == '\r') {
        ++p_;
      } else if (c == '\n') {
        ++line_;
        ++p_;
      } else if (c == '#') {
        const void* nl = std::memchr(p_, '\n', end_ - p_);
        p_ = nl ? static_cast<const char*>(nl) : end_;
      } else if (c == '\v' || c == '\f') {
        ++p_;
      } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
        fail(line_, "control byte " + detail::escapedByte(static_cast<unsigned char>(c)) +
                        " in a text file (binary data or a damaged file?)");
      } else {
        return true;
      }
    }
    return false;
  }

  // The token starting at p_ (after skipBlanks), without consuming it.
  std::string_view peekToken() const {
    const char* q = p_;
    while (q != end_ && !endsTokenChar(*q)) ++q;
    return {p_, static_cast<std::size_t>(q - p_)};
  }

  std::string_view takeToken() {
    const std::string_view t = peekToken();
    p_ += t.size();
    lastTokenLine_ = line_;
    return t;
  }

  bool endsToken(const char* q) const { return q == end_ || endsTokenChar(*q); }

  // MEDIT writers never emit '+', but scanf-based readers accept it, so hand-made files may
  // use it; std::from_chars does not.
  const char* numberStart() const {
    if (*p_ == '+' && p_ + 1 != end_ &&
        (std::isdigit(static_cast<unsigned char>(p_[1])) || p_[1] == '.'))
      return p_ + 1;
    return p_;
  }

  static std::string recordPrefix(const RecordContext& c) {
    return std::string(c.section) + " record " + std::to_string(c.record + 1) + ": ";
  }

  // Positions p_ on the next number of a record, or explains why the record is cut short.
  void startNumber(const RecordContext& c) {
    if (!skipBlanks())
      fail(lastTokenLine_, std::string(c.section) + ": expected " + std::to_string(c.count) +
                               " records, file ends after " + std::to_string(c.record));
  }

  [[noreturn]] void notANumber(const RecordContext& c, const char* kind) const {
    const std::string_view token = peekToken();
    if (isKnownKeyword(token))
      fail(line_, std::string(c.section) + ": expected " + std::to_string(c.count) +
                      " records, found " + detail::quotedToken(token) + " after " + std::to_string(c.record));
    fail(line_, recordPrefix(c) + "expected " + kind + " (" + c.field + "), got " + detail::quotedToken(token));
  }

  std::int64_t integer(const RecordContext& c) {
    startNumber(c);
    std::int64_t value = 0;
    const auto [q, ec] = std::from_chars(numberStart(), end_, value);
    if (ec == std::errc::result_out_of_range && endsToken(q))
      fail(line_, recordPrefix(c) + c.field + " " + detail::quotedToken(peekToken()) +
                      " is out of the 64-bit integer range");
    if (ec != std::errc() || !endsToken(q)) notANumber(c, "an integer");
    p_ = q;
    lastTokenLine_ = line_;
    return value;
  }

  std::int32_t reference(const RecordContext& c) {
    const std::int64_t value = integer(c);
    if (value < std::numeric_limits<std::int32_t>::min() ||
        value > std::numeric_limits<std::int32_t>::max())
      fail(line_,
           recordPrefix(c) + "reference " + std::to_string(value) + " does not fit in 32 bits");
    return static_cast<std::int32_t>(value);
  }

  double real(const RecordContext& c) {
    startNumber(c);
    double value = 0;
    const auto [q, ec] = std::from_chars(numberStart(), end_, value);
    if (ec == std::errc::result_out_of_range && endsToken(q))
      fail(line_, recordPrefix(c) + c.field + " " + detail::quotedToken(peekToken()) +
                      " is out of the range of a double");
    if (ec != std::errc() || !endsToken(q)) notANumber(c, "a number");
    if (!std::isfinite(value))
      fail(line_, recordPrefix(c) + c.field + " " + detail::quotedToken(peekToken()) + " is not finite");
    p_ = q;
    lastTokenLine_ = line_;
    return value;
  }

  // The integer after a keyword (a count, a version, a dimension), which may sit on the next
  // line as Gmsh writes it.
  std::int64_t keywordValue(std::string_view keyword, const char* what) {
    if (!skipBlanks())
      fail(lastTokenLine_, std::string(keyword) + ": file ends before the " + what);
    std::int64_t value = 0;
    const auto [q, ec] = std::from_chars(numberStart(), end_, value);
    if (ec == std::errc::result_out_of_range && endsToken(q))
      fail(line_,
           std::string(keyword) + ": " + what + " " + detail::quotedToken(peekToken()) + " is out of range");
    if (ec != std::errc() || !endsToken(q))
      fail(line_, std::string(keyword) + ": expected the " + what + ", got " + detail::quotedToken(peekToken()));
    p_ = q;
    lastTokenLine_ = line_;
    return value;
  }

  std::uint64_t count(std::string_view keyword) {
    const std::int64_t n = keywordValue(keyword, "count");
    if (n < 0) fail(line_, std::string(keyword) + ": negative count " + std::to_string(n));
    if (static_cast<std::uint64_t>(n) > kMaxCount)
      fail(line_, std::string(keyword) + ": count " + std::to_string(n) +
                      " is too large (at most " + std::to_string(kMaxCount) + ")");
    return static_cast<std::uint64_t>(n);
  }

  // A count is untrusted: reserve only what the rest of the text could hold, at two bytes
  // (a digit and a separator) per number, so "Vertices 999999999999" allocates nothing big.
  std::size_t plausibleRecords(std::uint64_t n, int numbersPerRecord) const {
    const auto fit = static_cast<std::uint64_t>(end_ - p_) / (2u * numbersPerRecord);
    return static_cast<std::size_t>(std::min(n, fit));
  }

  void keyword(std::string_view word, std::size_t line) {
    if (word == "Vertices") return vertices(line);
    if (word == "Hexahedra") return hexahedra(line);
    if (word == "Quadrilaterals") return quadrilaterals(line);
    if (word == "MeshVersionFormatted") return version(line);
    if (word == "Dimension") return dimension(line);
    if (word == "Identifier" || word == "Geometry") return stringValue(word);
    for (const auto& layout : kSkipped)
      if (word == layout.keyword) return skipSection(layout, line);
    unknown(word, line);
  }

  [[noreturn]] void unknown(std::string_view word, std::size_t line) const {
    const char c = word.front();
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.') {
      std::string problem = "expected a keyword, got the number " + detail::quotedToken(word);
      if (!lastSection_.empty())
        problem += " (does the count of " + lastSection_ + " match its records?)";
      fail(line, problem);
    }
    std::string problem = "unknown keyword " + detail::quotedToken(word);
    if (auto k = keywordDifferingInCase(word); !k.empty())
      problem += " (keywords are case-sensitive: " + detail::quotedToken(k) + ")";
    fail(line, problem);
  }

  void once(std::size_t& seenAt, std::string_view word, std::size_t line) const {
    if (seenAt != 0)
      fail(line, "second " + std::string(word) + " (the first is at line " +
                     std::to_string(seenAt) + ")");
    seenAt = line;
  }

  void version(std::size_t line) {
    once(versionLine_, "MeshVersionFormatted", line);
    const std::int64_t v = keywordValue("MeshVersionFormatted", "version");
    // Versions differ only in the binary layout (32/64-bit fields); ASCII reads the same.
    if (v < 1 || v > 4)
      fail(line_, "MeshVersionFormatted " + std::to_string(v) + " is not supported (1 to 4)");
  }

  void dimension(std::size_t line) {
    once(dimensionLine_, "Dimension", line);
    const std::int64_t d = keywordValue("Dimension", "dimension");
    if (d != 3)
      fail(line_, "Dimension " + std::to_string(d) +
                      " is not supported: Hexforge reads volume meshes (Dimension 3)");
  }

  void vertices(std::size_t line) {
    once(verticesLine_, "Vertices section", line);
    const std::uint64_t n = count("Vertices");
    lastSection_ = "Vertices at line " + std::to_string(line);
    kernel::reserveHuge(mesh_.vertices, plausibleRecords(n, 4));
    kernel::reserveHuge(mesh_.vertexRefs, plausibleRecords(n, 4));
    RecordContext c{"Vertices", n, 0, "coordinate"};
    for (; c.record < n; ++c.record) {
      c.field = "coordinate";
      const double x = real(c);
      const double y = real(c);
      const double z = real(c);
      c.field = "reference";
      const std::int32_t ref = reference(c);
      mesh_.vertices.push_back({x, y, z});
      mesh_.vertexRefs.push_back(ref);
    }
  }

  void hexahedra(std::size_t line) {
    once(hexahedraLine_, "Hexahedra section", line);
    const std::uint64_t n = count("Hexahedra");
    lastSection_ = "Hexahedra at line " + std::to_string(line);
    // Vertices may come later, so indices are checked once the whole file is read; this is
    // where to look again for the line of a bad one.
    hexRecordsBegin_ = p_;
    hexRecordsLine_ = line_;
    kernel::reserveHuge(mesh_.hexes, plausibleRecords(n, 9));
    kernel::reserveHuge(mesh_.hexRefs, plausibleRecords(n, 9));
    RecordContext c{"Hexahedra", n, 0, "vertex index"};
    for (; c.record < n; ++c.record) {
      c.field = "vertex index";
      std::array<std::uint32_t, 8> hex;
      for (auto& v : hex) v = vertexIndex(c);
      c.field = "reference";
      const std::int32_t ref = reference(c);
      mesh_.hexes.push_back(hex);
      mesh_.hexRefs.push_back(ref);
    }
  }

  // A one-based vertex index, range-checked later (Vertices may come after the elements).
  std::uint32_t vertexIndex(const RecordContext& c) {
    const std::int64_t index = integer(c);
    // 0 is never a valid one-based index: it marks anything out of 32-bit range too.
    return index >= 1 && static_cast<std::uint64_t>(index) <= kMaxCount ? static_cast<std::uint32_t>(index) : 0;
  }

  // Kept rather than skipped: their refs are the file's side sets (format_medit.cpp).
  void quadrilaterals(std::size_t line) {
    once(quadrilateralsLine_, "Quadrilaterals section", line);
    const std::uint64_t n = count("Quadrilaterals");
    lastSection_ = "Quadrilaterals at line " + std::to_string(line);
    quadRecordsBegin_ = p_;
    quadRecordsLine_ = line_;
    kernel::reserveHuge(mesh_.quads, plausibleRecords(n, 5));
    kernel::reserveHuge(mesh_.quadRefs, plausibleRecords(n, 5));
    RecordContext c{"Quadrilaterals", n, 0, "vertex index"};
    for (; c.record < n; ++c.record) {
      c.field = "vertex index";
      std::array<std::uint32_t, 4> quad;
      for (auto& v : quad) v = vertexIndex(c);
      c.field = "reference";
      const std::int32_t ref = reference(c);
      mesh_.quads.push_back(quad);
      mesh_.quadRefs.push_back(ref);
    }
  }

  void skipSection(const SkippedLayout& layout, std::size_t line) {
    const std::uint64_t n = count(layout.keyword);
    lastSection_ = std::string(layout.keyword) + " at line " + std::to_string(line);
    RecordContext c{layout.keyword, n, 0, "number"};
    for (; c.record < n; ++c.record) {
      for (int i = 0; i < layout.reals; ++i) real(c);
      for (int i = 0; i < layout.integers; ++i) integer(c);
    }
    mesh_.skippedSections.push_back(std::string(layout.keyword) + " (" + std::to_string(n) + ")");
  }

  // Identifier and Geometry carry one string: quoted (spaces allowed, same line) or bare.
  void stringValue(std::string_view word) {
    if (!skipBlanks()) fail(lastTokenLine_, std::string(word) + ": file ends before its value");
    std::string_view value;
    if (*p_ == '"') {
      const char* q = p_ + 1;
      while (q != end_ && *q != '"' && *q != '\n') ++q;
      if (q == end_ || *q != '"') fail(line_, std::string(word) + ": unterminated string");
      value = std::string_view(p_ + 1, static_cast<std::size_t>(q - p_ - 1));
      p_ = q + 1;
      lastTokenLine_ = line_;
    } else {
      value = takeToken();
    }
    lastSection_.clear();
    mesh_.skippedSections.push_back(std::string(word) + " (" + detail::quotedToken(value) + ")");
  }

  // What the file does have, for the "no Hexahedra section" error.
  std::string skippedSummary() const {
    std::vector<std::string> sections;
    if (quadrilateralsLine_ != 0) sections.push_back("Quadrilaterals (" + std::to_string(mesh_.quads.size()) + ")");
    sections.insert(sections.end(), mesh_.skippedSections.begin(), mesh_.skippedSections.end());
    if (sections.empty()) return {};
    std::string s = "; the file has ";
    for (std::size_t i = 0; i < sections.size(); ++i) {
      if (i) s += ", ";
      s += sections[i];
    }
    return s;
  }

  // Finds the line and text of the `index`-th token of a section's records from where they
  // begin; only used to word an error, so it may rescan.
  std::pair<std::size_t, std::string_view> recordToken(const char* begin, std::size_t line, std::uint64_t index) {
    p_ = begin;
    line_ = line;
    for (std::uint64_t i = 0; i < index; ++i) {
      skipBlanks();
      takeToken();
    }
    skipBlanks();
    return {line_, peekToken()};
  }

  // Checks every record's indices (in range, distinct within the record) and makes them
  // 0-based; `begin`/`line` locate the records' text for the error.
  template <std::size_t N>
  void validateRecords(std::vector<std::array<std::uint32_t, N>>& records, const char* section,
                       const char* begin, std::size_t beginLine) {
    const std::uint64_t nv = mesh_.vertices.size();
    const std::string range = nv == 0 ? "(the file has no vertices)" : "1.." + std::to_string(nv);
    for (std::size_t h = 0; h < records.size(); ++h) {
      auto& record = records[h];
      for (std::size_t j = 0; j < N; ++j) {
        if (record[j] == 0 || record[j] > nv) {
          const auto [line, token] = recordToken(begin, beginLine, h * (N + 1) + j);
          fail(line, std::string(section) + " record " + std::to_string(h + 1) + ": vertex index " +
                         std::string(token) + " out of range " + range);
        }
        for (std::size_t k = 0; k < j; ++k)
          if (record[k] == record[j]) {
            const auto [line, token] = recordToken(begin, beginLine, h * (N + 1) + j);
            fail(line, std::string(section) + " record " + std::to_string(h + 1) + ": vertex " +
                           std::to_string(record[j]) + " appears twice (corners " +
                           std::to_string(k + 1) + " and " + std::to_string(j + 1) + ")");
          }
      }
      for (auto& v : record) --v;
    }
  }

  void validateHexes() {
    validateRecords(mesh_.hexes, "Hexahedra", hexRecordsBegin_, hexRecordsLine_);
    validateRecords(mesh_.quads, "Quadrilaterals", quadRecordsBegin_, quadRecordsLine_);
  }

  const char* p_;
  const char* end_;
  const std::string& source_;
  std::size_t line_ = 1;
  std::size_t lastTokenLine_ = 1;
  std::size_t versionLine_ = 0;
  std::size_t dimensionLine_ = 0;
  std::size_t verticesLine_ = 0;
  std::size_t hexahedraLine_ = 0;
  const char* hexRecordsBegin_ = nullptr;
  std::size_t hexRecordsLine_ = 0;
  std::size_t quadrilateralsLine_ = 0;
  const char* quadRecordsBegin_ = nullptr;
  std::size_t quadRecordsLine_ = 0;
  std::string lastSection_;
  MeditMesh mesh_;
};

}  // namespace

MeditMesh parseMedit(std::string_view text, const std::string& sourceName) {
  return Parser(text, sourceName).run();
}

MeditMesh readMedit(const std::filesystem::path& path) {
  return parseMedit(detail::readWholeFile(path, ".mesh"), path.string());
}

}  // namespace hexforge::storage
