// Exodus II reader. The file is untrusted: every count the header declares is bounded by
// the file's size before anything is allocated from it, and every index is range-checked.

#include <exodusII.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "exodus_common.hpp"
#include "hexforge/storage/exodus.hpp"

namespace hexforge::storage {

namespace {

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::toupper(c)); });
  return s;
}

class Reader {
 public:
  explicit Reader(const std::filesystem::path& path) : path_(path), file_(path.string()) {}

  ~Reader() {
    if (exo_ >= 0) ex_close(exo_);
  }

  GroupedSoup run() {
    std::error_code ec;
    if (std::filesystem::is_directory(path_, ec)) fail("is a directory, not an Exodus file");
    const auto size = std::filesystem::file_size(path_, ec);
    if (ec) fail("cannot open: " + ec.message());
    fileSize_ = size;
    // NetCDF-4 files are HDF5 and may be compressed (deflate packs up to ~1000:1), classic
    // NetCDF stores every value; declared counts are bounded accordingly.
    if (std::ifstream in(path_, std::ios::binary); in) {
      char magic[4] = {};
      in.read(magic, 4);
      if (std::string_view(magic, 4) == "\x89HDF") compression_ = 1024;
    }
    int compWordSize = 8, ioWordSize = 0;
    float version = 0;
    exo_ = ex_open(path_.c_str(), EX_READ, &compWordSize, &ioWordSize, &version);
    if (exo_ < 0) fail("cannot open as Exodus II (NetCDF): " + detail::exodusError());
    // Names may be longer than the default 32 the library would cut them to.
    const auto nameLength = ex_inquire_int(exo_, EX_INQ_DB_MAX_USED_NAME_LENGTH);
    nameLength_ = static_cast<int>(std::clamp<std::int64_t>(nameLength, 32, 255));
    ex_set_max_name_length(exo_, nameLength_);

    ex_init_params init{};
    check(ex_get_init_ext(exo_, &init), "the header");
    if (init.num_dim != 3)
      fail("has " + std::to_string(init.num_dim) + " dimensions; Hexforge reads 3-dimensional meshes");
    bound(init.num_nodes, 3 * 4, "nodes");
    bound(init.num_elem, 8 * 4, "elements");
    bound(init.num_elem_blk, 4, "element blocks");
    bound(init.num_side_sets, 4, "side sets");
    bound(init.num_node_sets, 4, "node sets");
    coordinates(init.num_nodes);
    blocks(init.num_elem_blk, init.num_elem);
    sideSets(init.num_side_sets);
    nodeSets(init.num_node_sets);
    if (init.num_elem_sets > 0)
      out_.notes.push_back("skipped element sets (" + std::to_string(init.num_elem_sets) +
                           "): Hexforge reads element blocks, side sets and node sets");
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const { throw FileError(file_, 0, problem); }
  void check(int rc, const std::string& what) const {
    if (rc < 0) fail("cannot read " + what + ": " + detail::exodusError());
  }

  // A declared count is untrusted: each entry takes at least `bytes` bytes of the file.
  void bound(std::int64_t n, std::uint64_t bytes, const char* what) const {
    if (n < 0) fail("declares a negative number of " + std::string(what));
    if (static_cast<std::uint64_t>(n) > std::numeric_limits<std::uint32_t>::max() ||
        static_cast<std::uint64_t>(n) > fileSize_ * compression_ / bytes + 1)
      fail("declares " + std::to_string(n) + " " + what + ", more than its " + std::to_string(fileSize_) +
           " bytes can hold");
  }

  std::string nameOf(ex_entity_type type, std::int64_t id, const char* fallback) {
    std::vector<char> buffer(static_cast<std::size_t>(nameLength_) + 1, '\0');
    if (ex_get_name(exo_, type, id, buffer.data()) < 0) buffer.assign(buffer.size(), '\0');
    std::string name(buffer.data());
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
    return name.empty() ? std::string(fallback) + " " + std::to_string(id) : name;
  }

  std::vector<int> ids(ex_entity_type type, std::int64_t count, const char* what) {
    std::vector<int> list(static_cast<std::size_t>(count));
    if (count) check(ex_get_ids(exo_, type, list.data()), std::string("the ") + what + " ids");
    return list;
  }

  void coordinates(std::int64_t n) {
    std::vector<double> x(static_cast<std::size_t>(n)), y(x.size()), z(x.size());
    if (n) check(ex_get_coord(exo_, x.data(), y.data(), z.data()), "the coordinates");
    out_.soup.points.reserve(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i]))
        fail("node " + std::to_string(i + 1) + " has a coordinate that is not finite");
      out_.soup.points.emplace_back(x[i], y[i], z[i]);
    }
  }

  void blocks(std::int64_t count, std::int64_t elements) {
    const auto blockIds = ids(EX_ELEM_BLOCK, count, "element block");
    std::int64_t seen = 0;
    for (std::size_t b = 0; b < blockIds.size(); ++b) {
      const int id = blockIds[b];
      const std::string name = nameOf(EX_ELEM_BLOCK, id, "block");
      char type[MAX_STR_LENGTH + 1] = {};
      int entries = 0, nodesPer = 0, edgesPer = 0, facesPer = 0, attributes = 0;
      check(ex_get_block(exo_, EX_ELEM_BLOCK, id, type, &entries, &nodesPer, &edgesPer, &facesPer, &attributes),
            "element block " + std::to_string(id));
      const std::string kind = upper(type);
      const std::string which = "element block " + std::to_string(id) + " ('" + name + "')";
      if (entries < 0 || seen + entries > elements)
        fail(which + " has " + std::to_string(entries) + " elements, more than the file's " + std::to_string(elements));
      if (entries > 0 && !((kind == "HEX8" || kind == "HEX" || kind == "HEXAHEDRON") && nodesPer == 8))
        fail(which + " has " + std::to_string(entries) + " " + (kind.empty() ? std::string("untyped") : kind) +
             " elements with " + std::to_string(nodesPer) + " nodes; Hexforge reads hexahedra (HEX8) only");
      std::vector<int> conn(8 * static_cast<std::size_t>(entries));
      if (entries) check(ex_get_conn(exo_, EX_ELEM_BLOCK, id, conn.data(), nullptr, nullptr), "the connectivity of " + which);
      FileGroup group{.name = name, .kind = FileGroupKind::Hexes, .fileId = id};
      const auto nodes = out_.soup.points.size();
      for (int e = 0; e < entries; ++e) {
        kernel::HexVertices hex;
        for (int c = 0; c < 8; ++c) {
          const int v = conn[8 * static_cast<std::size_t>(e) + c];
          if (v < 1 || static_cast<std::size_t>(v) > nodes)
            fail(which + " element " + std::to_string(e + 1) + ": node " + std::to_string(v) + " out of range 1.." +
                 std::to_string(nodes));
          hex[c] = static_cast<std::uint32_t>(v - 1);
          for (int k = 0; k < c; ++k)
            if (hex[k] == hex[c])
              fail(which + " element " + std::to_string(e + 1) + ": node " + std::to_string(v) +
                   " appears twice (corners " + std::to_string(k + 1) + " and " + std::to_string(c + 1) + ")");
        }
        group.members.push_back(static_cast<std::uint32_t>(out_.soup.hexes.size()));
        out_.soup.hexes.push_back(hex);
      }
      seen += entries;
      if (name == "unassigned")
        out_.notes.push_back("element block 'unassigned' (" + std::to_string(entries) + " hexes): hexes in no group");
      else
        out_.groups.push_back(std::move(group));
    }
    if (seen != elements)
      fail("declares " + std::to_string(elements) + " elements but its blocks hold " + std::to_string(seen));
  }

  // Entries and (for side sets) sides of set `id`, bounded like every other count.
  void readSet(ex_entity_type type, int id, const std::string& which, std::vector<int>& entries, std::vector<int>& extra) {
    int count = 0, factors = 0;
    check(ex_get_set_param(exo_, type, id, &count, &factors), which);
    bound(count, 4, "set entries");
    entries.assign(static_cast<std::size_t>(count), 0);
    extra.assign(type == EX_SIDE_SET ? entries.size() : 0, 0);
    if (count) check(ex_get_set(exo_, type, id, entries.data(), extra.empty() ? nullptr : extra.data()), which);
  }

  void sideSets(std::int64_t count) {
    for (int id : ids(EX_SIDE_SET, count, "side set")) {
      const std::string name = nameOf(EX_SIDE_SET, id, "side set");
      const std::string which = "side set " + std::to_string(id) + " ('" + name + "')";
      std::vector<int> elements, sides;
      readSet(EX_SIDE_SET, id, which, elements, sides);
      FileGroup group{.name = name, .kind = FileGroupKind::Faces, .fileId = id};
      for (std::size_t i = 0; i < elements.size(); ++i) {
        if (elements[i] < 1 || static_cast<std::size_t>(elements[i]) > out_.soup.hexes.size())
          fail(which + " entry " + std::to_string(i + 1) + ": element " + std::to_string(elements[i]) +
               " out of range 1.." + std::to_string(out_.soup.hexes.size()));
        if (sides[i] < 1 || sides[i] > 6)
          fail(which + " entry " + std::to_string(i + 1) + ": side " + std::to_string(sides[i]) +
               " out of range 1..6 (HEX8)");
        group.members.push_back(static_cast<std::uint32_t>(elements[i] - 1) * 6 +
                                static_cast<std::uint32_t>(detail::kSideFace[sides[i] - 1]));
      }
      finish(group);
    }
  }

  void nodeSets(std::int64_t count) {
    for (int id : ids(EX_NODE_SET, count, "node set")) {
      const std::string name = nameOf(EX_NODE_SET, id, "node set");
      const std::string which = "node set " + std::to_string(id) + " ('" + name + "')";
      std::vector<int> nodes, unused;
      readSet(EX_NODE_SET, id, which, nodes, unused);
      FileGroup group{.name = name, .kind = FileGroupKind::Vertices, .fileId = id};
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (nodes[i] < 1 || static_cast<std::size_t>(nodes[i]) > out_.soup.points.size())
          fail(which + " entry " + std::to_string(i + 1) + ": node " + std::to_string(nodes[i]) + " out of range 1.." +
               std::to_string(out_.soup.points.size()));
        group.members.push_back(static_cast<std::uint32_t>(nodes[i] - 1));
      }
      finish(group);
    }
  }

  // Sets may list an entry twice or in any order; groups are sorted and unique.
  void finish(FileGroup& group) {
    std::sort(group.members.begin(), group.members.end());
    group.members.erase(std::unique(group.members.begin(), group.members.end()), group.members.end());
    out_.groups.push_back(std::move(group));
  }

  std::filesystem::path path_;
  std::string file_;
  std::uint64_t fileSize_ = 0;
  std::uint64_t compression_ = 1;
  int exo_ = -1;
  int nameLength_ = 32;
  GroupedSoup out_;
};

}  // namespace

GroupedSoup readExodus(const std::filesystem::path& path) {
  const std::lock_guard lock(detail::exodusMutex());
  ex_opts(EX_DEFAULT);
  return Reader(path).run();
}

}  // namespace hexforge::storage
