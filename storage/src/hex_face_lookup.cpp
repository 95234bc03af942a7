#include "hex_face_lookup.hpp"

#include <algorithm>

#include "hexforge/kernel/hex_tables.hpp"

namespace hexforge::storage::detail {

namespace {

std::array<std::uint32_t, 4> sorted(std::array<std::uint32_t, 4> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// True when `b` is `a` rotated (the same winding), not reflected.
bool sameWinding(const std::array<std::uint32_t, 4>& a, const std::array<std::uint32_t, 4>& b) {
  for (int shift = 0; shift < 4; ++shift) {
    bool all = true;
    for (int i = 0; i < 4 && all; ++i) all = a[i] == b[(i + shift) % 4];
    if (all) return true;
  }
  return false;
}

}  // namespace

HexFaceLookup::HexFaceLookup(const kernel::HexSoup& soup) : soup_(soup) {
  entries_.reserve(soup.hexes.size() * 6);
  for (std::uint32_t h = 0; h < soup.hexes.size(); ++h)
    for (int f = 0; f < 6; ++f) {
      std::array<std::uint32_t, 4> key;
      for (int i = 0; i < 4; ++i) key[i] = soup.hexes[h][kernel::hex::kFaceCorners[f][i]];
      entries_.push_back({.key = sorted(key), .face = h * 6 + std::uint32_t(f)});
    }
  std::sort(entries_.begin(), entries_.end(),
            [](const Entry& a, const Entry& b) { return a.key != b.key ? a.key < b.key : a.face < b.face; });
}

std::optional<std::uint32_t> HexFaceLookup::find(const std::array<std::uint32_t, 4>& quad) const {
  const auto key = sorted(quad);
  auto it = std::lower_bound(entries_.begin(), entries_.end(), key,
                             [](const Entry& e, const std::array<std::uint32_t, 4>& k) { return e.key < k; });
  if (it == entries_.end() || it->key != key) return std::nullopt;
  const std::uint32_t first = it->face;
  for (; it != entries_.end() && it->key == key; ++it) {
    std::array<std::uint32_t, 4> corners;
    for (int i = 0; i < 4; ++i) corners[i] = soup_.hexes[it->face / 6][kernel::hex::kFaceCorners[it->face % 6][i]];
    if (sameWinding(corners, quad)) return it->face;
  }
  return first;
}

}  // namespace hexforge::storage::detail
