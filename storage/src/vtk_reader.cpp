// Legacy VTK reader (ASCII UNSTRUCTURED_GRID): the layout Hexforge writes (4.2, SCALARS) and
// what meshio and VTK itself write (5.1 OFFSETS/CONNECTIVITY, FIELD arrays). Every declared
// count is bounded by what the rest of the text can hold before anything is allocated.

#include <algorithm>
#include <cctype>
#include <string>
#include <utility>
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
using detail::TextCursor;
using detail::VtkArray;

// Legacy type names to VTU's; empty for what Hexforge cannot read ("bit", "string").
std::string xmlTypeOf(std::string_view legacy) {
  std::string t(legacy);
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  // VTK 9 and meshio's 5.1 writer name sized types: vtktypeuint8, vtktypeint64, vtktypefloat32, …
  if (t.starts_with("vtktype")) {
    static constexpr std::pair<std::string_view, std::string_view> kSized[] = {
        {"int8", "Int8"},   {"uint8", "UInt8"},   {"int16", "Int16"},     {"uint16", "UInt16"},    {"int32", "Int32"},
        {"uint32", "UInt32"}, {"int64", "Int64"}, {"uint64", "UInt64"}, {"float32", "Float32"}, {"float64", "Float64"}};
    for (const auto& [legacy, xml] : kSized)
      if (t.substr(7) == legacy) return std::string(xml);
    return {};
  }
  if (t == "unsigned_char") return "UInt8";
  if (t == "char" || t == "signed_char") return "Int8";
  if (t == "short") return "Int16";
  if (t == "unsigned_short") return "UInt16";
  if (t == "int") return "Int32";
  if (t == "unsigned_int") return "UInt32";
  if (t == "long" || t == "vtkidtype") return "Int64";
  if (t == "unsigned_long") return "UInt64";
  if (t == "float") return "Float32";
  if (t == "double") return "Float64";
  return {};
}

// VTK's legacy writer encodes blanks and '%' in names as %XX; Hexforge's does too.
std::string decodedName(std::string_view name) {
  std::string out;
  auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name[i] == '%' && i + 2 < name.size() && hex(name[i + 1]) >= 0 && hex(name[i + 2]) >= 0) {
      out += static_cast<char>(hex(name[i + 1]) * 16 + hex(name[i + 2]));
      i += 2;
    } else {
      out += name[i];
    }
  }
  return out;
}

class LegacyParser {
 public:
  LegacyParser(std::string_view text, const std::string& source) : c_(text, source) {}

  GroupedSoup run() {
    header();
    while (!c_.atEnd()) {
      const std::size_t line = c_.line();
      const std::string_view word = c_.token("a keyword");
      keyword(word, line);
    }
    if (pointsLine_ == 0) c_.failAt(0, "no POINTS section");
    if (cellsLine_ == 0) c_.failAt(0, "no CELLS section");
    if (typesLine_ == 0) c_.failAt(0, "no CELL_TYPES section");
    read_.hexes = detail::vtkHexCells(ends_, connectivity_, types_, read_.points.size(),
                                      [this](const std::string& p) { c_.failAt(cellsLine_, "CELLS: " + p); });
    return detail::groupedFromVtk(std::move(read_));
  }

 private:
  void header() {
    const std::string_view first = c_.restOfLine();
    if (first.substr(0, 22) != "# vtk DataFile Version")
      c_.failAt(1, "not a legacy VTK file (the first line is not '# vtk DataFile Version …')");
    c_.restOfLine();  // the title: free text
    std::string format(c_.restOfLine());
    std::transform(format.begin(), format.end(), format.begin(), [](unsigned char ch) { return char(std::toupper(ch)); });
    if (format == "BINARY")
      c_.failAt(3, "binary legacy VTK is not supported; write ASCII legacy files or .vtu");
    if (format != "ASCII") c_.failAt(3, "expected ASCII or BINARY, got " + quotedToken(format));
    c_.expect("DATASET", "line 4");
    const std::string_view type = c_.token("the dataset type");
    if (type != "UNSTRUCTURED_GRID")
      c_.fail("DATASET " + std::string(type) + " is not supported: Hexforge reads UNSTRUCTURED_GRID hexahedra");
  }

  void once(std::size_t& at, std::string_view word, std::size_t line) {
    if (at) c_.failAt(line, "second " + std::string(word) + " (the first is at line " + std::to_string(at) + ")");
    at = line;
  }

  std::vector<double> numbers(std::size_t n, const std::string& what, bool finite) {
    std::vector<double> v;
    kernel::reserveHuge(v, n);
    for (std::size_t i = 0; i < n; ++i) v.push_back(c_.real(what, finite));
    return v;
  }

  void keyword(std::string_view word, std::size_t line) {
    if (word == "POINTS") {
      once(pointsLine_, word, line);
      const std::size_t n = c_.count("POINTS count", 6);
      if (xmlTypeOf(c_.token("the POINTS type")).empty()) c_.fail("POINTS: unknown value type");
      kernel::reserveHuge(read_.points, n);
      for (std::size_t i = 0; i < n; ++i) {
        std::array<double, 3> p;
        for (auto& x : p) x = c_.real("POINTS coordinate", true);
        read_.points.push_back(p);
      }
    } else if (word == "CELLS") {
      once(cellsLine_, word, line);
      cells();
    } else if (word == "CELL_TYPES") {
      once(typesLine_, word, line);
      const std::size_t n = c_.count("CELL_TYPES count", 2);
      types_ = numbers(n, "cell type", true);
    } else if (word == "CELL_DATA" || word == "POINT_DATA") {
      const std::size_t n = c_.count(std::string(word) + " count", 0);
      const std::size_t want = word == "CELL_DATA" ? types_.size() : read_.points.size();
      if (n != want)
        c_.failAt(line, std::string(word) + " " + std::to_string(n) + " does not match the " + std::to_string(want) +
                            (word == "CELL_DATA" ? " cells" : " points"));
      target_ = word == "CELL_DATA" ? &read_.cellArrays : &read_.pointArrays;
      tuples_ = n;
    } else if (word == "SCALARS") {
      attribute(line);
      VtkArray a{.name = decodedName(c_.token("the SCALARS name")), .type = {}, .components = 1, .values = {}};
      a.type = xmlTypeOf(c_.token("the SCALARS type"));
      if (a.type.empty()) c_.fail("SCALARS '" + a.name + "': unsupported value type");
      // An optional component count, then an optional LOOKUP_TABLE line.
      const std::string_view next = c_.peek();
      if (!next.empty() && std::isdigit(static_cast<unsigned char>(next[0]))) a.components = c_.count("SCALARS components", 0, 4);
      if (a.components == 0) c_.fail("SCALARS '" + a.name + "': 0 components");
      if (c_.peek() == "LOOKUP_TABLE") {
        c_.token("LOOKUP_TABLE");
        c_.token("the lookup table name");
      }
      values(a);
    } else if (word == "FIELD") {
      // Before CELL_DATA/POINT_DATA a FIELD is the dataset's own (time, names): skipped.
      const bool dataset = target_ == nullptr;
      c_.token("the FIELD name");
      const std::size_t arrays = c_.count("FIELD array count", 4);
      for (std::size_t i = 0; i < arrays; ++i) {
        VtkArray a{.name = decodedName(c_.token("a FIELD array name")), .type = {}, .components = 1, .values = {}};
        a.components = c_.count("FIELD array components", 2, 1u << 16);
        const std::size_t tuples = c_.count("FIELD array tuples", 2);
        if (dataset) {
          c_.token("the FIELD array type");
          if (tuples * a.components > c_.remaining() / 2) c_.fail("FIELD array '" + a.name + "' is longer than the rest of the file");
          numbers(tuples * a.components, "a value of '" + a.name + "'", false);
          read_.notes.push_back("ignored dataset field data '" + a.name + "'");
          skipMetadata();
          continue;
        }
        if (tuples != tuples_)
          c_.fail("FIELD array '" + a.name + "' has " + std::to_string(tuples) + " tuples for " + std::to_string(tuples_));
        a.type = xmlTypeOf(c_.token("the FIELD array type"));
        if (a.type.empty()) c_.fail("FIELD array '" + a.name + "': unsupported value type");
        values(a);
        skipMetadata();
      }
    } else if (word == "VECTORS" || word == "NORMALS" || word == "TENSORS") {
      attribute(line);
      VtkArray a{.name = decodedName(c_.token("the array name")), .type = {}, .components = word == "TENSORS" ? 9u : 3u, .values = {}};
      a.type = xmlTypeOf(c_.token("the array type"));
      if (a.type.empty()) c_.fail(std::string(word) + " '" + a.name + "': unsupported value type");
      values(a);
    } else if (word == "METADATA") {
      skipMetadata(true);
    } else {
      c_.failAt(line, "unknown or unsupported keyword " + quotedToken(word));
    }
  }

  void attribute(std::size_t line) {
    if (!target_) c_.failAt(line, "data array before CELL_DATA or POINT_DATA");
  }

  void values(VtkArray& a) {
    if (tuples_ * a.components > c_.remaining() / 2) c_.fail("array '" + a.name + "' is longer than the rest of the file");
    a.values = numbers(tuples_ * a.components, "a value of '" + a.name + "'", false);
    target_->push_back(std::move(a));
  }

  // VTK 9 follows arrays with a METADATA block that ends at an empty line.
  void skipMetadata(bool seen = false) {
    if (!seen) {
      if (c_.peek() != "METADATA") return;
      c_.token("METADATA");
    }
    c_.restOfLine();
    while (c_.remaining() && !c_.restOfLine().empty()) {
    }
  }

  void cells() {
    const std::size_t a = c_.count("CELLS count", 2);
    const std::size_t b = c_.count("CELLS size", 2);
    if (c_.peek() == "OFFSETS") {
      // 5.1: a offsets (starting at 0), b connectivity entries.
      c_.token("OFFSETS");
      c_.token("the OFFSETS type");
      std::vector<double> offsets = numbers(a, "an offset", true);
      c_.expect("CONNECTIVITY", "after the offsets");
      c_.token("the CONNECTIVITY type");
      connectivity_ = numbers(b, "a point index", true);
      if (offsets.empty() || offsets.front() != 0) c_.fail("CELLS: OFFSETS must start at 0");
      ends_.assign(offsets.begin() + 1, offsets.end());
      return;
    }
    // Up to 5.0: a cells, each its point count and points, b numbers in all.
    std::size_t used = 0;
    ends_.reserve(a);
    connectivity_.reserve(std::min<std::size_t>(b, 8 * a));
    for (std::size_t i = 0; i < a; ++i) {
      const std::size_t k = c_.count("the point count of cell " + std::to_string(i), 2, 1u << 20);
      if (used + k + 1 > b) c_.fail("CELLS: the cells hold more than the declared size " + std::to_string(b));
      used += k + 1;
      for (std::size_t j = 0; j < k; ++j) connectivity_.push_back(c_.real("a point index", true));
      ends_.push_back(static_cast<double>(connectivity_.size()));
    }
    if (used != b) c_.fail("CELLS: declared size " + std::to_string(b) + " but the cells hold " + std::to_string(used));
  }

  TextCursor c_;
  detail::VtkRead read_;
  std::vector<double> ends_, connectivity_, types_;
  std::vector<VtkArray>* target_ = nullptr;
  std::size_t tuples_ = 0;
  std::size_t pointsLine_ = 0, cellsLine_ = 0, typesLine_ = 0;
};

}  // namespace

GroupedSoup parseVtkLegacy(std::string_view text, const std::string& sourceName) {
  return LegacyParser(text, sourceName).run();
}

GroupedSoup readVtkLegacy(const std::filesystem::path& path) {
  return parseVtkLegacy(detail::readWholeFile(path, "VTK"), path.string());
}

}  // namespace hexforge::storage
