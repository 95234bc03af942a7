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

HexFaceLookup::HexFaceLookup(const kernel::HexSoup& soup) : soup_(soup), start_(soup.points.size() + 1, 0) {
  for (const auto& hex : soup.hexes)
    for (std::uint32_t v : hex) ++start_[v + 1];
  for (std::size_t v = 1; v < start_.size(); ++v) start_[v] += start_[v - 1];
  hexes_.resize(start_.back());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::uint32_t h = 0; h < soup.hexes.size(); ++h)
    for (std::uint32_t v : soup.hexes[h]) hexes_[fill[v]++] = h;  // ascending per vertex
}

std::optional<std::uint32_t> HexFaceLookup::find(const std::array<std::uint32_t, 4>& quad) const {
  const auto key = sorted(quad);
  if (key[3] + 1 >= start_.size()) return std::nullopt;
  std::optional<std::uint32_t> first;
  for (std::uint32_t i = start_[key[0]]; i < start_[key[0] + 1]; ++i) {
    const std::uint32_t h = hexes_[i];
    if (i > start_[key[0]] && hexes_[i - 1] == h) continue;  // a vertex listed twice in a bad hex
    for (std::uint32_t f = 0; f < 6; ++f) {
      std::array<std::uint32_t, 4> corners;
      for (int c = 0; c < 4; ++c) corners[c] = soup_.hexes[h][kernel::hex::kFaceCorners[f][c]];
      if (sorted(corners) != key) continue;
      if (sameWinding(corners, quad)) return h * 6 + f;
      if (!first) first = h * 6 + f;
    }
  }
  return first;
}

}  // namespace hexforge::storage::detail
