// Binary STL, read by hand instead of through OpenMesh: OpenMesh 9.0 neither checks the
// declared triangle count against the file size (a truncated file reads past its end) nor
// is fast enough (measured on the 1M-triangle file of targets.load_stl_binary: 4.2 s, its
// std::map of merged corners dominating, against the 0.5 s target; this file: see
// docs/targets.md). Corners are merged into points exactly as OpenMesh would merge them
// (equal floats, so 0 and -0 are one point), numbered in order of first appearance, so the
// result is the same on every run and machine.

#include <bit>
#include <cmath>
#include <cstring>

#include "hexforge/kernel/huge_pages.hpp"
#include "target_stl_binary.hpp"

namespace hexforge::storage::detail {

namespace {

constexpr std::size_t kHeaderBytes = 84;  // 80 bytes of text, then the 32-bit triangle count
constexpr std::size_t kTriangleBytes = 50;  // normal, three corners (12 floats), 2 attribute bytes

std::uint32_t loadU32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap32(v);
  return v;
}

// Open addressing over the corners' bit patterns (with -0 made +0): 12 bytes a key, kept in
// the slot with its point index so that a lookup costs one cache miss, and no allocation
// per corner, which is what makes a million triangles fast.
class PointIndex {
 public:
  using Key = std::array<std::uint32_t, 3>;

  explicit PointIndex(std::size_t expected) { resize(expected * 2); }

  // The index of the point with these coordinates, adding it (to `keys`, in order of first
  // appearance) when new.
  std::uint32_t find(const Key& key, std::vector<Key>& keys) {
    for (std::size_t i = hash(key) & mask_;; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.index == kEmpty) {
        if (keys.size() * 2 >= slots_.size()) {
          grow();
          return find(key, keys);
        }
        s = {key, std::uint32_t(keys.size())};
        keys.push_back(key);
        return s.index;
      }
      if (s.key == key) return s.index;
    }
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  struct Slot {
    Key key;
    std::uint32_t index = kEmpty;
  };

  static std::uint64_t hash(const Key& k) {
    std::uint64_t h = (std::uint64_t(k[0]) * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(k[1]) * 0xC2B2AE3D27D4EB4Full) ^
                      (std::uint64_t(k[2]) * 0x165667B19E3779F9ull);
    return h ^ (h >> 29);
  }
  void resize(std::size_t atLeast) {
    std::size_t capacity = 16;
    while (capacity < atLeast) capacity <<= 1;
    slots_.clear();
    slots_.reserve(capacity);
    kernel::adviseHugePages(slots_.data(), capacity * sizeof(Slot));
    slots_.assign(capacity, Slot{});
    mask_ = capacity - 1;
  }
  void grow() {
    std::vector<Slot> old = std::move(slots_);
    resize(old.size() * 2);
    for (const Slot& s : old) {
      if (s.index == kEmpty) continue;
      std::size_t i = hash(s.key) & mask_;
      while (slots_[i].index != kEmpty) i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
};

}  // namespace

bool looksLikeBinaryStl(std::string_view bytes) {
  return bytes.size() >= kHeaderBytes &&
         kHeaderBytes + std::uint64_t(loadU32(bytes.data() + 80)) * kTriangleBytes == bytes.size();
}

BinaryStl readBinaryStl(std::string_view bytes, const std::string& source) {
  auto fail = [&](std::size_t at, std::string problem) {
    throw FileError(source, 0, "byte " + std::to_string(at) + ": " + std::move(problem));
  };
  if (bytes.size() < kHeaderBytes) fail(bytes.size(), "file ends inside the 84-byte binary STL header");
  const std::uint32_t n = loadU32(bytes.data() + 80);
  const std::uint64_t want = kHeaderBytes + std::uint64_t(n) * kTriangleBytes;
  if (want != bytes.size())
    fail(80, "binary STL declares " + std::to_string(n) + " triangles, which take " + std::to_string(want) +
                 " bytes, but the file has " + std::to_string(bytes.size()));
  if (n == 0) fail(80, "binary STL without triangles");
  BinaryStl out;
  std::vector<std::array<std::uint32_t, 3>> keys;
  // A closed surface has about half as many points as triangles. The arrays are large
  // and written once: huge pages spare most of their first-touch page faults.
  keys.reserve(std::size_t(n) / 2 + 3);
  kernel::adviseHugePages(keys.data(), keys.capacity() * sizeof(keys[0]));
  PointIndex index(std::size_t(n) / 2 + 3);
  out.triangles.reserve(n);
  kernel::adviseHugePages(out.triangles.data(), out.triangles.capacity() * sizeof(out.triangles[0]));
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* record = bytes.data() + kHeaderBytes + std::size_t(t) * kTriangleBytes;
    std::array<std::uint32_t, 3> corners;
    for (int k = 0; k < 3; ++k) {
      std::array<std::uint32_t, 3> key;
      for (int c = 0; c < 3; ++c) {
        const char* at = record + 12 + 12 * k + 4 * c;
        std::uint32_t bits = loadU32(at);
        if ((bits & 0x7F800000u) == 0x7F800000u)  // exponent all ones: inf or NaN
          fail(std::size_t(at - bytes.data()), "triangle " + std::to_string(t + 1) + " has a non-finite coordinate");
        if (bits == 0x80000000u) bits = 0;  // -0 is the point 0
        key[c] = bits;
      }
      corners[k] = index.find(key, keys);
    }
    // OpenMesh drops a triangle with two coincident corners; so do we, and count it.
    if (corners[0] == corners[1] || corners[1] == corners[2] || corners[0] == corners[2]) {
      ++out.droppedTriangles;
      continue;
    }
    out.triangles.push_back(corners);
  }
  out.points.reserve(keys.size());
  kernel::adviseHugePages(out.points.data(), out.points.capacity() * sizeof(out.points[0]));
  for (const auto& key : keys) {
    float xyz[3];
    std::memcpy(xyz, key.data(), sizeof xyz);
    out.points.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  out.mergedCorners = std::size_t(n) * 3 - keys.size();
  return out;
}

}  // namespace hexforge::storage::detail
