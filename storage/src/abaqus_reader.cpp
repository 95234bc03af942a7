// Abaqus .inp reader for the mesh subset: *NODE, *ELEMENT (C3D8 family), *ELSET, *NSET and
// element-based *SURFACE. Line-oriented, as Abaqus is: a line starting with '*' is a
// keyword (or a "**" comment), every other line is data of the last keyword. Sets may name
// ids before they are defined, so ids are resolved once the whole file is read.

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "hexforge/storage/abaqus.hpp"
#include "soup_groups.hpp"
#include "token_text.hpp"
#include "whole_file.hpp"

namespace hexforge::storage {

namespace {

constexpr std::uint64_t kMaxCount = std::numeric_limits<std::uint32_t>::max();

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Splits at commas, trimming each field; a trailing comma gives no empty last field. Into
// `out`, reused line after line so that records allocate nothing.
void splitFields(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  while (true) {
    const std::size_t comma = line.find(',');
    out.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    line.remove_prefix(comma + 1);
  }
  if (out.size() > 1 && out.back().empty()) out.pop_back();
}

std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  splitFields(line, out);
  return out;
}

constexpr std::uint32_t kNoIndex = std::numeric_limits<std::uint32_t>::max();

// Node or element ids, numbered in file order. Ids are gathered while reading and indexed
// once at the end: a dense table when they are dense enough, else a sorted one (a hash
// map per id costs several times more on a large file).
class IdIndex {
 public:
  void add(std::int64_t id, std::size_t line) {
    ids_.push_back(id);
    lines_.push_back(line);
  }
  std::size_t size() const { return ids_.size(); }
  // Throws through `fail(line, id)` for an id given twice (at its second line).
  template <class Fail>
  void build(Fail&& fail) {
    std::int64_t largest = 0;
    for (std::int64_t id : ids_) largest = std::max(largest, id);
    const std::uint64_t n = ids_.size();
    if (std::uint64_t(largest) <= 4 * n + 1024) {
      dense_.assign(std::size_t(largest) + 1, kNoIndex);
      for (std::uint32_t i = 0; i < n; ++i) {
        auto& slot = dense_[std::size_t(ids_[i])];
        if (slot != kNoIndex) fail(lines_[i], ids_[i]);
        slot = i;
      }
    } else {
      sparse_.reserve(ids_.size());
      for (std::uint32_t i = 0; i < n; ++i) sparse_.emplace_back(ids_[i], i);
      std::sort(sparse_.begin(), sparse_.end());
      for (std::size_t i = 1; i < sparse_.size(); ++i)
        if (sparse_[i].first == sparse_[i - 1].first) fail(lines_[sparse_[i].second], sparse_[i].first);
    }
  }
  std::uint32_t find(std::int64_t id) const {
    if (sparse_.empty()) return id >= 0 && std::uint64_t(id) < dense_.size() ? dense_[std::size_t(id)] : kNoIndex;
    const auto it = std::lower_bound(sparse_.begin(), sparse_.end(), std::make_pair(id, std::uint32_t(0)));
    return it != sparse_.end() && it->first == id ? it->second : kNoIndex;
  }

 private:
  std::vector<std::int64_t> ids_;
  std::vector<std::size_t> lines_;
  std::vector<std::uint32_t> dense_;
  std::vector<std::pair<std::int64_t, std::uint32_t>> sparse_;
};

struct Keyword {
  std::string name;                          // upper case, e.g. "ELEMENT", "SOLID SECTION"
  std::map<std::string, std::string> params;  // upper-case keys; values as written
  std::size_t line;
};

// A set's contents before ids are resolved: single ids (first == last) or GENERATE ranges.
struct SetItem {
  std::int64_t first, last, step;
  std::size_t line;
};

struct Set {
  std::string name;  // as first written
  bool internal = false;
  std::vector<SetItem> items;
};

struct SurfaceItem {
  std::optional<std::size_t> elset;  // index into elsets_, or
  std::int64_t element = 0;          // one element id
  int face;                          // 0..5 (Abaqus S1..S6)
  std::size_t line;
};

struct Surface {
  std::string name;
  std::vector<SurfaceItem> items;
};

// What a group of the result is, in the order the file defines them.
struct GroupRef {
  FileGroupKind kind;
  std::size_t index;  // into elsets_, nsets_ or surfaces_
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  GroupedSoup run() {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
    bool any = false;
    while (nextLine()) {
      const std::string_view line = trim(line_);
      if (line.empty()) continue;
      any = true;
      if (line.substr(0, 2) == "**") continue;
      if (line.front() == '*') {
        keyword(readKeyword(line));
        continue;
      }
      data(line);
    }
    if (!any) fail(0, "file is empty");
    finishElementRecord();
    return assemble();
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& problem) const { throw FileError(source_, line, problem); }

  // The next physical line into line_; false at the end.
  bool nextLine() {
    if (pos_ >= text_.size()) return false;
    const std::size_t nl = text_.find('\n', pos_);
    const std::size_t end = nl == std::string_view::npos ? text_.size() : nl;
    line_ = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++lineNumber_;
    for (char c : line_) {
      const auto u = static_cast<unsigned char>(c);
      if ((u < 0x20 && c != '\t' && c != '\r') || u == 0x7f)
        fail(lineNumber_, "control byte " + detail::escapedByte(u) + " in a text file (binary data or a damaged file?)");
    }
    return true;
  }

  Keyword readKeyword(std::string_view first) {
    Keyword k{.name = {}, .params = {}, .line = lineNumber_};
    std::string text(first.substr(1));
    // A keyword line ending in a comma continues on the next line.
    while (!trim(text).empty() && trim(text).back() == ',') {
      if (!nextLine()) fail(k.line, "keyword line ends with a comma but the file ends");
      text += std::string(trim(line_));
    }
    const auto parts = fields(text);
    std::string name;
    for (char c : parts[0]) {
      if (c == ' ' && (name.empty() || name.back() == ' ')) continue;  // "*SOLID  SECTION"
      name += char(std::toupper(static_cast<unsigned char>(c)));
    }
    k.name = std::string(trim(name));
    if (k.name.empty()) fail(k.line, "'*' without a keyword");
    for (std::size_t i = 1; i < parts.size(); ++i) {
      if (parts[i].empty()) continue;
      const std::size_t eq = parts[i].find('=');
      std::string key = upper(trim(parts[i].substr(0, eq)));
      std::string value = eq == std::string_view::npos ? "" : std::string(trim(parts[i].substr(eq + 1)));
      if (value.size() >= 2 && value.front() == '"' && value.back() == '"') value = value.substr(1, value.size() - 2);
      k.params[key] = value;
    }
    return k;
  }

  const std::string& required(const Keyword& k, const char* param) const {
    const auto it = k.params.find(param);
    if (it == k.params.end() || it->second.empty())
      fail(k.line, "*" + k.name + " without " + param + "=");
    return it->second;
  }

  void keyword(const Keyword& k) {
    finishElementRecord();
    mode_ = Mode::Skip;
    if (k.name == "HEADING") {
      mode_ = Mode::Skip;
    } else if (k.name == "NODE") {
      const auto system = k.params.find("SYSTEM");
      if (system != k.params.end() && upper(system->second) != "R")
        fail(k.line, "*NODE, SYSTEM=" + system->second + " is not supported (rectangular coordinates only)");
      mode_ = Mode::Nodes;
      currentSet_ = k.params.count("NSET") ? std::optional(setIndex(nsets_, FileGroupKind::Vertices, required(k, "NSET"), false))
                                           : std::nullopt;
    } else if (k.name == "ELEMENT") {
      elementType_ = upper(required(k, "TYPE"));
      // C3D8, C3D8R, C3D8I, C3D8H, C3D8RH, C3D8IH: the same 8 nodes, different integration.
      const bool hex = elementType_.rfind("C3D8", 0) == 0 &&
                       elementType_.find_first_not_of("RIH", 4) == std::string::npos;
      mode_ = hex ? Mode::Hexes : Mode::OtherElements;
      if (hex && elementType_ != "C3D8") typeNotes_.insert(elementType_);
      if (!hex && !refusedLine_) refusedLine_ = k.line;
      currentSet_ = k.params.count("ELSET") ? std::optional(setIndex(elsets_, FileGroupKind::Hexes, required(k, "ELSET"), false))
                                            : std::nullopt;
    } else if (k.name == "ELSET" || k.name == "NSET") {
      const bool elements = k.name == "ELSET";
      if (k.params.count("INSTANCE"))
        fail(k.line, "*" + k.name + ", INSTANCE=... is not supported (assemblies of part instances)");
      if (!elements && k.params.count("ELSET"))
        fail(k.line, "*NSET, ELSET=... (the nodes of an element set) is not supported");
      auto& sets = elements ? elsets_ : nsets_;
      currentSet_ = setIndex(sets, elements ? FileGroupKind::Hexes : FileGroupKind::Vertices,
                             required(k, elements ? "ELSET" : "NSET"), k.params.count("INTERNAL") != 0);
      generate_ = k.params.count("GENERATE") != 0;
      mode_ = elements ? Mode::Elset : Mode::Nset;
    } else if (k.name == "SURFACE") {
      const auto type = k.params.find("TYPE");
      if (type != k.params.end() && upper(type->second) != "ELEMENT") {
        notes_.push_back("skipped *SURFACE, TYPE=" + type->second + " at line " + std::to_string(k.line) +
                         ": only element-based surfaces are read");
        return;
      }
      const std::string& name = required(k, "NAME");
      std::size_t index = surfaces_.size();
      for (std::size_t i = 0; i < surfaces_.size(); ++i)
        if (upper(surfaces_[i].name) == upper(name)) index = i;
      if (index == surfaces_.size()) {
        surfaces_.push_back({.name = name, .items = {}});
        order_.push_back({.kind = FileGroupKind::Faces, .index = index});
      }
      currentSurface_ = index;
      mode_ = Mode::Surface;
    } else {
      // There are hundreds of keywords (materials, steps, loads); none changes the mesh.
      if (std::find(skipped_.begin(), skipped_.end(), k.name) == skipped_.end()) skipped_.push_back(k.name);
    }
  }

  // Sets named again add to the first definition, as in Abaqus; names ignore case.
  std::size_t setIndex(std::vector<Set>& sets, FileGroupKind kind, const std::string& name, bool internal) {
    for (std::size_t i = 0; i < sets.size(); ++i)
      if (upper(sets[i].name) == upper(name)) {
        sets[i].internal = sets[i].internal && internal;
        return i;
      }
    sets.push_back({.name = name, .internal = internal, .items = {}});
    order_.push_back({.kind = kind, .index = sets.size() - 1});
    return sets.size() - 1;
  }

  std::optional<std::int64_t> integer(std::string_view f) const {
    std::int64_t v = 0;
    if (!f.empty() && f.front() == '+') f.remove_prefix(1);
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (ec != std::errc() || end != f.data() + f.size()) return std::nullopt;
    return v;
  }

  std::int64_t id(std::string_view f, const char* what) const {
    const auto v = integer(f);
    if (!v) fail(lineNumber_, std::string("expected ") + what + ", got " + detail::quotedToken(f));
    if (*v <= 0) fail(lineNumber_, std::string(what) + " " + std::to_string(*v) + " is not positive");
    return *v;
  }

  double coordinate(std::string_view f) const {
    double v = 0;
    std::string_view s = f;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec == std::errc::result_out_of_range && end == s.data() + s.size())
      fail(lineNumber_, "coordinate " + detail::quotedToken(f) + " is out of the range of a double");
    if (ec != std::errc() || end != s.data() + s.size())
      fail(lineNumber_, "expected a coordinate, got " + detail::quotedToken(f));
    if (!std::isfinite(v)) fail(lineNumber_, "coordinate " + detail::quotedToken(f) + " is not finite");
    return v;
  }

  void data(std::string_view line) {
    switch (mode_) {
      case Mode::None: fail(lineNumber_, "data line before any keyword: " + detail::quotedToken(line));
      case Mode::Skip: return;
      case Mode::Nodes: return node(line);
      case Mode::Hexes: return hexRecord(line);
      case Mode::OtherElements:
        // Records of other types are only counted; one that ends in a comma goes on.
        if (line.back() != ',') ++refused_[elementType_];
        return;
      case Mode::Elset:
      case Mode::Nset: return setLine(line);
      case Mode::Surface: return surfaceLine(line);
    }
  }

  void node(std::string_view line) {
    splitFields(line, fields_);
    const auto& f = fields_;
    if (f.size() != 4)
      fail(lineNumber_, "*NODE record: expected a node id and 3 coordinates, got " + std::to_string(f.size()) +
                            " fields (Hexforge reads 3D meshes)");
    const std::int64_t nodeId = id(f[0], "a node id");
    if (points_.size() == kMaxCount) fail(lineNumber_, "more nodes than Hexforge's 32-bit ids allow");
    nodeIndex_.add(nodeId, lineNumber_);
    points_.emplace_back(coordinate(f[1]), coordinate(f[2]), coordinate(f[3]));
    if (currentSet_) nsets_[*currentSet_].items.push_back({.first = nodeId, .last = nodeId, .step = 1, .line = lineNumber_});
  }

  // An element record may continue on the next line after a trailing comma.
  void hexRecord(std::string_view line) {
    if (record_.empty()) recordLine_ = lineNumber_;
    splitFields(line, fields_);
    for (std::string_view f : fields_)
      if (!f.empty()) record_.push_back(id(f, record_.empty() ? "an element id" : "a node id"));
    if (line.back() != ',' || record_.size() >= 9) finishElementRecord();
  }

  void finishElementRecord() {
    if (record_.empty()) return;
    if (record_.size() != 9)
      fail(recordLine_, "*ELEMENT, TYPE=" + elementType_ + " record: expected an element id and 8 node ids, got " +
                            std::to_string(record_.size()) + " numbers");
    if (hexNodes_.size() == kMaxCount) fail(recordLine_, "more elements than Hexforge's 32-bit ids allow");
    elementIndex_.add(record_[0], recordLine_);
    hexNodes_.push_back({});
    for (int k = 0; k < 8; ++k) hexNodes_.back()[k] = record_[k + 1];
    hexLines_.push_back(recordLine_);
    if (currentSet_)
      elsets_[*currentSet_].items.push_back({.first = record_[0], .last = record_[0], .step = 1, .line = recordLine_});
    record_.clear();
  }

  void setLine(std::string_view line) {
    auto& set = (mode_ == Mode::Elset ? elsets_ : nsets_)[*currentSet_];
    const auto f = fields(line);
    if (generate_) {
      if (f.size() < 2 || f.size() > 3)
        fail(lineNumber_, "*" + std::string(mode_ == Mode::Elset ? "ELSET" : "NSET") +
                              ", GENERATE: expected first, last[, step], got " + std::to_string(f.size()) + " fields");
      const std::int64_t first = id(f[0], "a first id"), last = id(f[1], "a last id");
      const std::int64_t step = f.size() == 3 ? id(f[2], "a step") : 1;
      if (last < first) fail(lineNumber_, "GENERATE range " + std::to_string(first) + ", " + std::to_string(last) + " runs backwards");
      set.items.push_back({.first = first, .last = last, .step = step, .line = lineNumber_});
      return;
    }
    for (std::string_view item : f) {
      if (item.empty()) continue;
      if (integer(item)) {
        const std::int64_t v = id(item, "an id");
        set.items.push_back({.first = v, .last = v, .step = 1, .line = lineNumber_});
        continue;
      }
      // A set's name stands for its members (defined earlier in the file).
      const auto& sets = mode_ == Mode::Elset ? elsets_ : nsets_;
      const Set* named = nullptr;
      for (const Set& s : sets)
        if (upper(s.name) == upper(item) && &s != &set) named = &s;
      if (!named) fail(lineNumber_, "unknown set " + detail::quotedToken(item) + " (sets must be defined before they are named)");
      const std::vector<SetItem> copy = named->items;
      set.items.insert(set.items.end(), copy.begin(), copy.end());
    }
  }

  void surfaceLine(std::string_view line) {
    const auto f = fields(line);
    if (f.size() != 2)
      fail(lineNumber_, "*SURFACE record: expected an element set or element and a face label (S1 to S6), got " +
                            detail::quotedToken(line));
    const std::string label = upper(f[1]);
    if (label.size() != 2 || label[0] != 'S' || label[1] < '1' || label[1] > '6')
      fail(lineNumber_, "*SURFACE record: face label " + detail::quotedToken(f[1]) + " is not S1 to S6 (hexahedron faces)");
    SurfaceItem item{.elset = std::nullopt, .element = 0, .face = label[1] - '1', .line = lineNumber_};
    if (integer(f[0])) {
      item.element = id(f[0], "an element id");
    } else {
      for (std::size_t i = 0; i < elsets_.size(); ++i)
        if (upper(elsets_[i].name) == upper(f[0])) item.elset = i;
      if (!item.elset) fail(lineNumber_, "*SURFACE record: unknown element set " + detail::quotedToken(f[0]));
    }
    surfaces_[currentSurface_].items.push_back(item);
  }

  // ---- the result -------------------------------------------------------------------------

  std::uint32_t nodeOf(std::int64_t nodeId, std::size_t line) const {
    const std::uint32_t index = nodeIndex_.find(nodeId);
    if (index == kNoIndex) fail(line, "node " + std::to_string(nodeId) + " is not defined");
    return index;
  }

  // A set's members as indices; every id must be defined, and a GENERATE range may not
  // span more ids than the file defines (so no range allocates beyond the file's size).
  std::vector<std::uint32_t> resolve(const Set& set, const IdIndex& index, const char* what) const {
    std::vector<std::uint32_t> out;
    for (const SetItem& item : set.items) {
      const std::uint64_t n = std::uint64_t(item.last - item.first) / std::uint64_t(item.step) + 1;
      if (n > index.size())
        fail(item.line, "set " + detail::quotedToken(set.name) + ": GENERATE range " + std::to_string(item.first) + ", " +
                            std::to_string(item.last) + " spans " + std::to_string(n) + " ids, more than the " +
                            std::to_string(index.size()) + " " + what + "s the file defines");
      for (std::int64_t v = item.first;; v += item.step) {
        const std::uint32_t found = index.find(v);
        if (found == kNoIndex)
          fail(item.line, "set " + detail::quotedToken(set.name) + ": " + what + " " + std::to_string(v) + " is not defined");
        out.push_back(found);
        if (item.last - v < item.step) break;
      }
    }
    detail::normalizeMembers(out);
    return out;
  }

  GroupedSoup assemble() {
    if (!refused_.empty()) {
      std::string list;
      for (const auto& [type, n] : refused_)
        list += (list.empty() ? "" : ", ") + std::to_string(n) + (n == 1 ? " element" : " elements") + " of type " + type;
      fail(refusedLine_.value_or(0), list + ": Hexforge imports hexahedral meshes only");
    }
    nodeIndex_.build([&](std::size_t line, std::int64_t id) { fail(line, "node " + std::to_string(id) + " is defined twice"); });
    elementIndex_.build(
        [&](std::size_t line, std::int64_t id) { fail(line, "element " + std::to_string(id) + " is defined twice"); });
    GroupedSoup out;
    out.soup.points = std::move(points_);
    out.soup.hexes.reserve(hexNodes_.size());
    for (std::size_t h = 0; h < hexNodes_.size(); ++h) {
      kernel::HexVertices hv;
      for (int k = 0; k < 8; ++k) {
        hv[k] = nodeOf(hexNodes_[h][k], hexLines_[h]);
        for (int j = 0; j < k; ++j)
          if (hv[j] == hv[k])
            fail(hexLines_[h], "element " + std::to_string(h + 1) + " in file order: node " +
                                   std::to_string(hexNodes_[h][k]) + " appears twice");
      }
      out.soup.hexes.push_back(hv);
    }
    for (const GroupRef& ref : order_) {
      switch (ref.kind) {
        case FileGroupKind::Hexes: {
          const Set& s = elsets_[ref.index];
          if (s.internal) break;  // a surface's helper, not a group of its own
          out.groups.push_back({.name = s.name, .kind = FileGroupKind::Hexes, .members = resolve(s, elementIndex_, "element"), .fileId = 0});
          break;
        }
        case FileGroupKind::Vertices: {
          const Set& s = nsets_[ref.index];
          out.groups.push_back({.name = s.name, .kind = FileGroupKind::Vertices, .members = resolve(s, nodeIndex_, "node"), .fileId = 0});
          break;
        }
        case FileGroupKind::Faces: {
          const Surface& s = surfaces_[ref.index];
          std::vector<std::uint32_t> members;
          for (const SurfaceItem& item : s.items) {
            if (item.elset) {
              for (std::uint32_t h : resolve(elsets_[*item.elset], elementIndex_, "element"))
                members.push_back(h * 6 + std::uint32_t(item.face));
            } else {
              const std::uint32_t h = elementIndex_.find(item.element);
              if (h == kNoIndex)
                fail(item.line, "*SURFACE " + detail::quotedToken(s.name) + ": element " + std::to_string(item.element) + " is not defined");
              members.push_back(h * 6 + std::uint32_t(item.face));
            }
          }
          detail::normalizeMembers(members);
          out.groups.push_back({.name = s.name, .kind = FileGroupKind::Faces, .members = std::move(members), .fileId = 0});
          break;
        }
      }
    }
    if (!skipped_.empty()) {
      std::string list;
      for (const auto& k : skipped_) list += (list.empty() ? "*" : ", *") + k;
      notes_.push_back("skipped keywords Hexforge does not read: " + list);
    }
    for (const auto& t : typeNotes_) notes_.push_back("element type " + t + " read as C3D8 (its integration is not kept)");
    out.notes = std::move(notes_);
    return out;
  }

  enum class Mode { None, Skip, Nodes, Hexes, OtherElements, Elset, Nset, Surface };

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  std::string_view line_;
  std::size_t lineNumber_ = 0;

  Mode mode_ = Mode::None;
  std::optional<std::size_t> currentSet_;
  std::size_t currentSurface_ = 0;
  bool generate_ = false;
  std::string elementType_;
  std::vector<std::int64_t> record_;
  std::size_t recordLine_ = 0;

  std::vector<kernel::Vec3> points_;
  IdIndex nodeIndex_;
  std::vector<std::array<std::int64_t, 8>> hexNodes_;
  std::vector<std::size_t> hexLines_;
  IdIndex elementIndex_;
  std::vector<std::string_view> fields_;  // the current record's, reused
  std::vector<Set> elsets_, nsets_;
  std::vector<Surface> surfaces_;
  std::vector<GroupRef> order_;

  std::map<std::string, std::uint64_t> refused_;  // element type -> records
  std::optional<std::size_t> refusedLine_;
  std::set<std::string> typeNotes_;
  std::vector<std::string> skipped_;
  std::vector<std::string> notes_;
};

}  // namespace

GroupedSoup parseAbaqus(std::string_view text, const std::string& sourceName) { return Parser(text, sourceName).run(); }

GroupedSoup readAbaqus(const std::filesystem::path& path) {
  return parseAbaqus(detail::readWholeFile(path, ".inp"), path.string());
}

}  // namespace hexforge::storage
