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

// Open addressing over the corners' bit patterns (with -0 made +0): 12 bytes a key, no
// allocation per corner, which is what makes a million triangles fast.
class PointIndex {
 public:
  explicit PointIndex(std::size_t expected) {
    std::size_t capacity = 16;
    while (capacity < expected * 2) capacity <<= 1;
    slots_.assign(capacity, kEmpty);
    mask_ = capacity - 1;
  }

  // The index of the point with these coordinates, adding it when new.
  std::uint32_t find(const std::array<std::uint32_t, 3>& key, std::vector<std::array<std::uint32_t, 3>>& keys) {
    std::uint64_t h = (std::uint64_t(key[0]) * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(key[1]) * 0xC2B2AE3D27D4EB4Full) ^
                      (std::uint64_t(key[2]) * 0x165667B19E3779F9ull);
    h ^= h >> 29;
    for (std::size_t i = h & mask_;; i = (i + 1) & mask_) {
      if (slots_[i] == kEmpty) {
        if (keys.size() * 2 >= slots_.size()) return grow(key, keys);
        slots_[i] = std::uint32_t(keys.size());
        keys.push_back(key);
        return slots_[i];
      }
      if (keys[slots_[i]] == key) return slots_[i];
    }
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  std::uint32_t grow(const std::array<std::uint32_t, 3>& key, std::vector<std::array<std::uint32_t, 3>>& keys) {
    PointIndex bigger(slots_.size());
    std::vector<std::array<std::uint32_t, 3>> rehashed;
    rehashed.reserve(keys.size() + 1);
    for (const auto& k : keys) bigger.find(k, rehashed);
    *this = std::move(bigger);
    return find(key, keys);
  }
  std::vector<std::uint32_t> slots_;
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
  keys.reserve(std::size_t(n) / 2 + 3);
  PointIndex index(std::size_t(n) / 2 + 3);
  out.triangles.reserve(n);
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
  for (const auto& key : keys) {
    float xyz[3];
    std::memcpy(xyz, key.data(), sizeof xyz);
    out.points.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  out.mergedCorners = std::size_t(n) * 3 - keys.size();
  return out;
}

}  // namespace hexforge::storage::detail
