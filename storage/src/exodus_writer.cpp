// Exodus II writer. Exodus needs every element in exactly one block, so hex groups must be
// disjoint; the hexes in none go into a block "unassigned" that readExodus turns back into
// no group.

#include <exodusII.h>
#include <exodusII_int.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "exodus_common.hpp"
#include "hexforge/storage/atomic_write.hpp"
#include "hexforge/storage/exodus.hpp"
#include "written_groups.hpp"

namespace hexforge::storage {

namespace {

// NetCDF's limit for the name dimension; Exodus names are stored in it with a terminator.
constexpr std::size_t kMaxExodusName = 255;

struct Block {
  std::string name;
  std::int64_t id = 0;
  std::vector<std::uint32_t> hexes;  // indices into soup.hexes, ascending
};

// The blocks in output order: one per hex group, then "unassigned" if any hex is in none.
std::vector<Block> blocksOf(const GroupedSoup& mesh, const std::vector<std::int64_t>& ids, const std::string& file) {
  const auto blockOf = detail::hexBlockOf(mesh, file, "Exodus");
  std::vector<Block> blocks;
  std::vector<std::size_t> blockOfGroup(mesh.groups.size(), 0);
  std::int64_t maxId = 0;
  for (std::size_t g = 0; g < mesh.groups.size(); ++g)
    if (mesh.groups[g].kind == FileGroupKind::Hexes) {
      blockOfGroup[g] = blocks.size();
      blocks.push_back({.name = mesh.groups[g].name, .id = ids[g], .hexes = {}});
      maxId = std::max(maxId, ids[g]);
    }
  Block unassigned{.name = "unassigned", .id = maxId + 1, .hexes = {}};
  for (std::uint32_t h = 0; h < blockOf.size(); ++h) {
    if (blockOf[h] < 0)
      unassigned.hexes.push_back(h);
    else
      blocks[blockOfGroup[static_cast<std::size_t>(blockOf[h])]].hexes.push_back(h);
  }
  if (!unassigned.hexes.empty()) blocks.push_back(std::move(unassigned));
  return blocks;
}

class Writer {
 public:
  Writer(const GroupedSoup& mesh, std::string file) : mesh_(mesh), file_(std::move(file)) {}

  void write(const std::filesystem::path& temporary) {
    const auto ids = detail::writtenGroupIds(mesh_);
    const auto blocks = blocksOf(mesh_, ids, file_);
    if (mesh_.soup.points.size() > std::numeric_limits<int>::max() ||
        mesh_.soup.hexes.size() > std::numeric_limits<int>::max() / 8)
      fail("too large for Exodus's 32-bit connectivity");
    // The library is used with 32-bit ids (ex_create without EX_IDS_INT64_DB).
    for (std::size_t g = 0; g < mesh_.groups.size(); ++g)
      if (ids[g] < 1 || ids[g] >= std::numeric_limits<int>::max())
        fail("group '" + mesh_.groups[g].name + "' has number " + std::to_string(ids[g]) +
             "; Exodus ids are written from 1 to 2^31-2");
    std::size_t longest = 32;
    for (const auto& g : mesh_.groups) longest = std::max(longest, g.name.size());
    if (longest > kMaxExodusName) fail("a group name is longer than Exodus allows (" + std::to_string(kMaxExodusName) + " bytes)");

    int compWordSize = 8, ioWordSize = 8;
    // The name dimension is fixed when the file is created, from this global.
    const int defaultNameLength = ex_default_max_name_length;
    ex_default_max_name_length = static_cast<int>(longest);
    exo_ = ex_create(temporary.c_str(), EX_CLOBBER, &compWordSize, &ioWordSize);
    ex_default_max_name_length = defaultNameLength;
    if (exo_ < 0) fail("cannot create", true);

    std::size_t sideSets = 0, nodeSets = 0;
    for (const auto& g : mesh_.groups) {
      sideSets += g.kind == FileGroupKind::Faces;
      nodeSets += g.kind == FileGroupKind::Vertices;
    }
    check(ex_put_init(exo_, "Hexforge hexahedral mesh", 3, static_cast<std::int64_t>(mesh_.soup.points.size()),
                      static_cast<std::int64_t>(mesh_.soup.hexes.size()), static_cast<std::int64_t>(blocks.size()),
                      static_cast<std::int64_t>(nodeSets), static_cast<std::int64_t>(sideSets)),
          "header");
    coordinates();
    std::vector<int> elementNumber(mesh_.soup.hexes.size(), 0);  // 1-based, output order
    int next = 1;
    for (const auto& b : blocks) {
      check(ex_put_block(exo_, EX_ELEM_BLOCK, b.id, "HEX8", static_cast<std::int64_t>(b.hexes.size()), 8, 0, 0, 0),
            "element block '" + b.name + "'");
      std::vector<int> conn;
      conn.reserve(8 * b.hexes.size());
      for (std::uint32_t h : b.hexes) {
        elementNumber[h] = next++;
        for (std::uint32_t v : mesh_.soup.hexes[h]) conn.push_back(static_cast<int>(v) + 1);
      }
      if (!b.hexes.empty()) check(ex_put_conn(exo_, EX_ELEM_BLOCK, b.id, conn.data(), nullptr, nullptr), "connectivity of '" + b.name + "'");
    }
    std::vector<std::string> names;
    for (const auto& b : blocks) names.push_back(b.name);
    putNames(EX_ELEM_BLOCK, names);
    sets(ids, elementNumber);
    const int rc = ex_close(exo_);
    exo_ = -1;
    check(rc, "close");
  }

  ~Writer() {
    if (exo_ >= 0) ex_close(exo_);
  }

 private:
  [[noreturn]] void fail(const std::string& what, bool withLibraryError = false) const {
    throw FileError(file_, 0, withLibraryError ? what + ": " + detail::exodusError() : what);
  }
  void check(int rc, const std::string& what) const {
    if (rc < 0) fail("cannot write the " + what, true);
  }

  void coordinates() {
    const std::size_t n = mesh_.soup.points.size();
    std::vector<double> x(n), y(n), z(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = mesh_.soup.points[i].x();
      y[i] = mesh_.soup.points[i].y();
      z[i] = mesh_.soup.points[i].z();
    }
    if (n) check(ex_put_coord(exo_, x.data(), y.data(), z.data()), "coordinates");
    char xName[] = "x", yName[] = "y", zName[] = "z";
    char* coordNames[] = {xName, yName, zName};
    check(ex_put_coord_names(exo_, coordNames), "coordinate names");
  }

  void putNames(ex_entity_type type, const std::vector<std::string>& names) {
    if (names.empty()) return;
    std::vector<char*> pointers;
    for (const auto& s : names) pointers.push_back(const_cast<char*>(s.c_str()));
    check(ex_put_names(exo_, type, pointers.data()), "names");
  }

  // Side sets and node sets in group order, under the groups' written ids.
  void sets(const std::vector<std::int64_t>& ids, const std::vector<int>& elementNumber) {
    std::vector<std::string> sideNames, nodeNames;
    for (std::size_t g = 0; g < mesh_.groups.size(); ++g) {
      const FileGroup& group = mesh_.groups[g];
      if (group.kind == FileGroupKind::Hexes) continue;
      const ex_entity_type type = group.kind == FileGroupKind::Faces ? EX_SIDE_SET : EX_NODE_SET;
      check(ex_put_set_param(exo_, type, ids[g], static_cast<std::int64_t>(group.members.size()), 0),
            "set '" + group.name + "'");
      std::vector<int> entries, extra;
      entries.reserve(group.members.size());
      if (type == EX_SIDE_SET) {
        // In element order (the output's, not the hexes'), as the file numbers them.
        std::vector<std::pair<int, int>> sides;
        for (std::uint32_t m : group.members) sides.emplace_back(elementNumber[m / 6], detail::kFaceSide[m % 6]);
        std::sort(sides.begin(), sides.end());
        for (auto [element, side] : sides) {
          entries.push_back(element);
          extra.push_back(side);
        }
      } else {
        for (std::uint32_t m : group.members) entries.push_back(static_cast<int>(m) + 1);
      }
      if (!entries.empty())
        check(ex_put_set(exo_, type, ids[g], entries.data(), type == EX_SIDE_SET ? extra.data() : nullptr),
              "set '" + group.name + "'");
      (type == EX_SIDE_SET ? sideNames : nodeNames).push_back(group.name);
    }
    putNames(EX_SIDE_SET, sideNames);
    putNames(EX_NODE_SET, nodeNames);
  }

  const GroupedSoup& mesh_;
  std::string file_;
  int exo_ = -1;
};

}  // namespace

void writeExodus(const std::filesystem::path& path, const GroupedSoup& mesh) {
  detail::checkGroups(mesh, "Exodus export");
  const std::lock_guard lock(detail::exodusMutex());
  // Errors are reported through exceptions; the library's own printing would only repeat them.
  ex_opts(EX_DEFAULT);
  writeFileAtomicallyWith(path, [&](const std::filesystem::path& temporary) { Writer(mesh, path.string()).write(temporary); });
}

}  // namespace hexforge::storage
